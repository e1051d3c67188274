//! `tt simulate`: integrate a body from an initial state (tt_model::simulate)
//! and report, write and plot the run. The samples are written as they are
//! made ([`sink`]), so a run of any length takes constant memory; every
//! output file is created before the run and appears under its name only
//! when complete; SIGINT and SIGTERM stop the run at its next step and what
//! was computed is written ([`signals`]).

pub(crate) mod defaults;
mod file;
pub(crate) mod progress;
pub mod signals;
pub mod sink;

use std::fmt;
use std::io::{self, Write};
use std::path::Path;

use tt_model::simulate::{
    Dynamics, EulerEquations, Options, Outcome, Sample, StopReason, VectorEquations,
    simulate_streaming,
};
use tt_model::{ContactBody, TippeTop, VectorForm};

use crate::atomic_file::AtomicFile;
use crate::figures::plot;
use crate::figures::plot::backend::{ImageFormat, image_format};
use crate::figures::plot::panels::{Offer, Panel};
use crate::output::columns::ColumnStore;
use crate::output::csv::CsvWriter;
use crate::output::json::JsonWriter;
use crate::output::{Format, Layout};
use crate::registry::BodyName;
use crate::registry::{self, BodyEntry, BodyVisitor};
use crate::requests::{BodyRef, FormName, SimulateRequest};
pub use crate::simulation::Simulation;
use defaults::values;
use sink::{DataWriter, Sink};

/// Exit status when the run stopped before `--t-end`.
pub const EXIT_STOPPED_EARLY: u8 = 3;

/// Exit status when the run reached `--t-end` but its monitors show that the
/// result cannot be trusted (unless `--ignore-monitors`).
pub const EXIT_UNTRUSTED: u8 = 4;

/// Why `tt simulate` could not do its job.
#[derive(Debug, Clone, PartialEq)]
pub enum SimulateError {
    /// A bad argument (exit status 2).
    Usage(String),
    /// An output cannot be created (exit status 1).
    Io(String),
    /// A body file that cannot be used: its diagnostic, rendered (exit status 2).
    BodyFile(String),
}

impl SimulateError {
    /// The exit status.
    pub fn exit_code(&self) -> u8 {
        match self {
            SimulateError::Usage(_) | SimulateError::BodyFile(_) => 2,
            SimulateError::Io(_) => 1,
        }
    }
}

impl fmt::Display for SimulateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimulateError::Usage(message)
            | SimulateError::Io(message)
            | SimulateError::BodyFile(message) => f.write_str(message),
        }
    }
}

/// The output format of `--output`, checked before the run.
fn output_format(path: &Path) -> Result<Format, SimulateError> {
    Format::from_path(path).ok_or_else(|| {
        SimulateError::Usage(format!(
            "--output {}: unknown extension; use .csv or .json",
            path.display()
        ))
    })
}

/// The exit status of a run that was made: 0 for a complete run that can be
/// trusted, 1 if an output could not be written, 3 if the run stopped early,
/// 4 if the monitors show that the result cannot be trusted (0 with
/// `ignore_monitors`), 130 / 143 after SIGINT / SIGTERM.
pub fn exit_code(simulation: &Simulation, ignore_monitors: bool) -> u8 {
    let outcome = &simulation.outcome;
    if !simulation.output_errors.is_empty() {
        1
    } else if let StopReason::Interrupted { .. } = outcome.stop {
        signals::received().map_or(130, signals::Signal::exit_code)
    } else if !outcome.stop.completed() {
        EXIT_STOPPED_EARLY
    } else if !simulation.warnings.is_empty() && !ignore_monitors {
        EXIT_UNTRUSTED
    } else {
        0
    }
}

/// The output files, created before the run.
struct Outputs {
    data: Option<(Format, AtomicFile)>,
    /// The samples go to columns in memory (instead of a file).
    columns: bool,
    plot: Option<PlotOutput>,
}

/// The plot file and what it shows.
struct PlotOutput {
    format: ImageFormat,
    file: AtomicFile,
    /// `--panels`, if given.
    requested: Option<Vec<String>>,
    /// The panels chosen for the body (before the run).
    panels: Vec<Panel>,
    degrees: bool,
}

