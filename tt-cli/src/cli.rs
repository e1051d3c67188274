//! The command line: `tt <SUBCOMMAND> ...`, parsed with clap's derive API.
//!
//! Each subcommand is a variant of [`Command`] with its own arguments struct,
//! and an arm in [`crate::run`], which turns it into a request of tt-app
//! ([`crate::requests`]). The values are checked by tt-app's
//! [`tt_app::inputs`] (re-exported here: [`parse_key_value`],
//! [`parse_positive`]), as the Python package checks them.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::body_arg::BodyArg;
pub use crate::integration_args::{FormName, IntegrationArgs, MethodName};
pub use tt_app::inputs::{parse_key_value, parse_positive};

/// Rigid bodies touching a plane: evaluate and integrate their derived equations of motion.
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
    /// Blank means empty or only spaces, tabs and CRs. A line longer than
    /// 1 MiB, not UTF-8, starting with a byte-order mark or giving a key
    /// twice is a bad line. Answers are written at once on a terminal, and
    /// otherwise whenever tt has answered all the input it has read.
    /// Exits with 2 if any line was bad, 0 otherwise.
    Eval(EvalArgs),
    /// List the built-in bodies, one line each.
    Bodies,
    /// Describe a built-in body: its parameters with defaults and units, its
    /// state and outputs, what the engine proves conserved, and the
    /// description it was derived from.
    Describe(DescribeArgs),
    /// Print a built-in body's equations of motion as the engine derived them.
    ///
    /// Each unknown solved (g_n as one fraction, each highest derivative in
    /// terms of the unknowns before it), then the energy, the Jellett
    /// integral and the declared quantities, with the square roots and
    /// shared determinants as named definitions. --format text (default)
    /// writes one `name = expression` a line in the description language,
    /// --format latex an align* environment with the paper's symbols.
    /// --form vector prints the vector form instead (g_n and the rates of L,
    /// e3 and r'). Exits with 2 for a body without that form.
    Equations(EquationsArgs),
    /// Integrate a body's equations of motion from an initial state.
    ///
    /// The defaults are the paper's tippe top (m = 0.02 kg, R = 0.02 m,
    /// alpha = 0.3, I1 = 235/625 m R^2, I3 = 2/5 m R^2, mu = 0.3, g = 9.81)
    /// started at theta = 0.1 rad, omega3 = 155 rad/s, everything else 0,
    /// from t = 0 to 12 s at rtol 1e-10. The other bodies (--body) have
    /// defaults of their own: the egg is 2 by 3 cm and 50 g, lying near its
    /// side (theta = 1.4) spun about the vertical at 80 rad/s; the disks are
    /// 4 cm in radius and 100 g, tilted by 1 rad and rolling at omega3 = 20
    /// rad/s. Prints a summary; --output writes the samples (every --dt
    /// seconds, and the final state) as CSV or JSON as they are made, --plot
    /// an SVG or PNG plot (--panels, --degrees); both files are created before the run and appear under their
    /// names only when complete. Exits with 0 if the run reached --t-end and
    /// its monitors agree with the tolerance, 4 if they do not (the Jellett
    /// integral drifted, the energy rose, |e3| left 1: the result cannot be
    /// trusted; 0 with --ignore-monitors), 3 if it stopped early (the body
    /// left the plane, left the domain of its description -- a disk landing
    /// flat, a gliding top whose centre of mass reaches the plane --, the
    /// model stopped being defined, the solver failed: the samples up to then
    /// are still written), 2 for a bad argument (also an initial state outside
    /// the body's domain), 1 if an output cannot be written, 130 / 143 after
    /// SIGINT / SIGTERM (the run stops at its next step and what it computed
    /// is written).
    Simulate(SimulateArgs),
    /// Draw the minimal surface F(D, lambda) of the tippe top (the paper's Fig. 3) as SVG or PNG.
    ///
    /// F(D, lambda) = min over z = cos(theta) in (-1, 1) of the effective
    /// potential V(z, D, lambda) of the main equation, as a heat map over
    /// D (the Routh function) and lambda (the Jellett integral), from lambda = 0
    /// to 1.25 times the --lambda of the marked inversion (default 10
    /// lambda_thres). The spinning lines theta = 0 and theta = pi, the
    /// inversion from D_0 to D_1 and lambda_thres are marked. The parameters
    /// default to the paper's tippe top (mu plays no part) and are checked as
    /// by tt simulate (m, g, R, I1, I3 > 0, 0 <= alpha < 1, I3 <= 2 I1,
    /// mu >= 0). Without --lambda, lambda_thres must exist: not for gamma =
    /// I1/I3 >= 1 + alpha, nor for alpha = 0 (the upright and inverted top are
    /// mirror images). A top outside 1 - alpha < gamma < 1 + alpha cannot
    /// invert: its surface is drawn without an inversion, and a note on stderr
    /// says so; so does one for a --lambda not above lambda_thres, where the
    /// inversion is marked but not forced. The file is opened before anything
    /// is computed and written whole or not at all (a temporary file beside
    /// it, renamed). Exits with 2 for a bad argument, 1 if the file cannot be
    /// written.
    Surface(SurfaceArgs),
    /// Draw the effective potential V(cos theta, D, lambda) against theta (the paper's Fig. 4) as SVG or PNG.
    ///
    /// One curve for each of --curves values of D from D_0 (spinning upright)
    /// to D_1 (spinning inverted) at the Jellett integral --lambda (default 10
    /// lambda_thres), and the path of the minimum of V. The parameters
    /// default to the paper's tippe top (mu plays no part) and are checked as
    /// by tt simulate (m, g, R, I1, I3 > 0, 0 <= alpha < 1, I3 <= 2 I1,
    /// mu >= 0). The figure is the potential along an inversion, so a top
    /// that cannot invert, outside 1 - alpha < gamma = I1/I3 < 1 + alpha
    /// (alpha = 0 among them), is refused; a --lambda not above lambda_thres
    /// is drawn with a note on stderr that this spin does not force the
    /// inversion. The file is opened before anything is computed and written
    /// whole or not at all. Exits with 2 for a bad argument, 1 if the file
    /// cannot be written.
    Potential(PotentialArgs),
    /// Run a body over a grid, lists or a Latin hypercube of its parameters
    /// and initial values, and classify each run: inverted, tumbling,
    /// not_inverted, lift_off or invalid (docs/sweeps.md).
    ///
    /// The body is a built-in one (--body) or one described in a file
    /// (--body-file), read and derived once when the sweep starts. Writes one
    /// CSV row per run (--output, default sweep.csv) in index order as the
    /// runs finish, on every core (--threads), and with --plot the phase
    /// diagram of a two-axis sweep, with the paper's boundaries gamma = 1 -
    /// alpha, gamma = 1 + alpha and |lambda| = lambda_thres for the built-in
    /// tippe top. --shard I/N runs part I of N; `tt sweep merge` joins
    /// the parts. A run that fails is classified invalid, with its reason.
    /// Exits with 0 when written, 2 for a bad argument or a body file that
    /// cannot be used, 1 if a file cannot be written.
    Sweep(crate::sweep_args::SweepCommand),
}

