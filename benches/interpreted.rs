//! Bodies derived at run time (body files) against the compiled bodies: the
//! right-hand side per call of the generated Rust (`compiled`), of the
//! tapes' machine code (`native`, the default with the `jit` feature) and of
//! the interpreter (`tape`); the start-up time of a body file (reading,
//! deriving, compiling the tapes; the machine code is compiled once per
//! process, so this is the time of every body after the first), and the
//! time to compile a body's right-hand side to machine code.
//!
//! The states, the bodies and the files' texts are built outside the timed
//! loops; each iteration evaluates the right-hand side at 1024 seeded random
//! states, independent of each other (`.../native`) or each moved by the
//! previous call's rates, as in an integration (`.../native/chained`: every
//! call waits for the one before). Run with
//! `cargo bench -p tt-benches --bench interpreted -- --warm-up-time 1 --measurement-time 3`;
//! the figures are in docs/benchmarks.md.

use criterion::{Criterion, Throughput, black_box, criterion_group, criterion_main};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use tt_model::interpreted::{Evaluation, InterpretedBody};
use tt_model::simulate::{Dynamics, EulerEquations, VectorEquations};
use tt_model::{
    ContactBody, EccentricCylinder, EulerDisk, EulerDiskGliding, GlidingHst, RollingTippeTop,
    SpinningEgg, TippeTop, VectorForm,
};
use tt_symbolic::Description;

const STATES: usize = 1024;

/// Seeded random Euler states of a body with coordinates `names`.
fn states(names: &[&str]) -> Vec<Vec<f64>> {
    let mut rng = StdRng::seed_from_u64(0x1D7E);
    (0..STATES)
        .map(|_| {
            names
                .iter()
                .map(|name| match *name {
                    "theta" => rng.random_range(0.2..3.0),
                    "theta_dot" => rng.random_range(-5.0..5.0),
                    "phi_dot" => rng.random_range(-20.0..20.0),
                    "omega3" => rng.random_range(-150.0..150.0),
                    _ => rng.random_range(-0.2..0.2),
                })
                .collect()
        })
        .collect()
}

/// The body file text of `B` (from its description), with `values` as defaults.
fn file_text<B: ContactBody>(values: &[f64]) -> String {
    let description = Description::parse(B::description()).expect("reads");
    tt_description::text::body_file(&description, &|name| {
        B::PARAMETERS
            .iter()
            .position(|p| *p == name)
            .map(|i| values[i])
    })
}

/// The interpreted body of `B` at `values`, evaluated as `evaluation` says.
fn interpreted<B: ContactBody>(values: &[f64], evaluation: Evaluation) -> InterpretedBody {
    let file =
        tt_description::file::parse(&file_text::<B>(values), "b.body", "b").expect("derives");
    let body = InterpretedBody::with_evaluation(&file.body, values, evaluation).expect("valid");
    assert_eq!(body.evaluation(), evaluation);
    body
}

fn run<D: Dynamics + ?Sized>(model: &D, states: &[Vec<f64>]) -> f64 {
    let mut dydt = vec![0.0; model.dim()];
    let mut sum = 0.0;
    for y in states {
        model.rhs(black_box(y), &mut dydt);
        sum += dydt[1];
    }
    sum
}

/// Each state moved by the previous call's rates, as in an integration:
/// every call waits for the one before.
fn chained<D: Dynamics + ?Sized>(model: &D, states: &[Vec<f64>]) -> f64 {
    let mut dydt = vec![0.0; model.dim()];
    let mut y = vec![0.0; model.dim()];
    let mut sum = 0.0;
    for s in states {
        for ((yi, si), di) in y.iter_mut().zip(s).zip(&dydt) {
            *yi = si + 1e-12 * di;
        }
        model.rhs(black_box(&y), &mut dydt);
        sum += dydt[1];
    }
    sum
}

/// A form's name, its compiled, native and tape right-hand sides, its states.
type Form<'a> = (
    &'a str,
    &'a dyn Dynamics,
    &'a dyn Dynamics,
    &'a dyn Dynamics,
    &'a [Vec<f64>],
);

