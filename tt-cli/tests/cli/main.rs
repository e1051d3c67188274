//! The end-to-end tests of the `tt` command and its library, in one test
//! binary: each module runs the built `tt` (or calls its library) the way a
//! user does, one command or concern a module. One binary so that the test
//! build links once; `cargo test -p tt --test cli MODULE::` runs one module.

mod support;

mod body_files;
mod describe;
mod equations;
mod eval;
mod figures;
mod plots;
mod robustness;
mod simulate;
mod sweep;
mod trust;
mod trust_data;

mod trust_events;

mod trust_inputs;

mod trust_meaning;