/// The arguments of `tt describe`.
#[derive(Debug, Clone, Args)]
pub struct DescribeArgs {
    /// The body.
    #[arg(long, value_enum, required_unless_present = "body_file")]
    pub body: Option<BodyArg>,
    /// A body described in a file instead (docs/body-files.md).
    #[arg(long, value_name = "PATH", conflicts_with = "body")]
    pub body_file: Option<PathBuf>,
}

/// The arguments of `tt equations`.
#[derive(Debug, Clone, Args)]
pub struct EquationsArgs {
    /// The body.
    #[arg(long, value_enum, required_unless_present = "body_file")]
    pub body: Option<BodyArg>,
    /// A body described in a file instead (docs/body-files.md).
    #[arg(long, value_name = "PATH", conflicts_with = "body")]
    pub body_file: Option<PathBuf>,
    /// How to write the equations.
    #[arg(long, value_enum, default_value_t = EquationFormat::Text)]
    pub format: EquationFormat,
    /// Which form: the Euler angles (default) or the vector form (L, e3, r'),
    /// which every body but the eccentric cylinder has.
    #[arg(long, value_enum, default_value_t = FormName::Euler)]
    pub form: FormName,
}

/// The format of `tt equations`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EquationFormat {
    /// One `name = expression` a line, in the description language.
    Text,
    /// LaTeX with the paper's symbols.
    Latex,
}

