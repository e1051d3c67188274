//! `tt simulate`: integrate a body from an initial state (tt_model::simulate)
//! and report, write and plot the run.

use std::fmt;
use std::io::{self, IsTerminal, Write};
use std::path::Path;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use indicatif::ProgressBar;
use tt_model::simulate::{
    simulate_observed, EulerForm, InputError, Method, Options, Outcome, Sample, VectorEquations,
};
use tt_model::{
    ContactBody, EccentricCylinder, EulerDisk, EulerDiskGliding, GlidingHst, RollingTippeTop,
    SpinningEgg, TippeTop, VectorForm,
};

use crate::bodies::BodyName;
use crate::cli::{FormName, MethodName, SimulateArgs};
use crate::output::{self, Format};
use crate::plot;

/// Exit status when the run stopped before `--t-end`.
pub const EXIT_STOPPED_EARLY: u8 = 3;

/// How long a run goes before it shows a progress bar (on a terminal).
const PROGRESS_AFTER: Duration = Duration::from_millis(500);

/// A run that was made: what it was made from and its outcome.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The body's name.
    pub body: &'static str,
    /// The parameters, in the body's order.
    pub parameters: Vec<(&'static str, f64)>,
    /// The initial state, in the body's order.
    pub initial: Vec<(&'static str, f64)>,
    /// The options.
    pub options: Options,
    /// The outcome.
    pub outcome: Outcome,
    /// What the paper's analysis says of this run (for the tippe top: whether it can invert).
    pub notes: Vec<String>,
}

/// Why `tt simulate` could not do its job.
#[derive(Debug, Clone, PartialEq)]
pub enum SimulateError {
    /// A bad argument (exit status 2).
    Usage(String),
    /// Writing an output failed (exit status 1).
    Io(String),
}

impl SimulateError {
    /// The exit status.
    pub fn exit_code(&self) -> u8 {
        match self {
            SimulateError::Usage(_) => 2,
            SimulateError::Io(_) => 1,
        }
    }
}

impl fmt::Display for SimulateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimulateError::Usage(message) | SimulateError::Io(message) => f.write_str(message),
        }
    }
}

/// The default parameters of `body`, as a function of the parameters given
/// so far (the moments of inertia default to the paper's fractions of
/// `m R^2` with the `m` and `R` in force).
fn default_parameter(body: BodyName, name: &str, given: &dyn Fn(&str) -> f64) -> Option<f64> {
    let m = || given("m");
    Some(match (body, name) {
        // a uniform prolate spheroid, 2 by 3 cm, of 50 g
        (BodyName::SpinningEgg, "m") => 0.05,
        (BodyName::SpinningEgg, "a") => 0.02,
        (BodyName::SpinningEgg, "b") => 0.03,
        (BodyName::SpinningEgg, "h") => 0.0,
        (BodyName::SpinningEgg, "I1") => m() * (given("a").powi(2) + given("b").powi(2)) / 5.0,
        (BodyName::SpinningEgg, "I3") => 0.4 * m() * given("a").powi(2),
        // a uniform thin disk of 4 cm radius and 100 g
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "m") => 0.1,
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "R") => 0.04,
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "I1") => 0.25 * m() * given("R").powi(2),
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "I3") => 0.5 * m() * given("R").powi(2),
        (_, "m") => 0.02,
        (_, "g") => 9.81,
        (_, "mu") => 0.3,
        (BodyName::TippeTop | BodyName::RollingTippeTop | BodyName::EccentricCylinder, "R") => 0.02,
        (BodyName::TippeTop | BodyName::RollingTippeTop | BodyName::EccentricCylinder, "alpha") => {
            0.3
        }
        (BodyName::TippeTop | BodyName::RollingTippeTop, "I1") => {
            235.0 / 625.0 * m() * given("R").powi(2)
        }
        (BodyName::TippeTop | BodyName::RollingTippeTop, "I3") => 0.4 * m() * given("R").powi(2),
        (BodyName::GlidingHst, "l") => 0.02,
        (BodyName::GlidingHst, "I1") => 235.0 / 625.0 * m() * given("l").powi(2),
        (BodyName::GlidingHst, "I3") => 0.4 * m() * given("l").powi(2),
        (BodyName::EccentricCylinder, "I") => 0.4 * m() * given("R").powi(2),
        _ => return None,
    })
}

