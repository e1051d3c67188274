//! The `tt` command. Everything but the argument parsing is in the library
//! (`tt::run`).

use std::process::ExitCode;

use clap::Parser;

fn main() -> ExitCode {
    tt::run(tt::cli::Cli::parse())
}
