//! [`IntegrationArgs`]: the options of how a run is integrated, flattened
//! into `tt simulate` ([`crate::cli::SimulateArgs`]) and `tt sweep`
//! ([`crate::sweep_args::SweepArgs`]), with the values of `--method`
//! ([`MethodName`]) and `--form` ([`FormName`], also `tt equations`').

use clap::{Args, ValueEnum};
use tt_app::inputs::parse_positive;

/// The integration method of `tt simulate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MethodName {
    /// DOP853: explicit Runge-Kutta of order 8 with dense output (non-stiff).
    Dop853,
    /// Radau5: implicit Runge-Kutta of order 5 (stiff cases, large mu).
    Radau5,
}

/// Which form of the equations to integrate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FormName {
    /// The vector form (L, e3, r'): no coordinate singularity; the default for
    /// bodies that have it (the tippe top, the gliding top).
    Vector,
    /// The Euler-angle form: singular at theta = 0 and pi; the only form of
    /// planar bodies (the eccentric cylinder).
    Euler,
}

/// How a run is integrated: the options `tt simulate` and `tt sweep` share
/// (flattened into both, with the same names and defaults; `tt sweep` words
/// the help of `--dt` and `--max-steps` for its runs).
#[derive(Debug, Clone, Args)]
pub struct IntegrationArgs {
    /// The end time (s).
    #[arg(long, default_value_t = 12.0, value_parser = parse_positive, allow_negative_numbers = true)]
    pub t_end: f64,
    /// The relative tolerance (at least 2.2e-15, ten machine epsilons; below 1).
    #[arg(long, default_value = "1e-10", value_parser = parse_positive, allow_negative_numbers = true)]
    pub rtol: f64,
    /// The absolute tolerance (below the largest coordinate of the initial state).
    #[arg(long, default_value = "1e-12", value_parser = parse_positive, allow_negative_numbers = true)]
    pub atol: f64,
    /// The output sampling interval (s); the final state is always the last
    /// sample, also where --t-end is not a multiple of --dt (or is below it:
    /// the samples are then the initial and the final state).
    #[arg(long, default_value_t = 0.01, value_parser = parse_positive, allow_negative_numbers = true)]
    pub dt: f64,
    /// The integration method.
    #[arg(long, value_enum, default_value = "dop853")]
    pub method: MethodName,
    /// The form of the equations integrated (default: vector where the body has it).
    #[arg(long, value_enum)]
    pub form: Option<FormName>,
    /// The most solver steps the run may take before it stops and says so.
    #[arg(long, default_value_t = 10_000_000, value_parser = clap::value_parser!(usize))]
    pub max_steps: usize,
}
