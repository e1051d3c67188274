//! The one call of the integrator in a sweep ([`integrate`]), a built-in
//! body's run ([`crate::sweep::runner`]) or a body file's
//! ([`crate::sweep::file_run`]), its samples going to the classifier's
//! [`Tracker`].

use tt_model::simulate::{Dynamics, InputError, Observer, Options, Outcome, simulate_streaming};

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use crate::sweep::classify::Tracker;

/// What a run gives the classifier, or why it could not start.
pub type Ran = Result<(Outcome, Tracker), String>;

/// The one call of the integrator.
/// The run stops at its next step once `stop` is set.
pub fn integrate<D: Dynamics>(
    model: &D,
    y0: &[f64],
    options: &Options,
    stop: &Arc<AtomicBool>,
) -> Ran {
    let mut tracker = Tracker::new(options.t_end).stopped_by(Arc::clone(stop));
    let outcome = simulate_streaming(model, y0, options, &mut tracker as &mut dyn Observer)
        .map_err(|e: InputError| e.to_string())?;
    Ok((outcome, tracker))
}