/// The arguments of `tt surface`.
#[derive(Debug, Clone, Args)]
pub struct SurfaceArgs {
    /// Write the figure to PATH: SVG if it ends in .svg, PNG if in .png.
    #[arg(long, value_name = "PATH", default_value = "surface.svg")]
    pub output: PathBuf,
    /// A tippe top parameter, KEY=VALUE (repeatable; m, g, R, alpha, I1, I3, mu).
    #[arg(long = "param", value_name = "KEY=VALUE", value_parser = parse_key_value)]
    pub params: Vec<(String, f64)>,
    /// The Jellett integral of the marked inversion, the lambda axis reaching 1.25 times it (kg m^3/s; default 10 lambda_thres, or the run's with --trajectory).
    #[arg(long, value_parser = parse_positive, allow_negative_numbers = true)]
    pub lambda: Option<f64>,
    /// Draw the path (D(t), lambda(t)) of a tippe top's run (the CSV of `tt simulate --output`, made with the same --param).
    #[arg(long, value_name = "RUN.csv")]
    pub trajectory: Option<PathBuf>,
}

/// The arguments of `tt potential`.
#[derive(Debug, Clone, Args)]
pub struct PotentialArgs {
    /// Write the figure to PATH: SVG if it ends in .svg, PNG if in .png.
    #[arg(long, value_name = "PATH", default_value = "potential.svg")]
    pub output: PathBuf,
    /// A tippe top parameter, KEY=VALUE (repeatable; m, g, R, alpha, I1, I3, mu).
    #[arg(long = "param", value_name = "KEY=VALUE", value_parser = parse_key_value)]
    pub params: Vec<(String, f64)>,
    /// The Jellett integral (kg m^3/s; default 10 lambda_thres).
    #[arg(long, value_parser = parse_positive, allow_negative_numbers = true)]
    pub lambda: Option<f64>,
    /// The number of curves, D evenly spaced from D_0 to D_1 (2 to 40).
    #[arg(long, default_value_t = 9, value_parser = clap::value_parser!(u32).range(2..=40))]
    pub curves: u32,
    /// Mark theta(t) of a tippe top's run (the CSV of `tt simulate --output`, made with the same --param) against the moving minimum of V.
    #[arg(long, value_name = "RUN.csv")]
    pub trajectory: Option<PathBuf>,
    /// Draw theta in degrees instead of radians.
    #[arg(long)]
    pub degrees: bool,
}

