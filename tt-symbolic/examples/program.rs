//! Prints the straight-line program the macro emits for a description given
//! as text (default: the tippe top), with its operation count.
//!
//! `cargo run -p tt-symbolic --example program -- "<description>"`; with
//! `--vector` first, the vector form's program.

use tt_symbolic::dag::{Node, Op, Program};
use tt_symbolic::{Derivation, Description};

const TIPPE_TOP: &str = "name = TippeTop; params = m, g, R, alpha, I1, I3, mu; contact = R*(alpha*e3 - ez); \
                         inertia = axisymmetric(I1, I3); friction = viscous(mu)";

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let vector = args.first().is_some_and(|a| a == "--vector");
    if vector {
        args.remove(0);
    }
    let text = args
        .into_iter()
        .next()
        .unwrap_or_else(|| TIPPE_TOP.to_string());
    let description = match Description::parse(&text) {
        Ok(d) => d,
        Err(errors) => {
            for e in errors {
                eprintln!("error: {e}");
            }
            std::process::exit(2);
        }
    };
    let model = match description.check() {
        Ok(m) => m,
        Err(errors) => {
            for e in errors {
                eprintln!("error: {e}");
            }
            std::process::exit(2);
        }
    };
    let d = match Derivation::new(model) {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    let p = if vector {
        match tt_symbolic::VectorForm::new(&d.model) {
            Ok(Some(v)) => Program::vector_rates(&v),
            Ok(None) => {
                eprintln!("error: the body has no vector form");
                std::process::exit(2);
            }
            Err(e) => {
                eprintln!("error: {e}");
                std::process::exit(2);
            }
        }
    } else {
        Program::rates(&d)
    };
    let names: Vec<&str> = p
        .outputs
        .iter()
        .map(|(n, _)| n.as_str())
        .filter(|n| *n != "g_n_denominator")
        .collect();
    let live = p.live(&names);
    let operand = |k: usize| match &p.dag.nodes()[k] {
        Node::Const(b) => format!("{:?}", f64::from_bits(*b)),
        Node::Input(v) => v.to_string(),
        _ => format!("t{k}"),
    };
    for (k, n) in p.dag.nodes().iter().enumerate() {
        if !live[k] {
            continue;
        }
        let rhs = match n {
            Node::Binary(op, a, b) => {
                let s = match op {
                    Op::Add => "+",
                    Op::Sub => "-",
                    Op::Mul => "*",
                    Op::Div => "/",
                };
                format!("{} {s} {}", operand(*a), operand(*b))
            }
            Node::Neg(a) => format!("-{}", operand(*a)),
            Node::InvSqrt(a) => format!("1/sqrt({})", operand(*a)),
            _ => continue,
        };
        println!("t{k} = {rhs}");
    }
    for (n, id) in &p.outputs {
        println!("{n} = {}", operand(*id));
    }
    let count = |op: Op| {
        p.dag
            .nodes()
            .iter()
            .enumerate()
            .filter(|(k, n)| live[*k] && matches!(n, Node::Binary(o, ..) if *o == op))
            .count()
    };
    println!(
        "# {} operations: {} +, {} -, {} *, {} /",
        p.operation_count(&names),
        count(Op::Add),
        count(Op::Sub),
        count(Op::Mul),
        count(Op::Div)
    );
    let only = p.parameter_only();
    let per_call = p
        .dag
        .nodes()
        .iter()
        .enumerate()
        .filter(|(k, n)| live[*k] && !only[*k] && !matches!(n, Node::Const(_) | Node::Input(_)))
        .count();
    println!(
        "# {per_call} of them per call in a prepared body (the others depend on the parameters alone)"
    );
}
