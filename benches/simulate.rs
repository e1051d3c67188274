//! The default `tt simulate` run in process, as the Python package calls it:
//! `simulate_to_columns` (the samples kept as columns in memory) against
//! `simulate_command` (the summary only, as the command without `--output`).
//! The request (the command's defaults) is made outside the timed loop. Run with
//! `cargo bench -p tt-benches --bench simulate`; `examples/python/inversion.py`
//! measures the same run through `tt.simulate()`, for the binding's overhead.

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use tt_app::requests::SimulateRequest;
use tt_app::simulate::{simulate_command, simulate_to_columns};

fn simulate(c: &mut Criterion) {
    let args = SimulateRequest::default();
    let mut group = c.benchmark_group("default_inversion");
    group.sample_size(30);
    group.bench_function("simulate_to_columns", |b| {
        b.iter(|| simulate_to_columns(black_box(&args), &|| false).expect("the run is made"))
    });
    group.bench_function("simulate_command", |b| {
        b.iter(|| simulate_command(black_box(&args)).expect("the run is made"))
    });
    group.finish();
}

criterion_group!(benches, simulate);
criterion_main!(benches);
