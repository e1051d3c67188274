//! Prints the derived equations of a description given as text (default: the
//! tippe top), as text and as LaTeX, with the time the derivation and the
//! printing took (and those of the vector form, which it does not print).
//!
//! `cargo run -p tt-symbolic --example equations -- "<description>"`

use std::time::Instant;
use tt_symbolic::print::Equations;
use tt_symbolic::{Derivation, Description, VectorForm};

const TIPPE_TOP: &str = "name = TippeTop; params = m, g, R, alpha, I1, I3, mu; contact = R*(alpha*e3 - ez); \
                         inertia = axisymmetric(I1, I3); friction = viscous(mu)";

fn fail(errors: impl IntoIterator<Item = impl std::fmt::Display>) -> ! {
    for e in errors {
        eprintln!("error: {e}");
    }
    std::process::exit(2);
}

fn main() {
    let text = std::env::args()
        .nth(1)
        .unwrap_or_else(|| TIPPE_TOP.to_string());
    let start = Instant::now();
    let description = Description::parse(&text).unwrap_or_else(|e| fail(e));
    let model = description.check().unwrap_or_else(|e| fail(e));
    let mut d = Derivation::new(model).unwrap_or_else(|e| fail([e]));
    let quantities = d.quantities(&description).unwrap_or_else(|e| fail(e));
    let derived = start.elapsed();
    let start = Instant::now();
    let equations = Equations::new(&d, &quantities);
    let (text, latex) = (equations.text(), equations.latex());
    let printed = start.elapsed();
    let start = Instant::now();
    let vector = VectorForm::new(&d.model).unwrap_or_else(|e| fail([e]));
    let vector_derived = start.elapsed();
    let start = Instant::now();
    if let Some(v) = &vector {
        let _ = Equations::vector(&d, v).latex();
    }
    let vector_printed = start.elapsed();
    println!("{text}\n{latex}");
    let ms = |t: std::time::Duration| t.as_secs_f64() * 1e3;
    eprintln!(
        "derivation {:.1} ms, printing {:.1} ms; vector form {:.1} ms, printing it {:.1} ms",
        ms(derived),
        ms(printed),
        ms(vector_derived),
        ms(vector_printed)
    );
}
