//! [`Observer`]: what a run tells its caller while it goes, so that the
//! samples can be written as they are made instead of kept.

use crate::simulate::Sample;

/// Receives the samples of a run as they are made, and may interrupt it.
///
/// Any `FnMut(&Sample)` closure is an observer that never interrupts.
///
/// ```
/// use tt_model::simulate::{simulate_streaming, EulerEquations, Observer, Options, Sample, StopReason};
/// use tt_model::TippeTop;
/// /// Counts the samples and stops the run after ten.
/// struct Ten(usize);
/// impl Observer for Ten {
///     fn sample(&mut self, _sample: &Sample) {
///         self.0 += 1;
///     }
///     fn interrupted(&mut self) -> bool {
///         self.0 >= 10
///     }
/// }
/// let top = TippeTop { m: 0.02, g: 9.81, R: 0.02, alpha: 0.3, I1: 3.008e-6, I3: 3.2e-6, mu: 0.3 };
/// let mut ten = Ten(0);
/// let y0 = [0.1, 0.0, 0.0, 155.0, 0.0, 0.0];
/// let outcome = simulate_streaming(&EulerEquations::new(top), &y0, &Options::default(), &mut ten)?;
/// assert!(matches!(outcome.stop, StopReason::Interrupted { .. }));
/// assert!(outcome.samples.is_empty()); // they went to the observer
/// assert!(ten.0 >= 10 && ten.0 < 1201);
/// # Ok::<(), tt_model::simulate::InputError>(())
/// ```
pub trait Observer {
    /// Called with every sample, in time order: the samples at `k * dt`,
    /// then the final state if it is not one of them.
    fn sample(&mut self, sample: &Sample);

    /// Asked after every accepted step: `true` stops the run there with
    /// [`crate::simulate::StopReason::Interrupted`] (the samples up to then
    /// are kept). By default never.
    fn interrupted(&mut self) -> bool {
        false
    }

    /// What [`Observer::sample`] reads of the samples between the first
    /// and the final state, so that a run computes no more than that. By
    /// default [`Reads::Everything`].
    fn reads(&self) -> Reads {
        Reads::Everything
    }
}

/// What an observer reads of the samples between a run's first and final
/// state ([`Observer::reads`]). The first sample and the final state are
/// complete whatever it reads. The monitors are measured at every accepted
/// step, and at the samples of an observer that reads them whole (the
/// samples it may write, interpolation error included).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reads {
    /// Every field of every sample.
    Everything,
    /// Every sample's time and state; the other fields are NaN (an
    /// observer that counts the samples, say).
    States,
    /// Nothing: no samples are made between the first and the final state.
    Nothing,
}

impl<F: FnMut(&Sample)> Observer for F {
    fn sample(&mut self, sample: &Sample) {
        self(sample)
    }
}

/// The observer of [`crate::simulate::simulate`]: keeps every sample.
#[derive(Debug, Default)]
pub(crate) struct Keep(pub(crate) Vec<Sample>);

impl Observer for Keep {
    fn sample(&mut self, sample: &Sample) {
        self.0.push(sample.clone());
    }
}
