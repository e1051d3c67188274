//! The `tt` command: its command line ([`cli`], clap's derive API, with the
//! arguments of `tt sweep` in [`sweep_args`], the integration options they
//! share in [`integration_args`] and the value enum of `--body` in
//! [`body_arg`]), turned into tt-app's requests ([`requests`]) and run by
//! [`run`], which prints what they give and maps it to the exit status
//! ([`report`]). Everything else, from the bodies to the figures, is the
//! application crate tt-app ([`tt_app`]), which the Python package shares.
//! The binary only parses the arguments and calls [`run`].

pub mod body_arg;
pub mod cli;
pub mod integration_args;
pub mod report;
pub mod requests;
pub mod sweep_args;

use std::io;
use std::process::ExitCode;

use tt_app::eval::{Flush, eval_request};
use tt_app::figures::{potential, surface};

use cli::{Cli, Command, EvalArgs};
use report::{print, refuse};

/// Runs the parsed command line and gives the process exit status.
pub fn run(cli: Cli) -> ExitCode {
    match cli.command {
        Command::Eval(args) => run_eval(&args),
        Command::Bodies => print(&tt_app::describe::bodies()),
        Command::Describe(args) => match args.request() {
            Some(request) => match tt_app::describe::describe_request(&request) {
                Ok(text) => print(&text),
                Err(diagnostic) => refuse(&diagnostic),
            },
            None => ExitCode::from(2),
        },
        Command::Equations(args) => match args.request() {
            Some(request) => match tt_app::equations::equations(&request) {
                Ok(text) => print(&text),
                Err(error) => report::fail("equations", &error),
            },
            None => ExitCode::from(2),
        },
        Command::Simulate(args) => report::simulate(&args.request()),
        Command::Surface(args) => {
            report::figure("surface", || surface::surface_command(&args.request()))
        }
        Command::Potential(args) => report::figure("potential", || {
            potential::potential_command(&args.request())
        }),
        Command::Sweep(command) => report::sweep(&command),
    }
}

/// `tt eval`: stdin to stdout. Exit status 0 if every line was good, 2 if
/// any was bad, 1 on an I/O error (reported on stderr).
fn run_eval(args: &EvalArgs) -> ExitCode {
    let input = io::stdin().lock();
    let output = io::stdout().lock();
    match eval_request(&args.request(), input, output, Flush::for_stdout()) {
        Ok(summary) => ExitCode::from(summary.exit_code()),
        Err(error) => report::fail("eval", &error),
    }
}
