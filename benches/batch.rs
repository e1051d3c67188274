//! Many states at once: `PreparedBody::rhs_batch` over columns (structure of
//! arrays) against a loop of single `rhs` calls over the same states, for
//! the tippe top and the egg in both forms, in one run.
//!
//! Both write every rate of 1024 seeded random states per iteration; the
//! states and output buffers are built outside the timed loop. Run with
//! `cargo bench -p tt-benches --bench batch`; the figures are in docs/benchmarks.md.

use criterion::{Criterion, Throughput, black_box, criterion_group, criterion_main};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use tt_model::{EulerState, PreparedBody, SpinningEgg, TippeTop, VectorForm};

const STATES: usize = 1024;

fn paper_top() -> TippeTop {
    let (m, r) = (0.02, 0.02);
    TippeTop {
        m,
        g: 9.81,
        R: r,
        alpha: 0.3,
        I1: 235.0 / 625.0 * m * r * r,
        I3: 0.4 * m * r * r,
        mu: 0.3,
    }
}

fn egg() -> SpinningEgg {
    let (m, a, b) = (0.05, 0.02, 0.03);
    SpinningEgg {
        m,
        g: 9.81,
        a,
        b,
        h: 0.003,
        I1: m * (a * a + b * b) / 5.0,
        I3: 0.4 * m * a * a,
        mu: 0.3,
    }
}

fn euler_states() -> Vec<[f64; 6]> {
    let mut rng = StdRng::seed_from_u64(0xBA7C);
    (0..STATES)
        .map(|_| {
            EulerState {
                theta: rng.random_range(0.2..3.0),
                theta_dot: rng.random_range(-5.0..5.0),
                phi_dot: rng.random_range(-20.0..20.0),
                omega3: rng.random_range(-150.0..150.0),
                nu_x: rng.random_range(-0.2..0.2),
                nu_y: rng.random_range(-0.2..0.2),
            }
            .to_array()
        })
        .collect()
}

/// `states` as columns: coordinate `i` of state `k` at `i * n + k`.
fn columns<const N: usize>(states: &[[f64; N]]) -> Vec<f64> {
    (0..N)
        .flat_map(|i| states.iter().map(move |s| s[i]))
        .collect()
}

/// The loop of single calls and the batch at the same states, in one group.
fn compare<P: PreparedBody, const N: usize>(
    c: &mut Criterion,
    name: &str,
    p: &P,
    states: &[[f64; N]],
) {
    let soa = columns(states);
    let mut group = c.benchmark_group(name);
    group.throughput(Throughput::Elements(states.len() as u64));
    let mut out = vec![[0.0; N]; states.len()];
    group.bench_function("single_calls", |b| {
        b.iter(|| {
            for (y, d) in states.iter().zip(out.iter_mut()) {
                black_box(p).rhs(black_box(y), d);
            }
            black_box(&out);
        })
    });
    let mut rates = vec![0.0; soa.len()];
    group.bench_function("batch", |b| {
        b.iter(|| {
            let n = black_box(p).rhs_batch(black_box(&soa), &mut rates);
            black_box(&rates);
            n
        })
    });
    group.finish();
}

fn batch(c: &mut Criterion) {
    let euler = euler_states();
    let (top, egg) = (paper_top(), egg());
    let vector_of = |f: &dyn Fn(&[f64; 6]) -> [f64; 8]| euler.iter().map(f).collect::<Vec<_>>();
    let v_top = vector_of(&|s| top.euler_to_vector(s));
    let v_egg = vector_of(&|s| egg.euler_to_vector(s));
    compare(c, "batch_tippe_top_vector", &top.prepare_vector(), &v_top);
    compare(c, "batch_egg_vector", &egg.prepare_vector(), &v_egg);
    compare(c, "batch_tippe_top_euler", &top.prepare(), &euler);
    compare(c, "batch_egg_euler", &egg.prepare(), &euler);
}

criterion_group!(benches, batch);
criterion_main!(benches);
