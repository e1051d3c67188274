//! `tt simulate`: integrate a body from an initial state (tt_model::simulate)
//! and report, write and plot the run. The samples are written as they are
//! made ([`sink`]), so a run of any length takes constant memory; every
//! output file is created before the run and appears under its name only
//! when complete; SIGINT and SIGTERM stop the run at its next step and what
//! was computed is written ([`signals`]). The output files are `outputs`,
//! the run of one form of the equations `form`, a built-in body's run
//! `builtin` and a body file's `file`; the errors are [`crate::Error`].

mod builtin;
mod file;
pub(crate) mod form;
pub(crate) mod outputs;
pub(crate) mod progress;
pub mod signals;
pub mod sink;

use crate::Error;
use crate::output::columns::ColumnStore;
use crate::registry::{self, BodyName};
use crate::requests::{BodyRef, SimulateRequest};
pub use crate::simulation::Simulation;
use builtin::SimulateBuiltin;
use form::Context;
use outputs::{Outputs, finish_outputs};
use tt_model::simulate::StopReason;

/// Exit status when the run stopped before `--t-end`.
pub const EXIT_STOPPED_EARLY: u8 = 3;

/// Exit status when the run reached `--t-end` but its monitors show that the
/// result cannot be trusted (unless `--ignore-monitors`).
pub const EXIT_UNTRUSTED: u8 = 4;

/// The exit status of a run that was made: 0 for a complete run that can be
/// trusted, 1 if an output could not be written, 3 if the run stopped early,
/// 4 if the run disagrees with its rerun at a tighter tolerance (with
/// `--check`, whatever else happened) or if the monitors show that the
/// result cannot be trusted (0 with `ignore_monitors`), 130 / 143 after
/// SIGINT / SIGTERM (also one that arrived while the outputs were written).
pub fn exit_code(simulation: &Simulation, ignore_monitors: bool) -> u8 {
    let outcome = &simulation.outcome;
    if !simulation.output_errors.is_empty() {
        1
    } else if let StopReason::Interrupted { .. } = outcome.stop {
        signals::received().map_or(130, signals::Signal::exit_code)
    } else if let Some(signal) = signals::during_write(&outcome.stop) {
        signal.exit_code()
    } else if simulation.check_disagrees() {
        EXIT_UNTRUSTED
    } else if !outcome.stop.completed() {
        EXIT_STOPPED_EARLY
    } else if !simulation.warnings.is_empty() && !ignore_monitors {
        EXIT_UNTRUSTED
    } else {
        0
    }
}

/// Everything `tt simulate` does but printing: the run, and the files of
/// `--output` and `--plot` (written whatever stopped the run).
pub fn simulate_command(args: &SimulateRequest) -> Result<Simulation, Error> {
    simulate_interruptible(args, &|| false)
}

/// [`simulate_command`], stopping at the next step once `interrupted()`.
pub fn simulate_interruptible(
    args: &SimulateRequest,
    interrupted: &dyn Fn() -> bool,
) -> Result<Simulation, Error> {
    let outputs = Outputs::create(args)?;
    simulate_with(args, outputs, interrupted).map(|(simulation, _)| simulation)
}

/// Columns by name, in the CSV's order.
pub type NamedColumns = Vec<(String, Vec<f64>)>;

/// The run of `args`, its samples kept as columns in memory, named as
/// the CSV's columns, in their order ([`ColumnStore`]), in place of the
/// `--output` file (which is not written); `--plot` is written if given.
/// Stops at the next step once `interrupted()`.
pub fn simulate_to_columns(
    args: &SimulateRequest,
    interrupted: &dyn Fn() -> bool,
) -> Result<(Simulation, NamedColumns), Error> {
    let mut outputs = Outputs::create(args)?;
    outputs.columns = true;
    let (simulation, columns) = simulate_with(args, outputs, interrupted)?;
    Ok((
        simulation,
        columns.map(ColumnStore::into_named).unwrap_or_default(),
    ))
}

/// The run: the body chosen, its outputs finished.
fn simulate_with(
    args: &SimulateRequest,
    mut outputs: Outputs,
    interrupted: &dyn Fn() -> bool,
) -> Result<(Simulation, Option<ColumnStore>), Error> {
    let mut context = Context {
        outputs: &mut outputs,
        interrupted,
        body: args.body.builtin().map_or("", BodyName::name),
        planar: false,
        check: args.check,
        data: None,
    };
    let mut simulation = match &args.body {
        BodyRef::Loaded(loaded) => file::simulate_loaded(args, loaded, &mut context)?,
        BodyRef::File(path) => file::simulate_file(args, path, &mut context)?,
        BodyRef::Builtin(body) => registry::visit(
            *body,
            SimulateBuiltin {
                args,
                context: &mut context,
            },
        )?,
    };
    let data = context.data.take();
    let columns = finish_outputs(&mut simulation, data, outputs.plot.take());
    Ok((simulation, columns))
}
