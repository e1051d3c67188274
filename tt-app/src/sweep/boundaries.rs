//! The paper's conditions for inversion over a sweep's lattice, for the
//! tippe top: the functions whose zero contours are the boundaries drawn on
//! the phase diagram, `gamma - (1 - alpha)`, `gamma - (1 + alpha)` and
//! `|lambda| / lambda_thres - 1` with `lambda` the Jellett integral of the
//! run's initial state and `lambda_thres` its top's threshold
//! (`tt_model::analysis::TippeTopAnalysis`). Above the threshold, inside
//! `1 - alpha < gamma < 1 + alpha`, the inverted spinning top is the only
//! stable state.

use tt_model::analysis::TippeTopAnalysis;
use tt_model::{ContactBody, EulerState, TippeTop};

use crate::registry::BodyName;
use crate::sweep::plan::Plan;
use crate::sweep::point::point;

/// The three functions at one run (NaN where not defined).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Conditions {
    /// `gamma - (1 - alpha)`: positive above the lower boundary.
    pub lower: f64,
    /// `gamma - (1 + alpha)`: negative below the upper boundary.
    pub upper: f64,
    /// `|lambda| / lambda_thres - 1`: positive above the threshold (-1 where
    /// there is no threshold, `gamma >= 1 + alpha`).
    pub threshold: f64,
}

impl Conditions {
    /// Whether the paper's conditions say the top must invert.
    pub fn must_invert(&self) -> bool {
        self.lower > 0.0 && self.upper < 0.0 && self.threshold > 0.0
    }
}

/// The conditions at run `index` of a sweep of the built-in tippe top;
/// `None` for another body (a body from a file among them, whatever it
/// describes) or parameters that make no tippe top.
pub fn conditions(plan: &Plan, index: usize) -> Option<Conditions> {
    if plan.body().builtin() != Some(BodyName::TippeTop) {
        return None;
    }
    let point = point(plan, index).ok()?;
    let top = TippeTop::from_parameters(&point.parameter_values()).ok()?;
    let analysis = TippeTopAnalysis::new(&top).ok()?;
    let gamma = analysis.gamma();
    let upper = gamma - (1.0 + top.alpha);
    let initial = point.initial_values();
    if initial.len() != EulerState::DIM {
        return None;
    }
    let threshold = match analysis.lambda_threshold() {
        Ok(thres) => analysis.jellett(&EulerState::from_slice(&initial)).abs() / thres - 1.0,
        Err(_) if upper >= 0.0 => -1.0,
        Err(_) => f64::NAN,
    };
    Some(Conditions {
        lower: gamma - (1.0 - top.alpha),
        upper,
        threshold,
    })
}
