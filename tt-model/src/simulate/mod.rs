//! Integration of the generated equations of motion.
//!
//! A model implements the thin trait [`Dynamics`] (the Euler-angle form of any
//! generated body does through [`EulerEquations`]); [`simulate`] integrates it with
//! the `differential-equations` crate's DOP853 (explicit, order 8, dense
//! output of order 7) or Radau5 (implicit, for stiff runs), samples the dense
//! output at every `k * dt`, evaluates the invariant monitors at every sample
//! (the Jellett integral's drift, the energy never increasing, `|e3| = 1`),
//! and stops at the events that end the model's validity: `g_n` reaching 0
//! (the body leaves the plane), the denominator of `g_n` reaching 0 (the
//! equations are not defined), or a non-finite value. `theta` crossing
//! `pi/2` is recorded. See docs/integration.md.
//!
//! ```
//! use tt_model::simulate::{simulate, EulerEquations, Options, StopReason, VectorEquations};
//! use tt_model::{EulerState, TippeTop};
//! let top = TippeTop { m: 0.02, g: 9.81, R: 0.02, alpha: 0.3, I1: 3.008e-6, I3: 3.2e-6, mu: 0.3 };
//! let start = EulerState { theta: 0.1, omega3: 155.0, ..EulerState::default() };
//! let options = Options { t_end: 0.05, ..Options::default() };
//! let outcome = simulate(&EulerEquations::new(top), start, &options)?;
//! assert_eq!(outcome.stop, StopReason::Completed);
//! assert_eq!(outcome.samples.len(), 6);
//! // the same run in the vector form (L, e3, r'), from the same state
//! let vector = simulate(&VectorEquations::new(top), start, &options)?;
//! assert!((vector.last.euler_state.theta - outcome.last.euler_state.theta).abs() < 1e-8);
//! # Ok::<(), tt_model::simulate::InputError>(())
//! ```

mod body_forms;
mod check;
mod dense;
mod domain;
mod dynamics;
mod euler;
mod fixed;
pub(crate) mod initial_state;
mod initial_step;
mod monitors;
mod observer;
mod options;
mod outcome;
mod recorder;
mod roots;
mod run;
mod sample;
mod scan;
mod solver_state;
mod system;
mod vector;

pub use check::{
    CHECK_SAMPLES, CHECK_TOLERANCE, Check, Thinned, check_options, compare, reference_run,
};
pub use dynamics::Dynamics;
pub use euler::EulerEquations;
pub use fixed::FixedRun;
pub use initial_state::InitialState;
pub use monitors::{
    AXIS_NORM_LIMIT, AXIS_NORM_PER_RTOL, ENERGY_INCREASE_PER_RTOL, JELLETT_DRIFT_PER_RTOL,
    MonitorWarning, Monitors,
};
pub use observer::{Observer, Reads};
pub use options::{CHECK_FACTOR, InputError, MAX_SAMPLES, MIN_RTOL, Method, Options};
pub use outcome::{Outcome, Stats, StopReason};
#[doc(hidden)]
pub use run::{run_any_dimension, run_with_dimension};
pub use run::{simulate, simulate_streaming};
pub use sample::Sample;
pub use vector::{AXIS_VERTICAL_SIN_THETA, VectorEquations};