impl Outputs {
    /// Checks the paths of `--output` and `--plot` and creates their files.
    fn create(args: &SimulateRequest) -> Result<Outputs, SimulateError> {
        let format = args.output.as_deref().map(output_format).transpose()?;
        let plot_format = args
            .plot
            .as_deref()
            .map(|path| image_format("--plot", path))
            .transpose()
            .map_err(SimulateError::Usage)?;
        let create = |flag: &str, path: &Path| {
            AtomicFile::create(path).map_err(|e| {
                SimulateError::Io(format!("{flag} {}: cannot be written: {e}", path.display()))
            })
        };
        let data = match (&args.output, format) {
            (Some(path), Some(format)) => Some((format, create("--output", path)?)),
            _ => None,
        };
        let plot = match (&args.plot, plot_format) {
            (Some(path), Some(format)) => Some(PlotOutput {
                format,
                file: create("--plot", path)?,
                requested: args.panels.clone(),
                panels: Vec::new(),
                degrees: args.degrees,
            }),
            _ => None,
        };
        Ok(Outputs {
            data,
            columns: false,
            plot,
        })
    }

    /// Chooses the plot's panels for a body offering `offer`: a usage error
    /// for a panel it does not have.
    fn choose_panels(&mut self, offer: &Offer) -> Result<(), SimulateError> {
        if let Some(plot) = &mut self.plot {
            plot.panels = offer
                .choose(plot.requested.as_deref())
                .map_err(SimulateError::Usage)?;
        }
        Ok(())
    }

    /// The writer of the data file for a run with columns `layout`.
    fn data_writer(&mut self, layout: &Layout) -> Result<Option<DataWriter>, SimulateError> {
        if std::mem::take(&mut self.columns) {
            return Ok(Some(DataWriter::Columns(ColumnStore::new(layout))));
        }
        let Some((format, file)) = self.data.take() else {
            return Ok(None);
        };
        let path = file.path().to_path_buf();
        let failed = |e: io::Error| {
            SimulateError::Io(format!(
                "--output {}: cannot be written: {e}",
                path.display()
            ))
        };
        Ok(Some(match format {
            Format::Csv => DataWriter::Csv(CsvWriter::new(file, layout).map_err(failed)?),
            Format::Json => {
                let folder = match path.parent() {
                    Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
                    _ => ".".into(),
                };
                DataWriter::Json(JsonWriter::new(layout, &folder).map_err(failed)?, file)
            }
        }))
    }
}

/// Everything `tt simulate` does but printing: the run, and the files of
/// `--output` and `--plot` (written whatever stopped the run).
pub fn simulate_command(args: &SimulateRequest) -> Result<Simulation, SimulateError> {
    simulate_interruptible(args, &|| false)
}

