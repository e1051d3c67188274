//! Verifying the tippe top's limit to the gliding heavy symmetric top with
//! `tt_model::limit`: the whole call (both derivations from the descriptions
//! and the exact comparison) against the derivations alone, measured in the
//! same run, and the numeric companion at its defaults.
//! Run with `cargo bench -p tt-benches --bench limit`.

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use tt_model::limit::{NumericOptions, verify, verify_numerically};
use tt_model::{ContactBody, EccentricCylinder, GlidingHst, TippeTop};
use tt_symbolic::{Derivation, Description};

/// What `verify` does before it compares: a body derived from its description.
fn derive<B: ContactBody>() -> usize {
    let description = Description::parse(B::description()).unwrap();
    let mut derivation = Derivation::new(description.check().unwrap()).unwrap();
    derivation.quantities(&description).unwrap().len()
}

fn limits(c: &mut Criterion) {
    let mut group = c.benchmark_group("limit");
    group.sample_size(20);
    // the part of the verification that derives the two bodies
    group.bench_function("derive the tippe top and the gliding top", |b| {
        b.iter(|| derive::<TippeTop>() + derive::<GlidingHst>())
    });
    group.bench_function("tippe top -> gliding top, exact", |b| {
        b.iter(|| verify::<TippeTop, GlidingHst>(black_box("alpha = -l / R, R -> 0")).unwrap())
    });
    group.bench_function("tippe top -> cylinder, exact", |b| {
        b.iter(|| {
            verify::<TippeTop, EccentricCylinder>(black_box(
                "phi_dot = omega3 = nu_y = 0, I1 = I, I3 = I",
            ))
            .unwrap()
        })
    });
    let hst = GlidingHst {
        m: 0.02,
        g: 9.81,
        l: 0.006,
        I1: 3.0e-6,
        I3: 3.2e-6,
        mu: 0.3,
    };
    let options = NumericOptions::default();
    group.bench_function("tippe top -> gliding top, numeric (200 states x 3)", |b| {
        b.iter(|| {
            verify_numerically::<TippeTop, GlidingHst>("alpha = -l / R, R -> 0", &hst, &options)
                .unwrap()
        })
    });
    group.finish();
}

criterion_group!(benches, limits);
criterion_main!(benches);
