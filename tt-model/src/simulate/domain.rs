//! The model's domain conditions as the recorder evaluates them: each
//! condition's value, the first one violated, and the stop for leaving it.

use crate::simulate::{Dynamics, StopReason};

/// The most domain conditions evaluated on the stack.
const STACK_CONDITIONS: usize = 16;

/// Calls `f` with the values of every domain condition of `model` at `y`.
fn with_values<M: Dynamics + ?Sized, R>(model: &M, y: &[f64], f: impl FnOnce(&[f64]) -> R) -> R {
    let n = model.domain_conditions().len();
    if n <= STACK_CONDITIONS {
        let mut out = [0.0; STACK_CONDITIONS];
        model.domain(y, &mut out[..n]);
        f(&out[..n])
    } else {
        let mut out = vec![0.0; n];
        model.domain(y, &mut out);
        f(&out)
    }
}

/// The value of domain condition `index` of `model` at `y` (positive inside).
pub(crate) fn condition_value<M: Dynamics + ?Sized>(model: &M, y: &[f64], index: usize) -> f64 {
    with_values(model, y, |values| values[index])
}

/// The first domain condition of `model` violated at `y`.
pub(crate) fn outside<M: Dynamics + ?Sized>(model: &M, y: &[f64]) -> Option<usize> {
    let conditions = model.domain_conditions();
    if conditions.is_empty() {
        return None;
    }
    with_values(model, y, |values| {
        conditions
            .iter()
            .zip(values)
            .position(|(c, v)| c.violated(*v))
    })
}

/// The stop for leaving the domain through condition `index` at `t`.
pub(crate) fn left_domain<M: Dynamics + ?Sized>(
    model: &M,
    index: usize,
    t: f64,
    state: Vec<f64>,
) -> StopReason {
    let c = model.domain_conditions()[index];
    StopReason::LeftDomain {
        t,
        state,
        condition: c.text.to_string(),
        failure: c.failure.to_string(),
    }
}
