//! The whole default inversion: the paper's tippe top from theta = 0.1 rad,
//! omega3 = 155 rad/s, t from 0 to 12 s at rtol 1e-10, integrated in the
//! vector form with DOP853 and sampled every 0.01 s (the run `tt simulate`
//! does on its defaults), and the same run sampled every 0.5 s. Run with
//! `cargo bench -p tt-benches --bench inversion`.

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use tt_model::simulate::{EulerEquations, Options, VectorEquations, simulate};
use tt_model::{TippeTop, VectorForm};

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

const PAPER_START: [f64; 6] = [0.1, 0.0, 0.0, 155.0, 0.0, 0.0];

fn inversion(c: &mut Criterion) {
    let top = paper_top();
    let options = Options::default();
    let vector = VectorEquations::new(top);
    let v0 = top.euler_to_vector(&PAPER_START);
    let euler = EulerEquations::new(top);
    let mut group = c.benchmark_group("default_inversion_12s");
    group.sample_size(30);
    group.bench_function("vector_form", |b| {
        b.iter(|| simulate(black_box(&vector), black_box(&v0), &options).map(|o| o.last.theta()))
    });
    // the hand-written yardstick (rust-hand) times its in-process runs with
    // samples every 0.5 s: the same run, for comparison
    let sparse = Options {
        dt: 0.5,
        ..Options::default()
    };
    group.bench_function("vector_form_samples_every_0.5s", |b| {
        b.iter(|| simulate(black_box(&vector), black_box(&v0), &sparse).map(|o| o.last.theta()))
    });
    group.bench_function("euler_form", |b| {
        b.iter(|| {
            simulate(black_box(&euler), black_box(&PAPER_START), &options).map(|o| o.last.theta())
        })
    });
    group.finish();
}

criterion_group!(benches, inversion);
criterion_main!(benches);
