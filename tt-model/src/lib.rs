//! Bodies in contact with a horizontal plane and their runtime.
//!
//! Every body here is a struct of `f64` parameters with a `#[body(...)]`
//! description; `#[derive(ContactBody)]` derives its equations of motion at
//! compile time and implements [`ContactBody`] for it:
//!
//! ```
//! use tt_model::{ContactBody, EulerState, TippeTop};
//! let top = TippeTop { m: 0.02, g: 9.81, R: 0.02, alpha: 0.3, I1: 235.0 / 625.0 * 0.02 * 0.0004,
//!                      I3: 0.4 * 0.02 * 0.0004, mu: 0.3 };
//! let state = EulerState { theta: 0.1, omega3: 155.0, ..Default::default() };
//! let r = top.rates(&state);
//! // at rest on the plane but spinning, the normal force is close to the weight
//! assert!((r.g_n - top.m * top.g).abs() < 0.05 * top.m * top.g);
//! assert_eq!(TippeTop::STATE.len(), 6);
//! ```
//!
//! [`interpreted`] holds bodies derived at run time (body files), their
//! equations evaluated by the engine's interpreter.
//!
//! [`simulate`] integrates either form of a body's equations from a typed
//! [`EulerState`] (or a slice). Features: `serde` (on by default) derives
//! `serde::Serialize` for the states and what a run gives; `nalgebra` adds
//! conversions of [`VectorState`] to `nalgebra`'s `Vector3` and `UnitVector3`.
#![warn(missing_docs)]

extern crate self as tt_model;

pub mod analysis;
pub mod batch;
mod bodies;
mod body;
mod domain_condition;
pub mod interned;
pub mod interpreted;
pub mod limit;
pub mod simulate;
mod state;
#[cfg(feature = "nalgebra")]
mod state_nalgebra;

pub use bodies::{
    EccentricCylinder, EccentricCylinderPrepared, EulerDisk, EulerDiskGliding,
    EulerDiskGlidingPrepared, EulerDiskPrepared, GlidingHst, GlidingHstPrepared, RollingTippeTop,
    RollingTippeTopPrepared, SpinningEgg, SpinningEggPrepared, TippeTop, TippeTopPrepared,
};
pub use body::{ContactBody, ParameterError, PreparedBody, VectorForm};
pub use domain_condition::DomainCondition;
pub use state::{
    EulerRates, EulerState, PlanarRates, PlanarState, RollingRates, RollingState, VectorRates,
    VectorState,
};
/// The derive macro: `#[derive(ContactBody)]` with a `#[body(...)]` description.
pub use tt_derive::ContactBody;
