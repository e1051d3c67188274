//! The paper's analysis of the tippe top (its main equation, threshold,
//! tumbling solutions, minimal surface): see issue 4.
//!
//! Everything hangs off [`TippeTopAnalysis`], built from a [`crate::TippeTop`]
//! (its friction coefficient plays no part). With `sigma = m R^2 / I3` and
//! `gamma = I1 / I3` as in the paper:
//!
//! | paper | here |
//! | --- | --- |
//! | `d(z)`, `g(z)`, `V(z, D, lambda)` of (METT)/(MErTT) | [`TippeTopAnalysis::d`], [`TippeTopAnalysis::g`], [`TippeTopAnalysis::potential`] |
//! | `omega3`, `phi_dot` from `(lambda, D)` (TT_reduction, with ERRATA item 4) | [`TippeTopAnalysis::omega3`], [`TippeTopAnalysis::phi_dot`] |
//! | `lambda`, `D`, `E~` of a state | [`TippeTopAnalysis::jellett`], [`TippeTopAnalysis::routh`], [`TippeTopAnalysis::rolling_energy`] |
//! | the threshold of `|lambda|` | [`TippeTopAnalysis::lambda_threshold`] |
//! | the tumbling solutions (om_phi_equs), `1 - alpha < gamma < 1 + alpha` | [`TippeTopAnalysis::tumbling`], [`TippeTopAnalysis::tumbling_at_every_inclination`] |
//! | `E_lambda(theta)` and its minimiser | [`TippeTopAnalysis::e_lambda`], [`TippeTopAnalysis::e_lambda_minimum`] |
//! | `F(D, lambda) = min_z V(z, D, lambda)`, the spinning lines | [`TippeTopAnalysis::minimal_surface`], [`TippeTopAnalysis::spinning_lines`] |
//! | `D_0`, `D_1`, `L_1` of an inversion | [`TippeTopAnalysis::inversion`], [`TippeTopAnalysis::inversion_at_jellett`] |
//!
//! No function panics: values outside a function's domain give `None`,
//! parameters that make no tippe top give an [`AnalysisError`].
//!
//! ```
//! use tt_model::analysis::TippeTopAnalysis;
//! let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
//! let lambda = 10.0 * top.lambda_threshold().unwrap();
//! let ends = top.inversion_at_jellett(lambda).unwrap();
//! // D_0 is on the spinning line theta = 0: the minimum of V sits at z = 1 there
//! let f = top.minimal_surface(ends.d0, lambda).unwrap();
//! assert!(f.z > 0.999);
//! ```

mod error;
mod inversion;
mod main_equation;
pub mod minimize;
mod params;
mod reduction;
mod stability;
mod surface;
mod tumbling;

pub use error::AnalysisError;
pub use inversion::InversionEnds;
pub use params::{PAPER_I1_FRACTION, PAPER_I3_FRACTION, TippeTopAnalysis};
pub use stability::Minimum;
pub use surface::{SpinningLines, SurfacePoint};
pub use tumbling::Tumbling;
