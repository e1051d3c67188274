//! A [`Tree`] in the description language's syntax (`*`, `/`, `^`,
//! `sin(theta)`), which [`crate::Expr::parse`] reads back.

use super::tree::Tree;
use crate::poly::Coeff;

/// Binding strength: sums 1, products and quotients 2, negation 3, powers 4, atoms 5.
fn precedence(t: &Tree) -> u8 {
    match t {
        Tree::Sum(_) => 1,
        Tree::Product(_) | Tree::Quotient(..) => 2,
        Tree::Number(n) if !n.is_integer() => 2,
        Tree::Neg(_) => 3,
        Tree::Power(..) => 4,
        Tree::Number(_) | Tree::Symbol(_) | Tree::Sqrt(_) => 5,
    }
}

fn number(n: &Coeff) -> String {
    if n.is_integer() {
        n.numer().to_string()
    } else {
        format!("{}/{}", n.numer(), n.denom())
    }
}

fn operand(out: &mut String, t: &Tree, min: u8) {
    if precedence(t) < min {
        out.push('(');
        write(out, t);
        out.push(')');
    } else {
        write(out, t);
    }
}

fn write(out: &mut String, t: &Tree) {
    match t {
        Tree::Number(n) => out.push_str(&number(n)),
        Tree::Symbol(s) => out.push_str(&s.text),
        Tree::Power(base, e) => {
            operand(out, base, 5);
            out.push_str(&format!("^{e}"));
        }
        Tree::Product(factors) => {
            for (i, f) in factors.iter().enumerate() {
                if i > 0 {
                    out.push('*');
                }
                // later quotients bracketed: `a*(b/c)`
                operand(out, f, if i == 0 { 2 } else { 3 });
            }
        }
        Tree::Sum(terms) => {
            for (i, term) in terms.iter().enumerate() {
                match term {
                    Tree::Neg(inner) => {
                        out.push_str(if i == 0 { "-" } else { " - " });
                        operand(out, inner, 2);
                    }
                    other => {
                        if i > 0 {
                            out.push_str(" + ");
                        }
                        operand(out, other, 2);
                    }
                }
            }
        }
        Tree::Quotient(n, d) => {
            operand(out, n, 2);
            out.push('/');
            operand(out, d, 3);
        }
        Tree::Neg(inner) => {
            // -(a*b)/c = (-a)*b/c: the sign needs no brackets around a product
            out.push('-');
            operand(out, inner, 2);
        }
        Tree::Sqrt(inner) => {
            out.push_str("sqrt(");
            write(out, inner);
            out.push(')');
        }
    }
}

/// The tree as text.
///
/// ```
/// use tt_symbolic::print::{text::text, tree::Tree};
/// let t = Tree::quotient(Tree::Sum(vec![Tree::one(), -Tree::one()]), -Tree::one());
/// assert_eq!(text(&t), "-(1 - 1)");
/// ```
pub fn text(t: &Tree) -> String {
    let mut out = String::new();
    write(&mut out, t);
    out
}
