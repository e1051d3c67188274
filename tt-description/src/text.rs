//! A description written back as a body file, in Rust expression syntax (the
//! engine's own text form writes powers as `^`; a body file, like
//! `#[body(...)]`, writes them `.powi(n)`). Reading the text back gives the
//! same description, so the built-in bodies' files are made from the
//! descriptions the compiled bodies carry, never typed twice.

use std::fmt::Write;
use tt_symbolic::Description;
use tt_symbolic::expr::{BinOp, Expr, ExprKind};

/// `e` in Rust syntax, fully parenthesised.
pub fn rust(e: &Expr) -> String {
    match &e.kind {
        ExprKind::Number(n) => {
            let (num, den) = (n.numer().to_string(), n.denom().to_string());
            match (num.starts_with('-'), den.as_str()) {
                (false, "1") => num,
                (true, "1") => format!("({num})"),
                _ => format!("({num}/{den})"),
            }
        }
        ExprKind::Symbol(s) => s.clone(),
        ExprKind::Neg(a) => format!("(-{})", rust(a)),
        ExprKind::Binary(BinOp::Pow, a, b) => format!("{}.powi({})", rust(a), rust(b)),
        ExprKind::Binary(op, a, b) => {
            let sym = match op {
                BinOp::Add => "+",
                BinOp::Sub => "-",
                BinOp::Mul => "*",
                _ => "/",
            };
            format!("({} {sym} {})", rust(a), rust(b))
        }
        ExprKind::Call(name, args) => {
            let args: Vec<String> = args.iter().map(rust).collect();
            format!("{name}({})", args.join(", "))
        }
        ExprKind::Named(k, v) => format!("{k} = {}", rust(v)),
        ExprKind::Compare(op, a, b) => format!("({} {} {})", rust(a), op.symbol(), rust(b)),
        ExprKind::List(items) => list(items),
    }
}

/// `(a, b, ...)`, a one-item list with a trailing comma (a tuple, not parentheses).
fn list(items: &[Expr]) -> String {
    let items: Vec<String> = items.iter().map(rust).collect();
    match items.len() {
        1 => format!("({},)", items[0]),
        _ => format!("({})", items.join(", ")),
    }
}

/// The body file of `description`, each parameter with its default where
/// `defaults` gives one.
///
/// ```
/// use tt_symbolic::Description;
/// let d = Description::parse("name = Top; params = m, g, l, I1, I3, mu; contact = -l*e3; \
///     inertia = axisymmetric(I1, I3); friction = viscous(mu)").unwrap();
/// let text = tt_description::text::body_file(&d, &|name| (name == "m").then_some(0.02));
/// assert!(text.starts_with("parameters = (m = 0.02, g, l, I1, I3, mu)\n"), "{text}");
/// let again = tt_description::file::parse(&text, "top.body", "Top").unwrap();
/// assert_eq!(again.body.description.to_string(), d.to_string());
/// ```
pub fn body_file(description: &Description, defaults: &dyn Fn(&str) -> Option<f64>) -> String {
    let params: Vec<String> = description
        .params
        .iter()
        .map(|p| match defaults(p) {
            // `{:?}` writes the shortest text that reads back as the same f64
            Some(v) => format!("{p} = {v:?}"),
            None => p.clone(),
        })
        .collect();
    let mut out = format!("parameters = ({})\n", params.join(", "));
    let mut line = |key: &str, value: String| {
        let _ = writeln!(out, "{key} = {value}");
    };
    if let Some(c) = &description.contact {
        line("contact", rust(c));
    }
    if let Some(s) = &description.shape {
        line("shape", rust(s));
    }
    if let Some(c) = &description.centre_of_mass {
        line("centre_of_mass", rust(c));
    }
    if !description.domain.is_empty() {
        line("domain", list(&description.domain));
    }
    line("inertia", rust(&description.inertia));
    line("friction", rust(&description.friction));
    line("motion", rust(&description.motion));
    line("mass", rust(&description.mass));
    line("gravity", rust(&description.gravity));
    for conserved in [false, true] {
        let named: Vec<Expr> = description
            .quantities
            .iter()
            .filter(|q| q.conserved == conserved)
            .map(|q| {
                Expr::new(
                    ExprKind::Named(q.name.clone(), Box::new(q.expr.clone())),
                    q.loc,
                )
            })
            .collect();
        if !named.is_empty() {
            line(
                if conserved { "conserved" } else { "quantities" },
                list(&named),
            );
        }
    }
    if !description.requires.is_empty() {
        line("requires", list(&description.requires));
    }
    out
}