/// The default initial value of a state coordinate (given the others): the
/// paper's tippe top at theta = 0.1 spinning at 155 rad/s; the egg lying
/// near its side (theta = 1.4) spun about the vertical at 80 rad/s, fast
/// enough to rise; the disks tilted by 1 rad, rolling at 20 rad/s about their axis.
fn default_initial(body: BodyName, name: &str, given: &dyn Fn(&str) -> f64) -> f64 {
    match (body, name) {
        (BodyName::SpinningEgg, "theta") => 1.4,
        (BodyName::SpinningEgg, "phi_dot") => 80.0,
        (BodyName::SpinningEgg, "omega3") => given("phi_dot") * given("theta").cos(),
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "theta") => 1.0,
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "omega3") => 20.0,
        (_, "theta") => 0.1,
        (_, "omega3") => 155.0,
        _ => 0.0,
    }
}

/// A default value: `default(name, given)` with `given` giving the values
/// of the other keys, explicit or default.
type Default<'a> = &'a dyn Fn(&str, &dyn Fn(&str) -> f64) -> Option<f64>;

/// The values for `names`: the `given` ones, the defaults for the others.
/// `what` names the flag in messages.
fn values(
    names: &'static [&'static str],
    given: &[(String, f64)],
    what: &str,
    body: BodyName,
    default: Default<'_>,
) -> Result<Vec<(&'static str, f64)>, SimulateError> {
    if let Some((key, _)) = given.iter().find(|(key, _)| !names.contains(&key.as_str())) {
        return Err(SimulateError::Usage(format!(
            "unknown {what} key {key:?} for {}; expected one of {}",
            body.name(),
            names.join(", ")
        )));
    }
    let explicit = |name: &str| {
        given
            .iter()
            .rev()
            .find(|(key, _)| key == name)
            .map(|(_, v)| *v)
    };
    // Defaults may depend on other parameters (given or default, one level).
    let lookup = |name: &str| {
        explicit(name)
            .or_else(|| default(name, &|_| f64::NAN))
            .unwrap_or(f64::NAN)
    };
    names
        .iter()
        .map(|name| {
            let value = explicit(name)
                .or_else(|| default(name, &lookup))
                .ok_or_else(|| {
                    SimulateError::Usage(format!(
                        "{what} {name} has no default for {}; pass --{what} {name}=VALUE",
                        body.name()
                    ))
                })?;
            Ok((*name, value))
        })
        .collect()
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

/// `tt simulate`: runs, writes, prints; the exit status.
pub fn run_simulate(args: &SimulateArgs) -> ExitCode {
    match simulate_command(args).and_then(|simulation| print_summary(&simulation)) {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(EXIT_STOPPED_EARLY),
        Err(error) => {
            // Not eprintln!, which panics if stderr is gone.
            let _ = writeln!(io::stderr(), "tt simulate: {error}");
            ExitCode::from(error.exit_code())
        }
    }
}

/// Prints the summary on stdout, and on stderr why the run stopped early if
/// it did; whether the run completed. A closed stdout (broken pipe) is not an error.
fn print_summary(simulation: &Simulation) -> Result<bool, SimulateError> {
    let summary = output::summary(simulation);
    let mut stdout = io::stdout().lock();
    match stdout
        .write_all(summary.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
            return Err(SimulateError::Io(format!("stdout: {e}")))
        }
        _ => {}
    }
    let completed = simulation.outcome.stop.completed();
    if !completed {
        let _ = writeln!(
            io::stderr(),
            "tt simulate: stopped early: {}",
            simulation.outcome.stop
        );
    }
    Ok(completed)
}

