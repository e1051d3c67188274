//! The default `tt simulate` run in process, as the Python package calls it:
//! `simulate_to_columns` (the samples kept as columns in memory) against
//! `simulate_command` (the summary only, as the command without `--output`).
//! The arguments are parsed outside the timed loop. Run with
//! `cargo bench -p tt-benches --bench simulate`; `examples/python/inversion.py`
//! measures the same run through `tt.simulate()`, for the binding's overhead.

use clap::Parser;
use criterion::{Criterion, black_box, criterion_group, criterion_main};
use tt::cli::{Cli, Command, SimulateArgs};
use tt::simulate::{simulate_command, simulate_to_columns};

fn default_args() -> SimulateArgs {
    let cli = Cli::try_parse_from(["tt", "simulate"]).expect("the default command line parses");
    let Command::Simulate(args) = cli.command else {
        panic!("the benchmark's command line is a simulation");
    };
    args
}

fn simulate(c: &mut Criterion) {
    let args = default_args();
    let mut group = c.benchmark_group("default_inversion");
    group.sample_size(30);
    group.bench_function("simulate_to_columns", |b| {
        b.iter(|| simulate_to_columns(black_box(&args), None, &|| false).expect("the run is made"))
    });
    group.bench_function("simulate_command", |b| {
        b.iter(|| simulate_command(black_box(&args)).expect("the run is made"))
    });
    group.finish();
}

criterion_group!(benches, simulate);
criterion_main!(benches);