/// The arguments of `tt simulate`.
#[derive(Debug, Clone, Args)]
pub struct SimulateArgs {
    /// The body.
    #[arg(long, value_enum, default_value = "tippe-top")]
    pub body: BodyArg,
    /// A body described in a file instead of --body (docs/body-files.md): derived
    /// when the command starts, its defaults those of the file's parameters.
    #[arg(long, value_name = "PATH", conflicts_with = "body")]
    pub body_file: Option<PathBuf>,
    /// A parameter, KEY=VALUE (repeatable; `tt describe --body NAME` lists
    /// each body's parameters with their defaults and units).
    #[arg(long = "param", value_name = "KEY=VALUE", value_parser = parse_key_value)]
    pub params: Vec<(String, f64)>,
    /// An initial coordinate, KEY=VALUE (repeatable; `tt describe --body NAME`
    /// lists the state and its defaults).
    #[arg(long = "init", value_name = "KEY=VALUE", value_parser = parse_key_value)]
    pub init: Vec<(String, f64)>,
    /// How the run is integrated.
    #[command(flatten)]
    pub integration: IntegrationArgs,
    /// Write the samples to PATH: CSV if it ends in .csv, JSON if in .json.
    #[arg(long, value_name = "PATH")]
    pub output: Option<PathBuf>,
    /// Write a plot of the run against t to PATH: SVG if it ends in .svg, PNG if in .png.
    #[arg(long, value_name = "PATH")]
    pub plot: Option<PathBuf>,
    /// The panels of the plot, top to bottom (default: theta, energy, jellett
    /// where the body has it, g_n, omega3 where the body is not planar). Any of
    /// theta, theta_dot, energy, jellett, g_n, omega3, phi_dot, nu and the
    /// body's declared quantities (the tippe top's rolling_energy and routh).
    #[arg(long, value_name = "NAMES", value_delimiter = ',', requires = "plot")]
    pub panels: Option<Vec<String>>,
    /// Draw the plot's angles in degrees instead of radians.
    #[arg(long, requires = "plot")]
    pub degrees: bool,
    /// Exit with 0 even if the monitors show that the result cannot be
    /// trusted (the warnings are still printed).
    #[arg(long)]
    pub ignore_monitors: bool,
    /// Run again at rtol and atol 100 times smaller and compare the two:
    /// their samples (relative to each coordinate's largest magnitude), how
    /// and when they stop, when theta crosses pi/2. Prints the differences;
    /// exits with 4 if they disagree by more than --check-tolerance.
    #[arg(long)]
    pub check: bool,
    /// The largest difference at which --check calls the runs in agreement:
    /// relative to each coordinate's scale, and to --t-end for event times.
    #[arg(long, value_name = "X", default_value_t = tt_model::simulate::CHECK_TOLERANCE, requires = "check", value_parser = tt_app::inputs::parse_positive, allow_negative_numbers = true)]
    pub check_tolerance: f64,
}

