//! A sweep's throughput: a 10 x 10 grid over the tippe top's eccentricity
//! alpha (0.05 to 0.6) and inertia ratio gamma (0.7 to 1.4), each run the
//! default 12 s inversion at rtol 1e-8, classified, on one thread and on two
//! (the plan is made outside the timed loop; the thread pool inside, as
//! `tt sweep` makes it). Run with `cargo bench -p tt-benches --bench sweep`; the
//! speed-up is the ratio of the two lines of the same run.

use criterion::{Criterion, black_box, criterion_group, criterion_main};
use tt_app::requests::{Integration, SweepRequest};
use tt_app::sweep::body::SweepBody;
use tt_app::sweep::grid::parse_grid;
use tt_app::sweep::plan::Plan;
use tt_app::sweep::runner::run_all;

fn plan() -> Plan {
    let request = SweepRequest {
        grids: vec![
            parse_grid("alpha=0.05:0.6:10").expect("a grid"),
            parse_grid("gamma=0.7:1.4:10").expect("a grid"),
        ],
        integration: Integration {
            rtol: 1e-8,
            t_end: 12.0,
            ..Integration::default()
        },
        output: "unused.csv".into(),
        ..SweepRequest::default()
    };
    let body = SweepBody::load(&request).expect("a built-in body");
    Plan::new(&request, body).expect("the benchmark's sweep is valid")
}

fn sweep(c: &mut Criterion) {
    let plan = plan();
    let mut group = c.benchmark_group("sweep_10x10_tippe_top_12s");
    group.sample_size(10);
    for threads in [1usize, 2] {
        group.bench_function(format!("threads_{threads}"), |b| {
            b.iter(|| {
                let mut inverted = 0usize;
                run_all(&plan, threads, |_, record| {
                    inverted +=
                        usize::from(record.class == tt_app::sweep::classify::Class::Inverted);
                    black_box(record);
                    Ok::<(), ()>(())
                })
                .expect("the runs are only counted");
                inverted
            })
        });
    }
    group.finish();
}

criterion_group!(benches, sweep);
criterion_main!(benches);
