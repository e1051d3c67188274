//! The command line: `tt <SUBCOMMAND> ...`, parsed with clap's derive API.
//!
//! Each subcommand is a variant of [`Command`] with its own arguments struct;
//! a new one (such as `simulate`) is another variant beside [`Command::Eval`]
//! and another arm in [`crate::run`].

use clap::{Args, Parser, Subcommand};

use crate::bodies::BodyName;

/// Rigid bodies touching a plane: evaluate their derived equations of motion.
#[derive(Debug, Parser)]
#[command(name = "tt", version, about, propagate_version = true)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Evaluate a body's outputs at states read as JSON lines on stdin.
    ///
    /// Each input line is {"params": {...}, "state": {...}}, optionally with
    /// "body": NAME (overriding --body). Each non-blank line gets one JSON
    /// line on stdout: the outputs by name, or {"error": "line N: ..."}.
    /// Exits with 2 if any line was bad, 0 otherwise.
    Eval(EvalArgs),
}

/// The arguments of `tt eval`.
#[derive(Debug, Clone, Args)]
pub struct EvalArgs {
    /// The body of lines that do not name one with a "body" key.
    #[arg(long, value_enum)]
    pub body: Option<BodyName>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn command_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn eval_with_and_without_body() {
        let cli = Cli::try_parse_from(["tt", "eval", "--body", "gliding-hst"]).unwrap();
        let Command::Eval(args) = cli.command;
        assert_eq!(args.body, Some(BodyName::GlidingHst));
        let cli = Cli::try_parse_from(["tt", "eval"]).unwrap();
        let Command::Eval(args) = cli.command;
        assert_eq!(args.body, None);
    }

    #[test]
    fn unknown_body_is_a_usage_error() {
        let error = Cli::try_parse_from(["tt", "eval", "--body", "spinning-egg"]).unwrap_err();
        assert_eq!(error.kind(), clap::error::ErrorKind::InvalidValue);
        assert_eq!(error.exit_code(), 2);
    }

    #[test]
    fn a_subcommand_is_required() {
        let error = Cli::try_parse_from(["tt"]).unwrap_err();
        assert_eq!(error.exit_code(), 2);
    }
}