/// Everything `tt simulate` does but printing: the run, and the files of
/// `--output` and `--plot` (written whatever stopped the run).
pub fn simulate_command(args: &SimulateArgs) -> Result<Simulation, SimulateError> {
    let format = args.output.as_deref().map(output_format).transpose()?;
    if let Some(path) = &args.plot {
        if !path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"))
        {
            return Err(SimulateError::Usage(format!(
                "--plot {}: the plot is an SVG file; use a path ending in .svg",
                path.display()
            )));
        }
    }
    let simulation = match args.body {
        BodyName::TippeTop => simulate_body::<TippeTop>(args, vector_runner::<TippeTop>(args))?,
        BodyName::GlidingHst => {
            simulate_body::<GlidingHst>(args, vector_runner::<GlidingHst>(args))?
        }
        BodyName::SpinningEgg => {
            simulate_body::<SpinningEgg>(args, vector_runner::<SpinningEgg>(args))?
        }
        BodyName::EulerDiskGliding => {
            simulate_body::<EulerDiskGliding>(args, vector_runner::<EulerDiskGliding>(args))?
        }
        BodyName::EulerDisk => simulate_body::<EulerDisk>(args, vector_runner::<EulerDisk>(args))?,
        BodyName::RollingTippeTop => {
            simulate_body::<RollingTippeTop>(args, vector_runner::<RollingTippeTop>(args))?
        }
        BodyName::EccentricCylinder => {
            if args.form == Some(FormName::Vector) {
                return Err(SimulateError::Usage(format!(
                    "--form vector: the {} has only the Euler form",
                    args.body.name()
                )));
            }
            simulate_body::<EccentricCylinder>(args, None)?
        }
    };
    if let (Some(path), Some(format)) = (&args.output, format) {
        output::write_file(path, format, &simulation)
            .map_err(|e| SimulateError::Io(format!("--output {}: {e}", path.display())))?;
    }
    if let Some(path) = &args.plot {
        plot::write_svg(path, &simulation)
            .map_err(|e| SimulateError::Io(format!("--plot {}: {e}", path.display())))?;
    }
    Ok(simulation)
}

/// Runs a body's vector form from an Euler initial state.
type Runner<B> = fn(B, &[f64], &Options, &mut dyn FnMut(&Sample)) -> Result<Outcome, InputError>;

/// The vector form's runner, unless `--form euler` asks for the Euler form.
fn vector_runner<B: VectorForm>(args: &SimulateArgs) -> Option<Runner<B>> {
    if args.form == Some(FormName::Euler) {
        return None;
    }
    Some(|body, y0, options, observe| {
        let v0 = body.euler_to_vector(y0);
        simulate_observed(&VectorEquations::new(body), &v0, options, observe)
    })
}

/// Builds the body `B` and its initial state (Euler coordinates) from the
/// arguments, and runs the vector form through `vector` if given, else the Euler form.
pub fn simulate_body<B: ContactBody>(
    args: &SimulateArgs,
    vector: Option<Runner<B>>,
) -> Result<Simulation, SimulateError> {
    let parameters = values(
        B::PARAMETERS,
        &args.params,
        "param",
        args.body,
        &|name, given| default_parameter(args.body, name, given),
    )?;
    let initial = values(B::STATE, &args.init, "init", args.body, &|name, given| {
        Some(default_initial(args.body, name, given))
    })?;
    let numbers: Vec<f64> = parameters.iter().map(|(_, v)| *v).collect();
    let body = B::from_parameters(&numbers)
        .map_err(|e| SimulateError::Usage(format!("bad parameters: {e}")))?;
    let y0: Vec<f64> = initial.iter().map(|(_, v)| *v).collect();
    let options = Options {
        t_end: args.t_end,
        rtol: args.rtol,
        atol: args.atol,
        dt: args.dt,
        method: match args.method {
            MethodName::Dop853 => Method::Dop853,
            MethodName::Radau5 => Method::Radau5,
        },
        max_steps: args.max_steps,
    };
    let mut progress = Progress::new(options.sample_count());
    let mut observe = |sample: &Sample| progress.update(sample);
    let outcome = match vector {
        Some(run) => run(body, &y0, &options, &mut observe),
        None => simulate_observed(&EulerForm::new(body), &y0, &options, &mut observe),
    }
    .map_err(|e| SimulateError::Usage(e.to_string()))?;
    progress.finish();
    let notes = inversion_notes(args.body, &numbers, &y0);
    Ok(Simulation {
        body: args.body.name(),
        parameters,
        initial,
        options,
        outcome,
        notes,
    })
}

