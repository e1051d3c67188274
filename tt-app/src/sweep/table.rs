//! A sweep's rows in memory instead of a CSV file (the Python package's
//! `tt.sweep`): the same plan, runs and records as `tt sweep`, in index order.

use super::body::SweepBody;
use super::classify::Record;
use super::plan::Plan;
use super::runner;
use crate::Error;
use crate::requests::SweepRequest;

/// The rows of a sweep: the swept keys' names (the CSV's columns after
/// `index`), and for each run its index, its swept values and its record.
#[derive(Debug, Clone)]
pub struct SweepTable {
    /// The swept keys, in column order (`alpha`, `gamma`, `init.omega3`, ...).
    pub keys: Vec<String>,
    /// Each run of this part of the sweep: index, swept values, record.
    pub rows: Vec<(usize, Vec<f64>, Record)>,
    /// The threads the runs were spread over.
    pub threads: usize,
}

/// What a sweep would run, checked as [`sweep_table`] checks it before its
/// first run (the body loaded, the plan made, the options and the first
/// run's point valid) but without running anything.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SweepOutline {
    /// The swept keys, in column order.
    pub keys: Vec<String>,
    /// The runs of the whole sweep (all its parts).
    pub runs: usize,
}

/// The body and plan of `args`, checked.
fn plan(args: &SweepRequest) -> Result<Plan, Error> {
    let body = SweepBody::load(args)?;
    let plan = Plan::new(args, body).map_err(Error::Usage)?;
    runner::check(&plan).map_err(Error::Usage)?;
    Ok(plan)
}

/// The keys and the number of runs of the sweep of `args`, refused as
/// [`sweep_table`] would refuse it: a bad argument shows before any run,
/// here or on another machine.
pub fn sweep_outline(args: &SweepRequest) -> Result<SweepOutline, Error> {
    let plan = plan(args)?;
    Ok(SweepOutline {
        keys: plan.keys.iter().map(|k| k.name()).collect(),
        runs: plan.runs,
    })
}

/// Runs the sweep of `args` (its `--output` and `--plot` are not written;
/// `args.shard`, if given, runs that part only, the rows of `tt sweep
/// --shard I/N`) on `args.threads` threads (every core by default; at most
/// one a run and [`runner::MAX_THREADS`]), calling `interrupted`
/// after each run in index order: a `Some(E)` from it stops the sweep and is
/// returned as `Err(Ok(E))`.
pub fn sweep_table<E: Send>(
    args: &SweepRequest,
    interrupted: &mut dyn FnMut() -> Option<E>,
) -> Result<SweepTable, Result<E, Error>> {
    let plan = plan(args).map_err(Err)?;
    let (threads, _) = runner::thread_count(args.threads, plan.shard.len(plan.runs));
    let mut rows = Vec::with_capacity(plan.shard.len(plan.runs));
    runner::run_all(&plan, threads, |index, record| {
        rows.push((index, plan.values(index), record));
        interrupted().map_or(Ok(()), Err)
    })
    .map_err(Ok)?;
    Ok(SweepTable {
        keys: plan.keys.iter().map(|k| k.name()).collect(),
        rows,
        threads,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::requests::Integration;
    use crate::sweep::grid::parse_grid;
    use crate::sweep::shard::Shard;

    fn request(grids: &[&str]) -> SweepRequest {
        SweepRequest {
            grids: grids.iter().map(|g| parse_grid(g).unwrap()).collect(),
            integration: Integration {
                t_end: 0.5,
                rtol: 1e-6,
                ..Integration::default()
            },
            threads: Some(1),
            ..SweepRequest::default()
        }
    }

    #[test]
    fn the_outline_is_the_plan_and_a_shard_its_part_of_the_rows() {
        let args = request(&["alpha=0.1:0.5:3", "gamma=0.8:1.3:2"]);
        let outline = sweep_outline(&args).unwrap();
        assert_eq!(outline.keys, ["alpha", "gamma"]);
        assert_eq!(outline.runs, 6);
        let never = &mut || None::<()>;
        let whole = sweep_table(&args, never).unwrap();
        let part = sweep_table(
            &SweepRequest {
                shard: Some(Shard { part: 2, count: 4 }),
                ..args.clone()
            },
            never,
        )
        .unwrap();
        let indices: Vec<usize> = part.rows.iter().map(|(i, _, _)| *i).collect();
        assert_eq!(indices, [1, 5]);
        for (i, values, record) in &part.rows {
            let (j, whole_values, whole_record) = &whole.rows[*i];
            assert_eq!((i, values), (j, whole_values));
            assert_eq!(
                record.theta_final.map(f64::to_bits),
                whole_record.theta_final.map(f64::to_bits)
            );
        }
    }

    #[test]
    fn the_outline_refuses_what_the_sweep_refuses() {
        let unknown = sweep_outline(&request(&["alpah=0.1:0.5:3"])).unwrap_err();
        assert!(unknown.to_string().contains("alpah"), "{unknown}");
    }
}
