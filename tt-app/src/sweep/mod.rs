//! `tt sweep`: many runs of one body (built-in or from a file, [`body`]) over
//! a grid, lists or a Latin hypercube of its parameters and initial values,
//! each classified ([`classify`]: inverted, tumbling, not inverted, lift-off,
//! invalid), written as one CSV row per run in index order ([`csv`]) and
//! drawn as a phase diagram ([`crate::figures::plot::phase_map`]); `--shard I/N` runs
//! one part, `tt sweep merge` joins the parts ([`merge`]). The run itself is
//! [`command`], its errors [`crate::Error`].

pub mod body;
pub mod boundaries;
pub mod classify;
pub mod command;
pub mod csv;
pub mod file;
pub mod file_run;
pub mod fingerprint;
pub mod grid;
pub mod integrate;
pub mod keys;
pub mod lhs;
pub mod merge;
pub mod plan;
pub mod point;
pub mod resume;
pub mod rows;
pub mod runner;
pub mod shard;
pub mod table;

pub use command::{Swept, sweep_command, sweep_interruptible};