/// For a valid tippe top that cannot invert, why (not an error: the run goes
/// on): the moments of inertia outside 1 - alpha < gamma < 1 + alpha, or the
/// Jellett integral below the threshold above which only the inverted spinning
/// state is stable.
fn inversion_notes(body: BodyName, parameters: &[f64], euler: &[f64]) -> Vec<String> {
    if body != BodyName::TippeTop || euler.len() != 6 {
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

/// A progress bar on stderr, shown only on a terminal and only once the run
/// has lasted [`PROGRESS_AFTER`].
struct Progress {
    start: Instant,
    total: usize,
    done: u64,
    terminal: bool,
    bar: Option<ProgressBar>,
}

impl Progress {
    fn new(total: usize) -> Self {
        Progress {
            start: Instant::now(),
            total,
            done: 0,
            terminal: io::stderr().is_terminal(),
            bar: None,
        }
    }

    fn update(&mut self, _sample: &Sample) {
        self.done += 1;
        if !self.terminal {
            return;
        }
        if self.bar.is_none() && self.start.elapsed() >= PROGRESS_AFTER {
            self.bar = Some(ProgressBar::new(self.total as u64));
        }
        if let Some(bar) = &self.bar {
            bar.set_position(self.done);
        }
    }

    fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tippe_top_defaults_are_the_papers() {
        let parameters = values(
            TippeTop::PARAMETERS,
            &[],
            "param",
            BodyName::TippeTop,
            &|n, g| default_parameter(BodyName::TippeTop, n, g),
        )
        .unwrap();
        let get = |name: &str| parameters.iter().find(|(n, _)| *n == name).unwrap().1;
        assert_eq!(get("m"), 0.02);
        assert_eq!(get("R"), 0.02);
        assert_eq!(get("alpha"), 0.3);
        assert_eq!(get("mu"), 0.3);
        assert_eq!(get("g"), 9.81);
        assert!((get("I1") - 235.0 / 625.0 * 0.02 * 0.0004).abs() < 1e-20);
        assert!((get("I3") - 0.4 * 0.02 * 0.0004).abs() < 1e-20);
    }

    #[test]
    fn inertia_follows_the_given_mass_and_radius() {
        let given = [("m".to_string(), 0.1), ("R".to_string(), 0.03)];
        let parameters = values(
            TippeTop::PARAMETERS,
            &given,
            "param",
            BodyName::TippeTop,
            &|n, g| default_parameter(BodyName::TippeTop, n, g),
        )
        .unwrap();
        let get = |name: &str| parameters.iter().find(|(n, _)| *n == name).unwrap().1;
        assert!((get("I3") - 0.4 * 0.1 * 0.0009).abs() < 1e-18);
    }

    #[test]
    fn unknown_keys_are_named() {
        let given = [("mass".to_string(), 1.0)];
        let error = values(
            TippeTop::PARAMETERS,
            &given,
            "param",
            BodyName::TippeTop,
            &|n, g| default_parameter(BodyName::TippeTop, n, g),
        )
        .unwrap_err();
        assert_eq!(
            error,
            SimulateError::Usage(
                "unknown param key \"mass\" for tippe-top; expected one of m, g, R, alpha, I1, I3, mu"
                    .into()
            )
        );
        assert_eq!(error.exit_code(), 2);
    }

    #[test]
    fn every_body_has_defaults() {
        for body in BodyName::ALL {
            let names = match body {
                BodyName::TippeTop => TippeTop::PARAMETERS,
                BodyName::GlidingHst => GlidingHst::PARAMETERS,
                BodyName::EccentricCylinder => EccentricCylinder::PARAMETERS,
                BodyName::RollingTippeTop => RollingTippeTop::PARAMETERS,
                BodyName::SpinningEgg => SpinningEgg::PARAMETERS,
                BodyName::EulerDisk => EulerDisk::PARAMETERS,
                BodyName::EulerDiskGliding => EulerDiskGliding::PARAMETERS,
            };
            let parameters = values(names, &[], "param", body, &|n, g| {
                default_parameter(body, n, g)
            })
            .unwrap();
            assert!(
                parameters.iter().all(|(_, v)| v.is_finite() && *v >= 0.0),
                "{parameters:?}"
            );
        }
    }
}