fn compare<B: VectorForm>(c: &mut Criterion, name: &str, values: &[f64]) {
    let body = interpreted::<B>(values, Evaluation::Native);
    let tape = interpreted::<B>(values, Evaluation::Tape);
    let euler_states = states(B::STATE);
    let compiled = B::from_parameters(values).expect("valid");
    let vector_states: Vec<Vec<f64>> = euler_states
        .iter()
        .map(|e| compiled.euler_to_vector(e).to_vec())
        .collect();
    let euler = EulerEquations::new(B::from_parameters(values).expect("valid"));
    let vector = VectorEquations::new(compiled);
    let mut group = c.benchmark_group(format!("rhs/{name}"));
    group.throughput(Throughput::Elements(STATES as u64));
    let (form, tape_form) = (
        body.vector().expect("a vector form"),
        tape.vector().expect("a vector form"),
    );
    let (body_euler, tape_euler) = (body.euler(), tape.euler());
    let forms: [Form; 2] = [
        ("euler", &euler, &body_euler, &tape_euler, &euler_states),
        ("vector", &vector, &form, &tape_form, &vector_states),
    ];
    for (form, compiled, native, tape, states) in forms {
        group.bench_function(format!("{form}/compiled"), |b| {
            b.iter(|| run(compiled, states))
        });
        group.bench_function(format!("{form}/native"), |b| b.iter(|| run(native, states)));
        group.bench_function(format!("{form}/tape"), |b| b.iter(|| run(tape, states)));
        group.bench_function(format!("{form}/compiled/chained"), |b| {
            b.iter(|| chained(compiled, states))
        });
        group.bench_function(format!("{form}/native/chained"), |b| {
            b.iter(|| chained(native, states))
        });
    }
    group.finish();
}

fn rates(c: &mut Criterion) {
    let (m, r) = (0.02, 0.02);
    let top = [
        m,
        9.81,
        r,
        0.3,
        235.0 / 625.0 * m * r * r,
        0.4 * m * r * r,
        0.3,
    ];
    compare::<TippeTop>(c, "tippe-top", &top);
    let egg = [0.05, 9.81, 0.02, 0.03, 0.0, 1.3e-5, 8e-6, 0.3];
    compare::<SpinningEgg>(c, "spinning-egg", &egg);
}

fn start_up<B: ContactBody>(c: &mut Criterion, name: &str, values: &[f64]) {
    let text = file_text::<B>(values);
    c.bench_function(&format!("start-up/{name}"), |b| {
        b.iter(|| {
            let file =
                tt_description::file::parse(black_box(&text), "b.body", "b").expect("derives");
            InterpretedBody::new(&file.body, values).expect("valid")
        })
    });
}

/// Compiling `B`'s Euler-form rates to machine code (what the first body
/// of a description in a process adds to its start-up, per program).
fn jit<B: ContactBody>(c: &mut Criterion, name: &str, values: &[f64]) {
    let description = Description::parse(B::description()).expect("reads");
    let derived = tt_symbolic::DerivedBody::derive(description).expect("derives");
    let d = &derived.derivation;
    let program = tt_symbolic::dag::Program::rates(d);
    let rates: Vec<&str> = d.coords.iter().map(|c| c.rate_name()).collect();
    let state: Vec<tt_symbolic::Var> = std::iter::once(tt_symbolic::Var::Theta)
        .chain(d.coords.iter().map(|&c| tt_symbolic::Var::State(c)))
        .collect();
    let value = |n: &str| {
        B::PARAMETERS
            .iter()
            .position(|p| *p == n)
            .map(|i| values[i])
    };
    let tape =
        tt_symbolic::tape::Tape::compile(&program, &rates, &state, &value).expect("compiles");
    let listing = tape.listing();
    c.bench_function(&format!("jit/{name}/euler-rates"), |b| {
        b.iter(|| tt_jit::Native::compile(black_box(&listing)).expect("compiles"))
    });
}

fn start_ups(c: &mut Criterion) {
    let (m, r) = (0.02, 0.02);
    let (i1, i3) = (235.0 / 625.0 * m * r * r, 0.4 * m * r * r);
    start_up::<TippeTop>(c, "tippe-top", &[m, 9.81, r, 0.3, i1, i3, 0.3]);
    jit::<TippeTop>(c, "tippe-top", &[m, 9.81, r, 0.3, i1, i3, 0.3]);
    jit::<SpinningEgg>(
        c,
        "spinning-egg",
        &[0.05, 9.81, 0.02, 0.03, 0.0, 1.3e-5, 8e-6, 0.3],
    );
    start_up::<GlidingHst>(c, "gliding-hst", &[m, 9.81, r, i1, i3, 0.3]);
    start_up::<EccentricCylinder>(c, "eccentric-cylinder", &[m, 9.81, r, 0.3, i3, 0.3]);
    start_up::<RollingTippeTop>(c, "rolling-tippe-top", &[m, 9.81, r, 0.3, i1, i3]);
    start_up::<SpinningEgg>(
        c,
        "spinning-egg",
        &[0.05, 9.81, 0.02, 0.03, 0.0, 1.3e-5, 8e-6, 0.3],
    );
    let (dm, dr) = (0.1, 0.04);
    let (d1, d3) = (0.25 * dm * dr * dr, 0.5 * dm * dr * dr);
    start_up::<EulerDisk>(c, "euler-disk", &[dm, 9.81, dr, d1, d3]);
    start_up::<EulerDiskGliding>(c, "euler-disk-gliding", &[dm, 9.81, dr, d1, d3, 0.3]);
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = rates, start_ups
}
criterion_main!(benches);