/// The arguments of `tt eval`.
#[derive(Debug, Clone, Args)]
pub struct EvalArgs {
    /// The body of lines that do not name one with a "body" key.
    #[arg(long, value_enum)]
    pub body: Option<BodyArg>,
    /// A body described in a file instead (docs/body-files.md): the lines'
    /// "body" may only name it, by the file's stem.
    #[arg(long, value_name = "PATH", conflicts_with = "body")]
    pub body_file: Option<PathBuf>,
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
        let Command::Eval(args) = cli.command else {
            panic!("not eval")
        };
        assert_eq!(
            args.body,
            Some(BodyArg(tt_app::registry::BodyName::GlidingHst))
        );
        let cli = Cli::try_parse_from(["tt", "eval"]).unwrap();
        let Command::Eval(args) = cli.command else {
            panic!("not eval")
        };
        assert_eq!(args.body, None);
    }

    #[test]
    fn unknown_body_is_a_usage_error() {
        let error = Cli::try_parse_from(["tt", "eval", "--body", "wobbly-stone"]).unwrap_err();
        assert_eq!(error.kind(), clap::error::ErrorKind::InvalidValue);
        assert_eq!(error.exit_code(), 2);
    }

    #[test]
    fn simulate_defaults() {
        let cli = Cli::try_parse_from(["tt", "simulate"]).unwrap();
        let Command::Simulate(args) = cli.command else {
            panic!("not simulate")
        };
        assert_eq!(args.body, BodyArg(tt_app::registry::BodyName::TippeTop));
        assert_eq!(
            (
                args.integration.t_end,
                args.integration.rtol,
                args.integration.atol,
                args.integration.dt
            ),
            (12.0, 1e-10, 1e-12, 0.01)
        );
        assert_eq!(args.integration.method, MethodName::Dop853);
        assert!(args.params.is_empty() && args.init.is_empty());
        assert!(args.output.is_none() && args.plot.is_none());
    }

    #[test]
    fn simulate_and_sweep_share_the_integration_flags_and_defaults() {
        let Command::Simulate(simulate) = Cli::try_parse_from(["tt", "simulate"]).unwrap().command
        else {
            panic!("not simulate")
        };
        let Command::Sweep(sweep) = Cli::try_parse_from(["tt", "sweep"]).unwrap().command else {
            panic!("not sweep")
        };
        assert_eq!(
            format!("{:?}", simulate.integration),
            format!("{:?}", sweep.run.integration)
        );
        // each command's help worded for it
        let mut command = Cli::command();
        let help = |name: &str, command: &mut clap::Command| {
            let sub = command.find_subcommand_mut(name).expect("a subcommand");
            sub.render_long_help().to_string()
        };
        let sweep = help("sweep", &mut command);
        assert!(sweep.contains("The interval at which the classifier looks at a run (s)"));
        assert!(sweep.contains("The end time of every run (s)"));
        let simulate = help("simulate", &mut command);
        assert!(simulate.contains("The output sampling interval (s)"));
        assert!(!simulate.contains("classifier"));
    }

    #[test]
    fn simulate_key_values() {
        let cli = Cli::try_parse_from([
            "tt",
            "simulate",
            "--param",
            "mu=0.5",
            "--param",
            " m = 2e-2",
            "--init",
            "theta=1",
        ])
        .unwrap();
        let Command::Simulate(args) = cli.command else {
            panic!("not simulate")
        };
        assert_eq!(
            args.params,
            [("mu".to_string(), 0.5), ("m".to_string(), 0.02)]
        );
        assert_eq!(args.init, [("theta".to_string(), 1.0)]);
        for bad in ["mu", "=1", "mu=x", "mu=inf", "mu=NaN"] {
            let error = Cli::try_parse_from(["tt", "simulate", "--param", bad]).unwrap_err();
            assert_eq!(error.exit_code(), 2, "{bad}");
        }
        for bad in [
            ["--t-end", "0"],
            ["--dt", "-1"],
            ["--rtol", "x"],
            ["--method", "rk4"],
        ] {
            let mut argv = vec!["tt", "simulate"];
            argv.extend(bad);
            let error = Cli::try_parse_from(argv).unwrap_err();
            assert_eq!(error.exit_code(), 2, "{bad:?}");
        }
    }

    #[test]
    fn figure_defaults_and_bad_values() {
        let cli = Cli::try_parse_from(["tt", "surface"]).unwrap();
        let Command::Surface(args) = cli.command else {
            panic!("not surface")
        };
        assert_eq!(args.output, PathBuf::from("surface.svg"));
        assert!(args.params.is_empty() && args.lambda.is_none());
        let cli = Cli::try_parse_from(["tt", "potential", "--param", "alpha=0.2"]).unwrap();
        let Command::Potential(args) = cli.command else {
            panic!("not potential")
        };
        assert_eq!(args.output, PathBuf::from("potential.svg"));
        assert_eq!(args.params, [("alpha".to_string(), 0.2)]);
        assert_eq!(args.curves, 9);
        for bad in [
            &["surface", "--param", "m"][..],
            &["surface", "--lambda", "-1"],
            &["potential", "--curves", "1"],
            &["potential", "--curves", "x"],
            &["potential", "--lambda", "nan"],
            &["potential", "--frobnicate"],
        ] {
            let mut argv = vec!["tt"];
            argv.extend(bad);
            let error = Cli::try_parse_from(argv).unwrap_err();
            assert_eq!(error.exit_code(), 2, "{bad:?}");
        }
    }

    #[test]
    fn a_subcommand_is_required() {
        let error = Cli::try_parse_from(["tt"]).unwrap_err();
        assert_eq!(error.exit_code(), 2);
    }
}
