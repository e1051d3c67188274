//! The `tt` command's logic: the command line ([`cli`]), the line-by-line
//! evaluator ([`eval`], generic over [`tt_model::ContactBody`]), the
//! integration command ([`simulate`], with its [`output`] files and [`plot`]),
//! sweeps over parameters and initial values ([`sweep`]), the paper's figures of the tippe top's analysis ([`surface`], [`potential`],
//! sharing [`figures`]), the built-in bodies' names ([`bodies`]) and what is known of each ([`registry`], with the one dispatch to their types) and bodies described in files ([`body_file`]) and their descriptions ([`describe`]) and derived equations ([`equations`]), the check of
//! `tt eval`'s answer format ([`transcript`]) and the files written whole or
//! not at all ([`atomic_file`]). The binary only parses the
//! arguments and calls [`run`].

pub mod atomic_file;
pub mod bodies;
pub mod body_file;
pub mod cli;
pub mod describe;
pub mod equations;
pub mod eval;
pub mod figures;
pub mod output;
pub mod plot;
pub mod potential;
pub mod registry;
pub mod simulate;
pub mod simulation;
pub mod surface;
pub mod sweep;
pub mod transcript;

use std::io::{self, Write};
use std::process::ExitCode;

use cli::{Cli, Command, EvalArgs};

/// Runs the parsed command line and gives the process exit status.
pub fn run(cli: Cli) -> ExitCode {
    match cli.command {
        Command::Eval(args) => run_eval(&args),
        Command::Bodies => print(&describe::bodies()),
        Command::Describe(args) => match (&args.body_file, args.body) {
            (Some(path), _) => match body_file::load(path) {
                Ok(file) => print(&body_file::describe(&file, path).unwrap_or_default()),
                Err(diagnostic) => body_file::refuse(&diagnostic),
            },
            (None, Some(body)) => print(&describe::describe(body)),
            (None, None) => ExitCode::from(2),
        },
        Command::Equations(args) if args.body_file.is_some() => {
            let path = args
                .body_file
                .as_deref()
                .unwrap_or(std::path::Path::new(""));
            match body_file::load(path) {
                Ok(file) => match body_file::equations(&file, &args) {
                    Ok(text) => print(&text),
                    Err(message) => {
                        let _ = writeln!(io::stderr(), "tt equations: {message}");
                        ExitCode::from(2)
                    }
                },
                Err(diagnostic) => body_file::refuse(&diagnostic),
            }
        }
        Command::Equations(args) => match equations::equations(&args) {
            Ok(text) => print(text),
            Err(message) => {
                let _ = writeln!(io::stderr(), "tt equations: {message}");
                ExitCode::from(2)
            }
        },
        Command::Simulate(args) => simulate::run_simulate(&args),
        Command::Surface(args) => {
            figures::run_figure("surface", || surface::surface_command(&args))
        }
        Command::Potential(args) => {
            figures::run_figure("potential", || potential::potential_command(&args))
        }
        Command::Sweep(command) => sweep::run_sweep_command(&command),
    }
}

/// `tt eval`: stdin to stdout. Exit status 0 if every line was good, 2 if
/// any was bad, 1 on an I/O error (reported on stderr).
fn run_eval(args: &EvalArgs) -> ExitCode {
    let input = io::stdin().lock();
    let output = io::stdout().lock();
    let result = match &args.body_file {
        Some(path) => match body_file::load(path) {
            Ok(file) => eval::eval_stream_with(
                Some(body_file::FileBody::new(file)),
                input,
                output,
                eval::Flush::for_stdout(),
            ),
            Err(diagnostic) => return body_file::refuse(&diagnostic),
        },
        None => eval::eval_stream_with(args.body, input, output, eval::Flush::for_stdout()),
    };
    match result {
        Ok(summary) => ExitCode::from(summary.exit_code()),
        Err(error) => {
            // Not eprintln!, which panics if stderr is gone.
            let _ = writeln!(io::stderr(), "tt eval: {error}");
            ExitCode::from(1)
        }
    }
}

/// Prints `text` on stdout (a closed stdout is not an error): exit status 0.
fn print(text: &str) -> ExitCode {
    let _ = io::stdout().lock().write_all(text.as_bytes());
    ExitCode::SUCCESS
}
