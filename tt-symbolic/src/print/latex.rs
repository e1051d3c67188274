//! A [`Tree`] in LaTeX: `\frac{..}{..}`, `\sin^{2}\theta`, products by
//! juxtaposition, sums in products bracketed with `\left( \right)`.

use super::tree::Tree;

fn group(out: &mut String, t: &Tree) {
    out.push('{');
    write(out, t);
    out.push('}');
}

/// Writes `t` as a factor of a product: sums bracketed.
fn factor(out: &mut String, t: &Tree) {
    if matches!(t, Tree::Sum(_) | Tree::Neg(_)) {
        out.push_str("\\left(");
        write(out, t);
        out.push_str("\\right)");
    } else {
        write(out, t);
    }
}

fn write(out: &mut String, t: &Tree) {
    match t {
        Tree::Number(n) => {
            if n.is_integer() {
                out.push_str(&n.numer().to_string());
            } else {
                out.push_str(&format!("\\frac{{{}}}{{{}}}", n.numer(), n.denom()));
            }
        }
        Tree::Symbol(s) => out.push_str(&s.latex),
        Tree::Power(base, e) => match &**base {
            // \sin^{2}\theta
            Tree::Symbol(s) if s.trig => {
                let (name, arg) = s.latex.split_at(4);
                out.push_str(&format!("{name}^{{{e}}}{arg}"));
            }
            Tree::Symbol(s) => out.push_str(&format!("{}^{{{e}}}", s.latex)),
            other => {
                out.push_str("\\left(");
                write(out, other);
                out.push_str(&format!("\\right)^{{{e}}}"));
            }
        },
        Tree::Product(factors) => {
            for (i, f) in factors.iter().enumerate() {
                if i > 0 {
                    // a number after another factor needs a sign of multiplication
                    out.push_str(if matches!(f, Tree::Number(_)) {
                        " \\cdot "
                    } else {
                        " "
                    });
                }
                factor(out, f);
            }
        }
        Tree::Sum(terms) => {
            for (i, term) in terms.iter().enumerate() {
                match term {
                    Tree::Neg(inner) => {
                        out.push_str(if i == 0 { "-" } else { " - " });
                        factor(out, inner);
                    }
                    other => {
                        if i > 0 {
                            out.push_str(" + ");
                        }
                        write(out, other);
                    }
                }
            }
        }
        Tree::Quotient(n, d) => {
            out.push_str("\\frac");
            group(out, n);
            group(out, d);
        }
        Tree::Neg(inner) => {
            out.push('-');
            factor(out, inner);
        }
        Tree::Sqrt(inner) => {
            out.push_str("\\sqrt");
            group(out, inner);
        }
    }
}

/// The tree as LaTeX.
///
/// ```
/// use tt_symbolic::print::{latex::latex, tree::Tree};
/// let half = Tree::Number(tt_symbolic::poly::ratio(1, 2));
/// assert_eq!(latex(&-half), "-\\frac{1}{2}");
/// ```
pub fn latex(t: &Tree) -> String {
    let mut out = String::new();
    write(&mut out, t);
    out
}
