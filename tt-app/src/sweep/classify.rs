//! What became of a run: [`Class`], decided from its [`Outcome`] and what a
//! [`Tracker`] saw of `theta` over the last quarter of the run.
//!
//! - `lift_off`: the run stopped because `g_n` reached 0 (the time is kept).
//! - `invalid`: the run could not start (parameters that make no body, an
//!   initial state outside its domain) or stopped early for any other
//!   reason (it left the domain of its description, the model stopped being
//!   defined, a value stopped being finite, the solver failed or used up
//!   `--max-steps`): the reason is kept.
//! - Runs that reached `--t-end`: `inverted` if `theta` crossed pi/2 and
//!   ended within [`INVERTED_WITHIN`] of pi; otherwise `tumbling` if `theta`
//!   settled (it varied by less than [`SETTLED_SPREAD`] over the last
//!   quarter of the run) more than [`TUMBLING_EDGE`] away from 0; otherwise
//!   `not_inverted` (upright, or still on its way at the end time).

use std::f64::consts::PI;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use tt_model::simulate::{Observer, Outcome, Sample, StopReason};

/// The settling window: the last this fraction of the run.
pub const SETTLING_WINDOW: f64 = 0.25;

/// `theta` settled if it varied by less than this over the window (rad).
pub const SETTLED_SPREAD: f64 = 0.05;

/// A settled `theta` this close to 0 (rad) is spinning upright, not tumbling.
pub const TUMBLING_EDGE: f64 = 0.15;

/// A final `theta` this close to pi (rad) is inverted.
pub const INVERTED_WITHIN: f64 = 0.3;

/// The class of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Class {
    /// It turned over: `theta` crossed pi/2 and ended near pi.
    Inverted,
    /// It settled at an inclination between 0 and pi.
    Tumbling,
    /// It reached the end time without inverting.
    NotInverted,
    /// The body left the plane.
    LiftOff,
    /// The run could not start or stopped early for another reason.
    Invalid,
}

impl Class {
    /// Every class, in the order of the legend.
    pub const ALL: [Class; 5] = [
        Class::Inverted,
        Class::Tumbling,
        Class::NotInverted,
        Class::LiftOff,
        Class::Invalid,
    ];

    /// The name in the CSV.
    pub fn name(self) -> &'static str {
        match self {
            Class::Inverted => "inverted",
            Class::Tumbling => "tumbling",
            Class::NotInverted => "not_inverted",
            Class::LiftOff => "lift_off",
            Class::Invalid => "invalid",
        }
    }

    /// The class named `name`.
    pub fn from_name(name: &str) -> Option<Class> {
        Class::ALL.into_iter().find(|c| c.name() == name)
    }
}

/// The observer of a sweep's run: keeps only the extremes of `theta` over
/// the settling window, no samples.
#[derive(Debug, Clone)]
pub struct Tracker {
    window_start: f64,
    theta_low: f64,
    theta_high: f64,
    /// Set when the sweep stops: the run stops at its next step.
    stop: Option<Arc<AtomicBool>>,
}

impl Tracker {
    /// A tracker for a run ending at `t_end`.
    pub fn new(t_end: f64) -> Self {
        Tracker {
            window_start: (1.0 - SETTLING_WINDOW) * t_end,
            theta_low: f64::INFINITY,
            theta_high: f64::NEG_INFINITY,
            stop: None,
        }
    }

    /// The tracker stopping its run once `stop` is set.
    pub fn stopped_by(mut self, stop: Arc<AtomicBool>) -> Self {
        self.stop = Some(stop);
        self
    }

    /// How much `theta` varied over the window (`None` before it).
    pub fn spread(&self) -> Option<f64> {
        (self.theta_high >= self.theta_low).then_some(self.theta_high - self.theta_low)
    }
}

impl Observer for Tracker {
    fn sample(&mut self, sample: &Sample) {
        let theta = sample.theta();
        if sample.t >= self.window_start && theta.is_finite() {
            self.theta_low = self.theta_low.min(theta);
            self.theta_high = self.theta_high.max(theta);
        }
    }

    fn interrupted(&mut self) -> bool {
        self.stop
            .as_ref()
            .is_some_and(|s| s.load(Ordering::Relaxed))
    }
}

/// One run's row: its class and what the CSV reports of it.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// The class.
    pub class: Class,
    /// When `theta` first crossed pi/2 (s).
    pub t_half_pi: Option<f64>,
    /// When the run stopped, if before the end (s).
    pub t_stop: Option<f64>,
    /// The final `theta` (rad).
    pub theta_final: Option<f64>,
    /// The final `omega3` (rad/s).
    pub omega3_final: Option<f64>,
    /// How much `theta` varied over the settling window (rad).
    pub theta_spread: Option<f64>,
    /// The largest relative drift of the Jellett integral.
    pub jellett_drift: Option<f64>,
    /// The largest energy increase relative to `|E(0)|`.
    pub energy_increase: Option<f64>,
    /// `StopReason::kind`, or `not_started`.
    pub stop: &'static str,
    /// Why an invalid run is invalid.
    pub reason: String,
    /// With `--check`: the class of the same run at a tolerance
    /// `tt_model::simulate::CHECK_FACTOR` times tighter.
    pub class_at_check: Option<Class>,
}

impl Record {
    /// A run that could not start.
    pub fn not_started(reason: String) -> Record {
        Record {
            class: Class::Invalid,
            t_half_pi: None,
            t_stop: None,
            theta_final: None,
            omega3_final: None,
            theta_spread: None,
            jellett_drift: None,
            energy_increase: None,
            stop: "not_started",
            reason,
            class_at_check: None,
        }
    }
}

/// The class of a run that ended with `outcome`, whose samples `tracker` saw.
pub fn classify(outcome: &Outcome, tracker: &Tracker) -> Record {
    let finite = |v: f64| v.is_finite().then_some(v);
    let theta = finite(outcome.last.theta());
    let spread = tracker.spread();
    let (class, reason) = match &outcome.stop {
        StopReason::Completed => (completed_class(theta, spread, outcome), String::new()),
        StopReason::LiftOff { .. } => (Class::LiftOff, String::new()),
        other => (Class::Invalid, other.to_string()),
    };
    Record {
        class,
        t_half_pi: outcome.theta_crosses_half_pi,
        t_stop: outcome.stop.time(),
        theta_final: theta,
        omega3_final: finite(outcome.last.omega3()),
        theta_spread: spread,
        jellett_drift: outcome.monitors.jellett_drift.and_then(finite),
        energy_increase: finite(outcome.monitors.energy_increase_relative),
        stop: outcome.stop.kind(),
        reason,
        class_at_check: None,
    }
}

/// The class of a run that reached its end time.
fn completed_class(theta: Option<f64>, spread: Option<f64>, outcome: &Outcome) -> Class {
    let Some(theta) = theta else {
        return Class::Invalid;
    };
    let settled = spread.is_some_and(|s| s < SETTLED_SPREAD);
    if outcome.theta_crosses_half_pi.is_some() && theta > PI - INVERTED_WITHIN {
        Class::Inverted
    } else if settled && theta > TUMBLING_EDGE {
        Class::Tumbling
    } else {
        Class::NotInverted
    }
}

/// The slot of `class` in [`Class::ALL`].
pub(crate) fn slot(class: Class) -> usize {
    Class::ALL.iter().position(|c| *c == class).unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for class in Class::ALL {
            assert_eq!(Class::from_name(class.name()), Some(class));
        }
        assert_eq!(Class::from_name("upright"), None);
    }
}
