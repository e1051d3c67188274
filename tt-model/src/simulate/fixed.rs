//! [`FixedRun`]: a model whose state has a dimension fixed by its type, run
//! with a solver compiled for that dimension alone.
//!
//! [`crate::simulate::simulate`] takes any `&dyn Dynamics`. A model that only
//! knows its dimension at run time (a body read from a file) is integrated
//! by a solver chosen among those compiled for each dimension the crate
//! supports, calling the model through its vtable. The forms of a generated
//! body ([`crate::simulate::EulerEquations`], [`crate::simulate::VectorEquations`])
//! know theirs at compile time: [`crate::simulate::Dynamics::fixed_run`] hands
//! the run to them, and the solver, the sampling and the event location are
//! compiled once, for that dimension and that body, with its right-hand side
//! inlined.

use crate::simulate::{InputError, Observer, Options, Outcome};

/// A model that runs itself with the solver of its own dimension.
pub trait FixedRun {
    /// Integrates from `y0` (already checked: its length is the model's
    /// dimension and its values finite), giving the samples to `observer`.
    fn run_fixed(
        &self,
        y0: &[f64],
        options: &Options,
        observer: &mut dyn Observer,
    ) -> Result<Outcome, InputError>;
}
