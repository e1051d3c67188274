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

/// Runs the sweep of `args` (its `--output` and `--plot` are not written)
/// on `args.threads` threads (every core by default; at most one a run and
/// [`runner::MAX_THREADS`]), calling `interrupted`
/// after each run in index order: a `Some(E)` from it stops the sweep and is
/// returned as `Err(Ok(E))`.
pub fn sweep_table<E: Send>(
    args: &SweepRequest,
    interrupted: &mut dyn FnMut() -> Option<E>,
) -> Result<SweepTable, Result<E, Error>> {
    let body = SweepBody::load(args).map_err(Err)?;
    let plan = Plan::new(args, body).map_err(|e| Err(Error::Usage(e)))?;
    runner::check(&plan).map_err(|e| Err(Error::Usage(e)))?;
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
