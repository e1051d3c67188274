//! The machine code of a tape computes what the tape computes, bit for bit:
//! on seeded random programs using every operation and every kind of input,
//! large enough that the register allocator spills, at seeded random states.

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::sync::Arc;
use tt_jit::Native;
use tt_symbolic::dag::{Dag, NodeId, Program};
use tt_symbolic::tape::Tape;
use tt_symbolic::{Coord, Var};

/// The state of the programs: theta (read through its sine and cosine, and
/// itself) and three coordinates.
fn state() -> Vec<Var> {
    vec![
        Var::Theta,
        Var::State(Coord::PhiDot),
        Var::State(Coord::Omega3),
        Var::State(Coord::NuX),
    ]
}

/// A random program of `size` operations on the state, two parameters, a
/// parameter's reciprocal and constants; `outputs` of its nodes are outputs.
fn program(rng: &mut StdRng, size: usize, outputs: usize) -> Program {
    let mut dag = Dag::default();
    let mut nodes: Vec<NodeId> = state()[1..].iter().map(|v| dag.input(v.clone())).collect();
    for v in [
        Var::Sin,
        Var::Cos,
        Var::Theta,
        Var::Param("p".into()),
        Var::Param("q".into()),
        Var::Reciprocal("q".into()),
    ] {
        nodes.push(dag.input(v));
    }
    nodes.push(dag.constant(2.5));
    nodes.push(dag.constant(-0.75));
    while nodes.len() < size {
        let mut pick = || nodes[rng.random_range(0..nodes.len())];
        let (a, b) = (pick(), pick());
        let node = match rng.random_range(0..6) {
            0 => dag.add(a, b),
            1 => dag.sub(a, b),
            2 => dag.mul(a, b),
            3 => dag.div(a, b),
            4 => dag.neg(a),
            _ => dag.inv_sqrt(a),
        };
        nodes.push(node);
    }
    let outputs = (0..outputs)
        .map(|k| {
            (
                format!("o{k}"),
                nodes[rng.random_range(nodes.len() / 2..nodes.len())],
            )
        })
        .collect();
    Program { dag, outputs }
}

/// Equal to the bit, or both NaN (a NaN's payload is not specified).
fn same(x: f64, y: f64) -> bool {
    x.to_bits() == y.to_bits() || (x.is_nan() && y.is_nan())
}

/// Compiles `program`'s outputs with `p`, `q` and checks the machine code
/// against the tape at 200 seeded states; the fraction of finite outputs.
fn check(rng: &mut StdRng, program: &Program, p: f64, q: f64) -> (Arc<Native>, f64) {
    let names: Vec<String> = program.outputs.iter().map(|(n, _)| n.clone()).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let values = |name: &str| match name {
        "p" => Some(p),
        "q" => Some(q),
        _ => None,
    };
    let tape = Tape::compile(program, &names, &state(), &values).expect("compiles");
    let native = Native::for_tape(&tape).expect("machine code");
    let constants = tape.constants();
    let (mut expected, mut got) = (vec![0.0; names.len()], vec![0.0; names.len()]);
    let mut finite = 0;
    for _ in 0..200 {
        let y: Vec<f64> = (0..4).map(|_| rng.random_range(-3.0..3.0)).collect();
        tape.eval(&y, &mut expected);
        native.eval(&constants, &y, &mut got);
        for (k, (e, g)) in expected.iter().zip(&got).enumerate() {
            assert!(
                same(*e, *g),
                "output {k} at {y:?}: tape {e:e}, machine code {g:e}"
            );
            finite += usize::from(e.is_finite());
        }
    }
    (native, finite as f64 / (200 * names.len()) as f64)
}

#[test]
fn machine_code_equals_the_tape_on_random_programs() {
    let mut rng = StdRng::seed_from_u64(0x7A9E);
    let mut finite = 0.0;
    for case in 0..40 {
        let size = 20 + 15 * case;
        let program = program(&mut rng, size, 1 + case % 9);
        finite += check(&mut rng, &program, 1.3, 0.4).1;
    }
    // the check compares numbers, not only NaNs
    assert!(finite / 40.0 > 0.3, "finite fraction {}", finite / 40.0);
}

#[test]
fn a_program_with_more_live_values_than_registers_spills_correctly() {
    let mut rng = StdRng::seed_from_u64(0x5B111);
    // 3000 operations, 300 outputs: far more live values than the machine's registers
    let program = program(&mut rng, 3000, 300);
    check(&mut rng, &program, -0.6, 2.2);
}

#[test]
fn tapes_of_one_program_share_their_machine_code_and_keep_their_parameters() {
    let mut rng = StdRng::seed_from_u64(0x5EA);
    let program = program(&mut rng, 200, 4);
    let (first, _) = check(&mut rng, &program, 1.0, 2.0);
    let (second, _) = check(&mut rng, &program, -4.0, 0.5);
    assert!(Arc::ptr_eq(&first, &second), "compiled once");
}
