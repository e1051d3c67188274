//! The application of the `tt` command and the Python package `tt`, without
//! a command line: what to run is a request ([`requests`]: plain structs, the
//! values checked by [`inputs`]), and this crate runs it.
//!
//! * [`registry`]: the built-in bodies, their names ([`registry::BodyName`])
//!   and what is known of each, with the one dispatch to their types;
//! * [`simulate`]: one run, its samples written by [`output`] (CSV, JSON, the
//!   summary) and kept in a [`simulation::Simulation`];
//! * [`sweep`]: many runs of one body, classified, and the merge of a
//!   sharded sweep's parts;
//! * [`eval`]: the line-by-line evaluator (generic over
//!   [`tt_model::ContactBody`]), whose answer format [`transcript`] checks;
//! * [`describe`] (a body's description as data and text) and [`equations`]
//!   (the derived equations' text);
//! * [`body_file`]: bodies described in files, and [`loaded_file`], one read
//!   and derived once for many runs;
//! * [`figures`]: the plots of a run and of a sweep ([`figures::plot`]) and
//!   the paper's figures of the tippe top's analysis
//!   ([`figures::surface`], [`figures::potential`]);
//! * [`atomic_file`]: the files written whole or not at all.
//!
//! The command line (clap) is the `tt` crate's (tt-cli), which turns its
//! arguments into requests and prints what they give; tt-py fills the same
//! requests from Python.

#![warn(missing_docs)]

pub mod atomic_file;
pub mod body_file;
pub mod defaults;
pub mod describe;
pub mod equations;
mod error;
pub mod eval;
pub mod figures;
pub mod inputs;
pub mod loaded_file;
pub mod output;
pub mod paths;
pub mod registry;
pub mod requests;
pub mod simulate;
pub mod simulation;
pub mod sweep;
pub mod transcript;

pub use error::Error;
