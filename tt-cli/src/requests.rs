//! The parsed command line turned into tt-app's requests: each arguments
//! struct of [`crate::cli`] and [`crate::sweep_args`] gives its request, and
//! each clap value enum its tt-app choice.

use std::path::PathBuf;

use tt_app::requests::{
    self, BodyRef, DescribeRequest, EquationsRequest, EvalRequest, Integration, MergeRequest,
    PotentialRequest, SimulateRequest, SurfaceRequest, SweepRequest,
};

use crate::body_arg::BodyArg;
use crate::cli::{
    DescribeArgs, EquationFormat, EquationsArgs, EvalArgs, FormName, IntegrationArgs, MethodName,
    PotentialArgs, SimulateArgs, SurfaceArgs,
};
use crate::sweep_args::{MergeArgs, SweepArgs};

impl From<MethodName> for requests::MethodName {
    fn from(method: MethodName) -> Self {
        match method {
            MethodName::Dop853 => requests::MethodName::Dop853,
            MethodName::Radau5 => requests::MethodName::Radau5,
        }
    }
}

impl From<FormName> for requests::FormName {
    fn from(form: FormName) -> Self {
        match form {
            FormName::Vector => requests::FormName::Vector,
            FormName::Euler => requests::FormName::Euler,
        }
    }
}

impl From<EquationFormat> for requests::EquationFormat {
    fn from(format: EquationFormat) -> Self {
        match format {
            EquationFormat::Text => requests::EquationFormat::Text,
            EquationFormat::Latex => requests::EquationFormat::Latex,
        }
    }
}

/// The body of `--body` and `--body-file` (clap lets at most one be given;
/// `--body` may have a default).
fn body(body: Option<BodyArg>, body_file: &Option<PathBuf>) -> Option<BodyRef> {
    match (body_file, body) {
        (Some(path), _) => Some(BodyRef::File(path.clone())),
        (None, Some(body)) => Some(BodyRef::Builtin(body.0)),
        (None, None) => None,
    }
}

impl IntegrationArgs {
    /// The integration of these arguments.
    ///
    /// ```
    /// use clap::Parser;
    /// use tt::cli::{Cli, Command};
    /// let cli = Cli::try_parse_from(["tt", "simulate", "--rtol", "1e-8"]).unwrap();
    /// let Command::Simulate(args) = cli.command else { unreachable!() };
    /// let options = args.integration.request().options();
    /// assert_eq!((options.t_end, options.rtol, options.max_steps), (12.0, 1e-8, 10_000_000));
    /// ```
    pub fn request(&self) -> Integration {
        Integration {
            t_end: self.t_end,
            rtol: self.rtol,
            atol: self.atol,
            dt: self.dt,
            method: self.method.into(),
            form: self.form.map(Into::into),
            max_steps: self.max_steps,
        }
    }
}

impl SimulateArgs {
    /// The request of `tt simulate`.
    pub fn request(&self) -> SimulateRequest {
        SimulateRequest {
            body: body(Some(self.body), &self.body_file).unwrap_or_default(),
            params: self.params.clone(),
            init: self.init.clone(),
            integration: self.integration.request(),
            output: self.output.clone(),
            plot: self.plot.clone(),
            panels: self.panels.clone(),
            degrees: self.degrees,
            ignore_monitors: self.ignore_monitors,
            check: self.check.then_some(self.check_tolerance),
        }
    }
}

impl SweepArgs {
    /// The request of `tt sweep`.
    pub fn request(&self) -> SweepRequest {
        SweepRequest {
            body: body(Some(self.body), &self.body_file).unwrap_or_default(),
            body_file_hash: self.body_file_hash,
            grids: self.grids.clone(),
            lists: self.lists.clone(),
            lhs: self.lhs,
            ranges: self.ranges.clone(),
            seed: self.seed,
            params: self.params.clone(),
            init: self.init.clone(),
            integration: self.integration.request(),
            shard: self.shard,
            threads: self.threads,
            output: self.output.clone(),
            plot: self.plot.clone(),
            resume: self.resume.clone(),
            check: self.check,
        }
    }
}

impl MergeArgs {
    /// The request of `tt sweep merge`.
    pub fn request(&self) -> MergeRequest {
        MergeRequest {
            parts: self.parts.clone(),
            output: self.output.clone(),
            plot: self.plot.clone(),
        }
    }
}

impl EvalArgs {
    /// The request of `tt eval`.
    pub fn request(&self) -> EvalRequest {
        EvalRequest {
            body: body(self.body, &self.body_file),
        }
    }
}

impl DescribeArgs {
    /// The request of `tt describe` (clap requires `--body` or `--body-file`).
    pub fn request(&self) -> Option<DescribeRequest> {
        body(self.body, &self.body_file).map(|body| DescribeRequest { body })
    }
}

impl EquationsArgs {
    /// The request of `tt equations` (clap requires `--body` or `--body-file`).
    pub fn request(&self) -> Option<EquationsRequest> {
        body(self.body, &self.body_file).map(|body| EquationsRequest {
            body,
            format: self.format.into(),
            form: self.form.into(),
        })
    }
}

impl SurfaceArgs {
    /// The request of `tt surface`.
    pub fn request(&self) -> SurfaceRequest {
        SurfaceRequest {
            output: self.output.clone(),
            params: self.params.clone(),
            lambda: self.lambda,
            trajectory: self.trajectory.clone(),
        }
    }
}

impl PotentialArgs {
    /// The request of `tt potential`.
    pub fn request(&self) -> PotentialRequest {
        PotentialRequest {
            output: self.output.clone(),
            params: self.params.clone(),
            lambda: self.lambda,
            curves: self.curves,
            trajectory: self.trajectory.clone(),
            degrees: self.degrees,
        }
    }
}
