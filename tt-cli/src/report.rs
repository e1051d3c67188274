//! What the command prints of what tt-app gives, and the exit statuses:
//! `tt simulate`'s summary and warnings, a figure's summary and notes, a
//! sweep's summary, a body file's diagnostic. Nothing is written with
//! `println!`/`eprintln!`, which panic when the stream is gone.

use std::io::{self, Write};
use std::process::ExitCode;

use tt_app::Error;
use tt_app::figures::Written;
use tt_app::requests::SimulateRequest;
use tt_app::simulate::{Simulation, exit_code, signals, simulate_interruptible};
use tt_app::sweep::merge::merge_command;
use tt_app::sweep::sweep_interruptible;
use tt_model::simulate::StopReason;

use crate::sweep_args::{SweepAction, SweepCommand, parse_definition};

/// `tt simulate`: runs, writes, prints; the exit status: 0 for a complete
/// run that can be trusted, 1 if an output could not be written, 2 for a
/// bad argument, 3 if the run stopped early, 4 if it disagrees with its
/// rerun (`--check`) or the monitors show that the result cannot be trusted
/// (0 with `--ignore-monitors`), 130 / 143 after SIGINT / SIGTERM.
pub fn simulate(request: &SimulateRequest) -> ExitCode {
    signals::install();
    let interrupted = || signals::received().is_some();
    let simulation = match simulate_interruptible(request, &interrupted) {
        Ok(simulation) => simulation,
        Err(error) => return fail("simulate", &error),
    };
    if let Err(error) = print_summary(&simulation) {
        return fail("simulate", &error);
    }
    ExitCode::from(exit_code(&simulation, request.ignore_monitors))
}

/// Reports why `tt COMMAND` could not do its job, on stderr, and gives its
/// exit status ([`Error::exit_code`]): a body file's diagnostic as rendered,
/// any other error as `tt COMMAND: message`. The one place the command turns
/// an error into an exit status.
pub fn fail(command: &str, error: &Error) -> ExitCode {
    // Not eprintln!, which panics if stderr is gone.
    let _ = match error {
        Error::BodyFile(diagnostic) => write!(io::stderr(), "{diagnostic}"),
        _ => writeln!(io::stderr(), "tt {command}: {error}"),
    };
    ExitCode::from(error.exit_code())
}

/// Prints the summary on stdout, and on stderr why the run stopped early,
/// the warnings, and the outputs that could not be written. A closed stdout
/// (broken pipe) is not an error.
fn print_summary(simulation: &Simulation) -> Result<(), Error> {
    let summary = tt_app::output::summary(simulation);
    let mut stdout = io::stdout().lock();
    match stdout
        .write_all(summary.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
            return Err(Error::Io(format!("stdout: {e}")));
        }
        _ => {}
    }
    if let Some(check) = &simulation.check {
        // on stdout with the summary; a broken pipe is not an error
        let _ = writeln!(stdout, "check: {check}");
    }
    let mut stderr = io::stderr().lock();
    if simulation.check_disagrees() {
        let _ = writeln!(
            stderr,
            "tt simulate: warning: the run disagrees with its rerun at a 100 times tighter \
             tolerance: its result depends on the tolerance (try a smaller --rtol)"
        );
    }
    let stop = &simulation.outcome.stop;
    if let StopReason::Interrupted { .. } = stop {
        let _ = writeln!(
            stderr,
            "tt simulate: {stop}; the samples up to then are written"
        );
    } else if !stop.completed() {
        let _ = writeln!(stderr, "tt simulate: stopped early: {stop}");
    }
    if let Some(signal) = signals::during_write(stop) {
        let _ = writeln!(
            stderr,
            "tt simulate: {} arrived while the outputs were written, after the run ({stop}); \
             the outputs are complete",
            signal.name()
        );
    }
    for warning in &simulation.warnings {
        let _ = writeln!(stderr, "tt simulate: warning: {warning}");
    }
    for error in &simulation.output_errors {
        let _ = writeln!(stderr, "tt simulate: {error}");
    }
    Ok(())
}

/// Runs a figure command: prints its notes on stderr and its summary line on
/// stdout, or its error on stderr, and gives the exit status.
pub fn figure(name: &str, command: impl FnOnce() -> Result<Written, Error>) -> ExitCode {
    match command() {
        Ok(Written { summary, notes }) => {
            for note in notes {
                // Not eprintln!, which panics if stderr is gone.
                let _ = writeln!(io::stderr(), "tt {name}: note: {note}");
            }
            let mut stdout = io::stdout().lock();
            match writeln!(stdout, "{summary}").and_then(|()| stdout.flush()) {
                Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
                    let _ = writeln!(io::stderr(), "tt {name}: stdout: {e}");
                    ExitCode::from(1)
                }
                _ => ExitCode::SUCCESS,
            }
        }
        Err(error) => fail(name, &error),
    }
}

/// `tt sweep` and `tt sweep merge`: the exit status (0 done, 2 bad usage, 1
/// I/O, 4 if a run changed class under `--check`, 130 / 143 after SIGINT /
/// SIGTERM: the finished rows written).
pub fn sweep(command: &SweepCommand) -> ExitCode {
    let result = match &command.action {
        Some(SweepAction::Merge(args)) => merge_command(&args.request(), &parse_definition),
        None => {
            signals::install();
            sweep_interruptible(&command.run.request(), &signals::received)
        }
    };
    match result {
        Ok(swept) => {
            let _ = io::stdout().lock().write_all(swept.summary.as_bytes());
            if let Some((_, message)) = &swept.stopped {
                let _ = writeln!(io::stderr(), "tt sweep: {message}");
            }
            ExitCode::from(swept.exit_code())
        }
        Err(error) => fail("sweep", &error),
    }
}

/// Prints `text` on stdout (a closed stdout is not an error): exit status 0.
pub fn print(text: &str) -> ExitCode {
    let _ = io::stdout().lock().write_all(text.as_bytes());
    ExitCode::SUCCESS
}

/// Prints a body file's diagnostic (rendered) on stderr: exit status 2.
pub fn refuse(diagnostic: &str) -> ExitCode {
    let _ = write!(io::stderr(), "{diagnostic}");
    ExitCode::from(2)
}
