//! The generated tippe-top right-hand side against the hand transcription of
//! the paper's equations (the same formulas the tests use), in one run.
//!
//! Both evaluate the rates at the same 1024 seeded random states per
//! iteration; the states are built outside the timed loop. Run with
//! `cargo bench -p tt-benches --bench rhs`; the figures are in docs/benchmarks.md.

use criterion::{Criterion, Throughput, black_box, criterion_group, criterion_main};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use tt_model::{EulerDisk, EulerDiskGliding, EulerState, PreparedBody, SpinningEgg, TippeTop};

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

/// The bodies with square roots and quotients in their contact vectors beside
/// the tippe top, each prepared, through the slice interface, at the same states.
fn shapes(c: &mut Criterion) {
    let states = states();
    let arrays: Vec<[f64; 6]> = states.iter().map(EulerState::to_array).collect();
    let rolling: Vec<[f64; 4]> = states
        .iter()
        .map(|s| [s.theta, s.theta_dot, s.phi_dot, s.omega3])
        .collect();
    let top = paper_top();
    let (m, a, b) = (0.05, 0.02, 0.03);
    let egg = SpinningEgg {
        m,
        g: 9.81,
        a,
        b,
        h: 0.003,
        I1: m * (a * a + b * b) / 5.0,
        I3: 0.4 * m * a * a,
        mu: 0.3,
    };
    let (md, r) = (0.1, 0.04);
    let disk = EulerDiskGliding {
        m: md,
        g: 9.81,
        R: r,
        I1: 0.25 * md * r * r,
        I3: 0.5 * md * r * r,
        mu: 0.3,
    };
    let rolling_disk = EulerDisk {
        m: md,
        g: 9.81,
        R: r,
        I1: 0.25 * md * r * r,
        I3: 0.5 * md * r * r,
    };

    fn run<P: PreparedBody, const N: usize>(
        b: &mut criterion::Bencher<'_>,
        p: &P,
        ys: &[[f64; N]],
    ) {
        let mut dydt = [0.0; N];
        b.iter(|| {
            let mut acc = 0.0;
            for y in ys {
                black_box(p).rhs(black_box(y), &mut dydt);
                acc += dydt[1] + dydt[N - 1];
            }
            acc
        })
    }
    let mut group = c.benchmark_group("shapes_euler_rhs");
    group.throughput(Throughput::Elements(STATES as u64));
    let (p_top, p_egg, p_disk, p_rolling) = (
        top.prepare(),
        egg.prepare(),
        disk.prepare(),
        rolling_disk.prepare(),
    );
    group.bench_function("tippe_top", |bch| run(bch, &p_top, &arrays));
    group.bench_function("spinning_egg", |bch| run(bch, &p_egg, &arrays));
    group.bench_function("euler_disk_gliding", |bch| run(bch, &p_disk, &arrays));
    group.bench_function("euler_disk_rolling", |bch| run(bch, &p_rolling, &rolling));
    group.finish();

    let vector_of =
        |f: &dyn Fn(&EulerState) -> [f64; 8]| states.iter().map(f).collect::<Vec<[f64; 8]>>();
    let v_top = vector_of(&|s| top.to_vector_state(s).to_array());
    let v_egg = vector_of(&|s| egg.to_vector_state(s).to_array());
    let v_disk = vector_of(&|s| disk.to_vector_state(s).to_array());
    let v_rolling = vector_of(&|s| {
        let r = tt_model::RollingState {
            theta: s.theta,
            theta_dot: s.theta_dot,
            phi_dot: s.phi_dot,
            omega3: s.omega3,
        };
        rolling_disk.to_vector_state(&r).to_array()
    });
    let mut group = c.benchmark_group("shapes_vector_rhs");
    group.throughput(Throughput::Elements(STATES as u64));
    let (q_top, q_egg, q_disk, q_rolling) = (
        top.prepare_vector(),
        egg.prepare_vector(),
        disk.prepare_vector(),
        rolling_disk.prepare_vector(),
    );
    group.bench_function("tippe_top", |bch| run(bch, &q_top, &v_top));
    group.bench_function("spinning_egg", |bch| run(bch, &q_egg, &v_egg));
    group.bench_function("euler_disk_gliding", |bch| run(bch, &q_disk, &v_disk));
    group.bench_function("euler_disk_rolling", |bch| run(bch, &q_rolling, &v_rolling));
    group.finish();
}

criterion_group!(benches, rhs, shapes);
criterion_main!(benches);