/// [`simulate_command`], stopping at the next step once `interrupted()`.
pub fn simulate_interruptible(
    args: &SimulateRequest,
    interrupted: &dyn Fn() -> bool,
) -> Result<Simulation, SimulateError> {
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
) -> Result<(Simulation, NamedColumns), SimulateError> {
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
) -> Result<(Simulation, Option<ColumnStore>), SimulateError> {
    let mut context = Context {
        outputs: &mut outputs,
        interrupted,
        body: args.body.builtin().map_or("", BodyName::name),
        planar: false,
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

/// Completes the data file and the plot, and commits them; what fails goes
/// to [`Simulation::output_errors`]. Gives the columns kept in memory, if any.
fn finish_outputs(
    simulation: &mut Simulation,
    data: Option<(DataWriter, Option<io::Error>)>,
    plot: Option<PlotOutput>,
) -> Option<ColumnStore> {
    let mut columns = None;
    if let Some((writer, error)) = data {
        let (path, result) = match writer {
            DataWriter::Columns(store) => {
                columns = Some(store);
                (std::path::PathBuf::new(), Ok(()))
            }
            DataWriter::Csv(csv) => {
                let path = csv.get_ref().path().to_path_buf();
                let result = match error {
                    Some(e) => Err(e),
                    None => csv.into_inner().and_then(|file| file.commit()),
                };
                (path, result)
            }
            DataWriter::Json(json, mut file) => {
                let path = file.path().to_path_buf();
                let result = match error {
                    Some(e) => Err(e),
                    None => json
                        .finish(simulation, &mut file)
                        .and_then(|()| file.commit()),
                };
                (path, result)
            }
        };
        if let Err(e) = result {
            simulation.output_errors.push(format!(
                "--output {}: cannot be written: {e}",
                path.display()
            ));
        }
    }
    if let Some(PlotOutput {
        format,
        mut file,
        panels,
        degrees,
        ..
    }) = plot
    {
        let path = file.path().to_path_buf();
        let result = plot::render(simulation, &panels, degrees, format).and_then(|bytes| {
            file.write_all(&bytes)
                .and_then(|()| file.commit())
                .map_err(|e| e.to_string())
        });
        if let Err(e) = result {
            simulation
                .output_errors
                .push(format!("--plot {}: cannot be written: {e}", path.display()));
        }
    }
    columns
}

/// What a run needs besides the body: where its samples go.
pub(crate) struct Context<'a> {
    outputs: &'a mut Outputs,
    interrupted: &'a dyn Fn() -> bool,
    /// The body's name (for the plot's panels).
    body: &'static str,
    /// Whether the body is planar (no phi_dot, omega3, nu_y).
    planar: bool,
    /// The data writer after the run, with its first error.
    data: Option<(DataWriter, Option<io::Error>)>,
}

/// What a run gives the command.
pub(crate) struct Ran {
    outcome: Outcome,
    plot: Vec<Sample>,
}

/// [`simulate_body`] for a built-in body's type: its vector form unless
/// `--form euler`, the Euler form of a body without one (and `--form vector`
/// refused).
struct SimulateBuiltin<'a, 'b> {
    args: &'a SimulateRequest,
    context: &'a mut Context<'b>,
}

impl BodyVisitor for SimulateBuiltin<'_, '_> {
    type Output = Result<Simulation, SimulateError>;

    fn visit<B: ContactBody>(self, entry: &'static BodyEntry) -> Self::Output {
        if self.args.integration.form == Some(FormName::Vector) {
            return Err(SimulateError::Usage(format!(
                "--form vector: the {} has only the Euler form",
                entry.name
            )));
        }
        simulate_body::<B>(self.args, entry, None, self.context)
    }

    fn visit_vector<B: VectorForm>(self, entry: &'static BodyEntry) -> Self::Output {
        simulate_body(
            self.args,
            entry,
            vector_runner::<B>(self.args),
            self.context,
        )
    }
}

/// Runs a body's vector form from an Euler initial state.
type Runner<B> = fn(B, &[f64], &Options, &mut Context<'_>) -> Result<Ran, SimulateError>;

/// The vector form's runner, unless `--form euler` asks for the Euler form.
fn vector_runner<B: VectorForm>(args: &SimulateRequest) -> Option<Runner<B>> {
    if args.integration.form == Some(FormName::Euler) {
        return None;
    }
    Some(|body, euler0, options, context| {
        let y0 = body.euler_to_vector(euler0);
        let given = B::STATE
            .iter()
            .zip(euler0)
            .filter_map(|(name, value)| {
                let slot = EULER_NAMES.iter().position(|n| n == name)?;
                Some((slot, *value))
            })
            .collect();
        run_form(&VectorEquations::new(body), &y0, given, options, context)
    })
}

/// The names of the Euler coordinates.
pub(crate) const EULER_NAMES: [&str; 6] =
    ["theta", "theta_dot", "phi_dot", "omega3", "nu_x", "nu_y"];

/// Runs `model` from `y0` (its own coordinates) with the samples going to
/// the context's outputs; `initial_euler` is the initial state as given
/// (slot, value) where the model's coordinates are not the Euler coordinates.
pub(crate) fn run_form<D: Dynamics>(
    model: &D,
    y0: &[f64],
    initial_euler: Vec<(usize, f64)>,
    options: &Options,
    context: &mut Context<'_>,
) -> Result<Ran, SimulateError> {
    let names = model.state_names();
    let layout = Layout {
        state: if names.iter().all(|n| EULER_NAMES.contains(n)) {
            Vec::new()
        } else {
            names.iter().map(|n| n.to_string()).collect()
        },
        axis: model.axis_norm(y0).is_some(),
        quantities: model
            .quantity_names()
            .iter()
            .map(|n| n.to_string())
            .collect(),
    };
    context.outputs.choose_panels(&Offer {
        body: context.body.to_string(),
        planar: context.planar,
        jellett: model.jellett(y0).is_some(),
        quantities: layout.quantities.clone(),
    })?;
    let data = context.outputs.data_writer(&layout)?;
    let plotted = context.outputs.plot.is_some();
    let mut sink = Sink::new(options, data, plotted, initial_euler, context.interrupted);
    let outcome = simulate_streaming(model, y0, options, &mut sink)
        .map_err(|e| SimulateError::Usage(e.to_string()))?;
    sink.finish(&outcome.last);
    if let Some(data) = sink.data.take() {
        context.data = Some((data, sink.data_error.take()));
    }
    Ok(Ran {
        outcome,
        plot: std::mem::take(&mut sink.plot),
    })
}

/// Builds the body `B` (of the registry entry `entry`) and its initial
/// state (Euler coordinates) from the arguments, and runs the vector form through `vector` if given, else the Euler form.
fn simulate_body<B: ContactBody>(
    args: &SimulateRequest,
    entry: &'static BodyEntry,
    vector: Option<Runner<B>>,
    context: &mut Context<'_>,
) -> Result<Simulation, SimulateError> {
    let parameters = values(
        B::PARAMETERS,
        &args.params,
        "param",
        entry.name,
        &|name, given| entry.default_parameter(name, given),
    )?;
    let initial = values(B::STATE, &args.init, "init", entry.name, &|name, given| {
        Some(entry.default_initial(name, given))
    })?;
    let numbers: Vec<f64> = parameters.iter().map(|(_, v)| *v).collect();
    let body = B::from_parameters(&numbers)
        .map_err(|e| SimulateError::Usage(format!("bad parameters: {e}")))?;
    let y0: Vec<f64> = initial.iter().map(|(_, v)| *v).collect();
    context.planar = !B::STATE.contains(&"omega3");
    let options = args.options();
    let ran = match vector {
        Some(run) => run(body, &y0, &options, context)?,
        None => run_form(
            &EulerEquations::new(body),
            &y0,
            Vec::new(),
            &options,
            context,
        )?,
    };
    let notes = inversion_notes(args.body.builtin(), &numbers, &y0);
    let warnings = ran.outcome.monitors.warnings(&options);
    Ok(Simulation {
        body: entry.name,
        parameters,
        initial,
        options,
        outcome: ran.outcome,
        plot_samples: ran.plot,
        warnings,
        notes,
        output_errors: Vec::new(),
    })
}

/// For a valid tippe top that cannot invert, why (not an error: the run goes
/// on): the moments of inertia outside 1 - alpha < gamma < 1 + alpha, or the
/// Jellett integral below the threshold above which only the inverted spinning
/// state is stable.
fn inversion_notes(body: Option<BodyName>, parameters: &[f64], euler: &[f64]) -> Vec<String> {
    if body != Some(BodyName::TippeTop) || euler.len() != 6 {
        return Vec::new();
    }
    let Ok(top) = TippeTop::from_parameters(parameters) else {
        return Vec::new();
    };
    let Ok(analysis) = tt_model::analysis::TippeTopAnalysis::new(&top) else {
        return Vec::new();
    };
    let mut notes = Vec::new();
    if !analysis.tumbling_at_every_inclination() {
        notes.push(format!(
            "this top cannot invert: gamma = I1/I3 = {:.4} is outside (1 - alpha, 1 + alpha) = ({:.4}, {:.4})",
            analysis.gamma(),
            1.0 - top.alpha,
            1.0 + top.alpha
        ));
    }
    if let Ok(threshold) = analysis.lambda_threshold() {
        let lambda = analysis.jellett(&tt_model::EulerState::from_slice(euler));
        if lambda.abs() <= threshold {
            notes.push(format!(
                "this spin cannot force inversion: |lambda| = {:.4e} is not above the threshold {:.4e} kg m^3/s",
                lambda.abs(),
                threshold
            ));
        }
    }
    notes
}
