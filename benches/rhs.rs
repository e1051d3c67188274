//! The generated tippe-top right-hand side against the hand transcription of
//! the paper's equations (the same formulas the tests use), in one run.
//!
//! Both evaluate the rates at the same 1024 seeded random states per
//! iteration; the states are built outside the timed loop. Run with
//! `cargo bench --bench rhs`; the figures are in docs/benchmarks.md.

use criterion::{black_box, criterion_group, criterion_main, Criterion, Throughput};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use tt_model::{EulerState, PreparedBody, TippeTop};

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

fn states() -> Vec<EulerState> {
    let mut rng = StdRng::seed_from_u64(0xBE7C);
    (0..STATES)
        .map(|_| EulerState {
            theta: rng.random_range(0.2..3.0),
            theta_dot: rng.random_range(-5.0..5.0),
            phi_dot: rng.random_range(-20.0..20.0),
            omega3: rng.random_range(-150.0..150.0),
            nu_x: rng.random_range(-0.2..0.2),
            nu_y: rng.random_range(-0.2..0.2),
        })
        .collect()
}

fn rhs(c: &mut Criterion) {
    let top = paper_top();
    let params = tt_paper::tippe_top::Params {
        m: top.m,
        g: top.g,
        R: top.R,
        alpha: top.alpha,
        I1: top.I1,
        I3: top.I3,
        mu: top.mu,
    };
    let states = states();
    let paper_states: Vec<tt_paper::EulerState> = states
        .iter()
        .map(|s| tt_paper::EulerState {
            theta: s.theta,
            theta_dot: s.theta_dot,
            phi_dot: s.phi_dot,
            omega3: s.omega3,
            nu_x: s.nu_x,
            nu_y: s.nu_y,
        })
        .collect();
    let arrays: Vec<[f64; 6]> = states.iter().map(EulerState::to_array).collect();

    let mut group = c.benchmark_group("tippe_top_rhs");
    group.throughput(Throughput::Elements(STATES as u64));
    group.bench_function("hand_transcription", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for s in &paper_states {
                let r = tt_paper::tippe_top::rates(black_box(&params), black_box(s));
                acc += r.theta_ddot + r.phi_ddot + r.omega3_dot + r.nu_x_dot + r.nu_y_dot + r.g_n;
            }
            acc
        })
    });
    group.bench_function("generated", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for s in &states {
                let r = black_box(&top).rates(black_box(s));
                acc += r.theta_ddot + r.phi_ddot + r.omega3_dot + r.nu_x_dot + r.nu_y_dot + r.g_n;
            }
            acc
        })
    });
    let prepared = top.prepare();
    group.bench_function("generated_prepared", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for s in &states {
                let r = black_box(&prepared).rates(black_box(s));
                acc += r.theta_ddot + r.phi_ddot + r.omega3_dot + r.nu_x_dot + r.nu_y_dot + r.g_n;
            }
            acc
        })
    });
    group.bench_function("generated_slice_rhs", |b| {
        let mut dydt = [0.0; 6];
        b.iter(|| {
            let mut acc = 0.0;
            for y in &arrays {
                black_box(&prepared).rhs(black_box(y), &mut dydt);
                acc += dydt[1] + dydt[5];
            }
            acc
        })
    });
    group.finish();

    // the vector form (L, e3, r'), the form integrations use
    let vector_states: Vec<[f64; 8]> = states
        .iter()
        .map(|s| top.to_vector_state(s).to_array())
        .collect();
    let vector = top.prepare_vector();
    let mut group = c.benchmark_group("tippe_top_vector_rhs");
    group.throughput(Throughput::Elements(STATES as u64));
    group.bench_function("generated_prepared", |b| {
        let mut dydt = [0.0; 8];
        b.iter(|| {
            let mut acc = 0.0;
            for y in &vector_states {
                black_box(&vector).rhs(black_box(y), &mut dydt);
                acc += dydt[0] + dydt[7];
            }
            acc
        })
    });
    group.finish();
}

criterion_group!(benches, rhs);
criterion_main!(benches);
