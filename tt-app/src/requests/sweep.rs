//! [`SweepRequest`] and [`MergeRequest`]: many runs of one body, classified,
//! and the parts of a sharded sweep joined.

use std::path::PathBuf;

use super::{BodyRef, Integration};
use crate::sweep::grid::{AxisSpec, RangeSpec};
use crate::sweep::shard::Shard;

/// A sweep (`tt sweep`, `tt.sweep()`).
#[derive(Debug, Clone)]
pub struct SweepRequest {
    /// The body: a built-in one or a body file (read and derived once).
    pub body: BodyRef,
    /// The FNV-1a hash that the body file's content must have.
    pub body_file_hash: Option<u64>,
    /// The axes of values given by start, end and count.
    pub grids: Vec<AxisSpec>,
    /// The axes of given values (after the grids).
    pub lists: Vec<AxisSpec>,
    /// Latin hypercube sampling: this many points over `ranges`.
    pub lhs: Option<u64>,
    /// The keys' intervals of the Latin hypercube.
    pub ranges: Vec<RangeSpec>,
    /// The Latin hypercube's seed.
    pub seed: u64,
    /// The parameters held fixed.
    pub params: Vec<(String, f64)>,
    /// The initial coordinates held fixed.
    pub init: Vec<(String, f64)>,
    /// How each run is integrated.
    pub integration: Integration,
    /// The part run here (`None`: the whole sweep).
    pub shard: Option<Shard>,
    /// The number of threads (`None`: every core).
    pub threads: Option<u16>,
    /// The CSV file of one row per run.
    pub output: PathBuf,
    /// The phase diagram's file (.svg or .png).
    pub plot: Option<PathBuf>,
    /// A part of this sweep written before (interrupted): its rows are kept,
    /// only the runs after them are made.
    pub resume: Option<PathBuf>,
    /// Run each point again at rtol and atol
    /// `tt_model::simulate::CHECK_FACTOR` times smaller and write that run's
    /// class too (`class_at_check`), so that the cells whose class depends
    /// on the tolerance show.
    pub check: bool,
}

impl Default for SweepRequest {
    /// The command's defaults: the tippe top, no axis, `sweep.csv`.
    fn default() -> Self {
        SweepRequest {
            body: BodyRef::default(),
            body_file_hash: None,
            grids: Vec::new(),
            lists: Vec::new(),
            lhs: None,
            ranges: Vec::new(),
            seed: 0,
            params: Vec::new(),
            init: Vec::new(),
            integration: Integration::default(),
            shard: None,
            threads: None,
            output: PathBuf::from("sweep.csv"),
            plot: None,
            resume: None,
            check: false,
        }
    }
}

/// The parts of a sharded sweep joined (`tt sweep merge`).
#[derive(Debug, Clone, Default)]
pub struct MergeRequest {
    /// The parts (the CSV files of the shards), in any order.
    pub parts: Vec<PathBuf>,
    /// The merged CSV's file.
    pub output: Option<PathBuf>,
    /// The phase diagram's file.
    pub plot: Option<PathBuf>,
}
