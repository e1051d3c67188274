//! [`SimulateRequest`]: one run of a body, and how it is integrated
//! ([`Integration`], shared with sweeps).

use std::path::PathBuf;

use super::{BodyRef, FormName, MethodName};

/// How a run is integrated.
#[derive(Debug, Clone, PartialEq)]
pub struct Integration {
    /// The end time (s).
    pub t_end: f64,
    /// The relative tolerance.
    pub rtol: f64,
    /// The absolute tolerance.
    pub atol: f64,
    /// The output sampling interval (s).
    pub dt: f64,
    /// The integration method.
    pub method: MethodName,
    /// The form of the equations (`None`: vector where the body has it).
    pub form: Option<FormName>,
    /// The most solver steps the run may take.
    pub max_steps: usize,
}

impl Default for Integration {
    /// The command's defaults: 12 s, rtol 1e-10, atol 1e-12, samples every
    /// 0.01 s, DOP853, the vector form where the body has it, 10^7 steps.
    fn default() -> Self {
        Integration {
            t_end: 12.0,
            rtol: 1e-10,
            atol: 1e-12,
            dt: 0.01,
            method: MethodName::Dop853,
            form: None,
            max_steps: 10_000_000,
        }
    }
}

impl Integration {
    /// The integration options of `tt_model::simulate`.
    ///
    /// ```
    /// let options = tt_app::requests::Integration { rtol: 1e-8, ..Default::default() }.options();
    /// assert_eq!((options.t_end, options.rtol, options.max_steps), (12.0, 1e-8, 10_000_000));
    /// ```
    pub fn options(&self) -> tt_model::simulate::Options {
        tt_model::simulate::Options {
            t_end: self.t_end,
            rtol: self.rtol,
            atol: self.atol,
            dt: self.dt,
            method: self.method.into(),
            max_steps: self.max_steps,
        }
    }
}

/// One run of a body from an initial state (`tt simulate`, `tt.simulate()`).
#[derive(Debug, Clone, Default)]
pub struct SimulateRequest {
    /// The body.
    pub body: BodyRef,
    /// The parameters that differ from the body's defaults.
    pub params: Vec<(String, f64)>,
    /// The initial coordinates that differ from the body's defaults.
    pub init: Vec<(String, f64)>,
    /// How the run is integrated.
    pub integration: Integration,
    /// The samples' file: CSV if it ends in .csv, JSON if in .json.
    pub output: Option<PathBuf>,
    /// The plot's file: SVG if it ends in .svg, PNG if in .png.
    pub plot: Option<PathBuf>,
    /// The plot's panels, top to bottom (`None`: the body's default).
    pub panels: Option<Vec<String>>,
    /// The plot's angles in degrees instead of radians.
    pub degrees: bool,
    /// Exit with 0 even if the monitors show that the result cannot be trusted.
    pub ignore_monitors: bool,
    /// Rerun at tolerances `tt_model::simulate::CHECK_FACTOR` times tighter
    /// and compare, the runs agreeing within this (relative) difference:
    /// `Some(tt_model::simulate::CHECK_TOLERANCE)` by default with `--check`.
    pub check: Option<f64>,
}

impl SimulateRequest {
    /// The integration options of the request.
    pub fn options(&self) -> tt_model::simulate::Options {
        self.integration.options()
    }
}
