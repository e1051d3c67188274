//! What a run gives: the [`Outcome`], with its samples ([`Sample`]),
//! [`StopReason`], [`Stats`] and [`Monitors`].

use std::fmt;

use crate::simulate::{Monitors, Sample};

/// Why a run ended.
///
/// Serialized (feature `serde`) as an object whose `kind` is
/// [`StopReason::kind`], beside the variant's fields:
/// `{"kind":"lift_off","t":1.5,"state":[...]}`.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize),
    serde(tag = "kind", rename_all = "snake_case")
)]
pub enum StopReason {
    /// The run reached `t_end`.
    Completed,
    /// `g_n` reached 0: the body leaves the plane (the contact model no
    /// longer applies).
    LiftOff {
        /// When (s).
        t: f64,
        /// The state there (the model's coordinates).
        state: Vec<f64>,
    },
    /// The denominator of `g_n` reached 0: the equations are not defined
    /// past this point.
    InvalidModel {
        /// When (s).
        t: f64,
        /// The state there.
        state: Vec<f64>,
    },
    /// A condition of the description's domain stopped holding (the body
    /// lands flat, its centre of mass reaches the plane, ...): the equations
    /// do not describe the body past this point.
    LeftDomain {
        /// When (s).
        t: f64,
        /// The state there.
        state: Vec<f64>,
        /// The condition that fails ([`crate::DomainCondition::text`]).
        condition: String,
        /// What that means ([`crate::DomainCondition::failure`]).
        failure: String,
    },
    /// A state coordinate, a rate or a monitored quantity stopped being finite.
    NonFinite {
        /// Which quantity (`theta`, `d(theta_dot)/dt`, `g_n`, `energy`, ...).
        quantity: String,
        /// When (s): the last time at which everything was finite.
        t: f64,
    },
    /// The solver's step size became too small to make progress.
    StepSizeUnderflow {
        /// When (s).
        t: f64,
        /// The state there.
        state: Vec<f64>,
    },
    /// The explicit method detected stiffness (use Radau5).
    Stiff {
        /// When (s).
        t: f64,
    },
    /// The run used up [`crate::simulate::Options::max_steps`].
    MaxSteps {
        /// When (s).
        t: f64,
    },
    /// The caller stopped the run ([`crate::simulate::Observer::interrupted`]:
    /// `tt simulate` on SIGINT or SIGTERM).
    Interrupted {
        /// When (s): the last accepted time.
        t: f64,
    },
    /// The solver failed in another way (its message).
    SolverError {
        /// When (s): the last accepted time.
        t: f64,
        /// The solver's message.
        message: String,
    },
}

impl StopReason {
    /// Whether the run reached its end time.
    pub fn completed(&self) -> bool {
        matches!(self, StopReason::Completed)
    }

    /// A short machine-readable name (`completed`, `lift_off`,
    /// `invalid_model`, `left_domain`, `non_finite`, `step_size_underflow`, `stiff`,
    /// `max_steps`, `interrupted`, `solver_error`).
    pub fn kind(&self) -> &'static str {
        match self {
            StopReason::Completed => "completed",
            StopReason::LiftOff { .. } => "lift_off",
            StopReason::InvalidModel { .. } => "invalid_model",
            StopReason::LeftDomain { .. } => "left_domain",
            StopReason::NonFinite { .. } => "non_finite",
            StopReason::StepSizeUnderflow { .. } => "step_size_underflow",
            StopReason::Stiff { .. } => "stiff",
            StopReason::MaxSteps { .. } => "max_steps",
            StopReason::Interrupted { .. } => "interrupted",
            StopReason::SolverError { .. } => "solver_error",
        }
    }

    /// The time the run stopped at, `None` if it completed.
    pub fn time(&self) -> Option<f64> {
        match self {
            StopReason::Completed => None,
            StopReason::LiftOff { t, .. }
            | StopReason::InvalidModel { t, .. }
            | StopReason::LeftDomain { t, .. }
            | StopReason::NonFinite { t, .. }
            | StopReason::StepSizeUnderflow { t, .. }
            | StopReason::Stiff { t }
            | StopReason::MaxSteps { t }
            | StopReason::Interrupted { t }
            | StopReason::SolverError { t, .. } => Some(*t),
        }
    }
}

/// `[a, b, c]` with each number in `{:.6e}`.
struct ShownState<'a>(&'a [f64]);

impl fmt::Display for ShownState<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("[")?;
        for (i, value) in self.0.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            write!(f, "{value:.6e}")?;
        }
        f.write_str("]")
    }
}

impl fmt::Display for StopReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let time = self.time().map(ShownTime);
        let t = time.as_ref().map_or(String::new(), ToString::to_string);
        match self {
            StopReason::Completed => write!(f, "the run reached its end time"),
            StopReason::LiftOff { state, .. } => write!(
                f,
                "the body leaves the plane at t = {t} s (g_n reaches 0), state {}",
                ShownState(state)
            ),
            StopReason::InvalidModel { state, .. } => write!(
                f,
                "the model is not defined past t = {t} s: the denominator of g_n vanishes \
                 (the friction mu is too large for this state), state {}",
                ShownState(state)
            ),
            StopReason::LeftDomain {
                state,
                condition,
                failure,
                ..
            } => write!(
                f,
                "{failure} at t = {t} s: the description holds only while {condition}; state {}",
                ShownState(state)
            ),
            StopReason::NonFinite { quantity, .. } => {
                write!(f, "{quantity} is not finite after t = {t} s")
            }
            StopReason::StepSizeUnderflow { state, .. } => write!(
                f,
                "the step size became too small at t = {t} s (state {}); \
                 relax the tolerances or try --method radau5",
                ShownState(state)
            ),
            StopReason::Stiff { .. } => write!(
                f,
                "the problem became stiff at t = {t} s; use --method radau5"
            ),
            StopReason::MaxSteps { .. } => write!(
                f,
                "the run used up its maximum number of steps at t = {t} s"
            ),
            StopReason::Interrupted { .. } => write!(f, "interrupted at t = {t} s"),
            StopReason::SolverError { message, .. } => {
                write!(f, "the solver failed after t = {t} s: {message}")
            }
        }
    }
}

/// A time in a message: nine decimals (`1.500000000`), or six significant
/// digits with an exponent where nine decimals would show a time after the
/// start as `0.000000000`.
struct ShownTime(f64);

impl fmt::Display for ShownTime {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let t = self.0;
        if t != 0.0 && t.abs() < 1e-6 {
            write!(f, "{t:.6e}")
        } else {
            write!(f, "{t:.9}")
        }
    }
}

/// The work a run did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Stats {
    /// Accepted steps.
    pub accepted_steps: usize,
    /// Rejected steps.
    pub rejected_steps: usize,
    /// Evaluations of the right-hand side (those for finite-difference
    /// Jacobians included).
    pub rhs_evaluations: usize,
    /// Evaluations of the Jacobian.
    pub jacobian_evaluations: usize,
    /// Wall time of the integration (s).
    pub wall_time: f64,
}

impl Stats {
    /// Accepted and rejected steps.
    pub fn steps(&self) -> usize {
        self.accepted_steps + self.rejected_steps
    }
}

/// Everything a run gives.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Outcome {
    /// The samples at `k * dt`, every one computed before the run stopped,
    /// then the final state ([`Outcome::last`]) if it is not one of them.
    /// Empty for [`crate::simulate::simulate_streaming`], whose observer got them.
    pub samples: Vec<Sample>,
    /// The initial state.
    pub first: Sample,
    /// The state where the run ended: at `t_end`, or at the event or failure.
    pub last: Sample,
    /// Why the run ended.
    pub stop: StopReason,
    /// The first time `theta` crossed `pi/2` (recorded, the run goes on).
    pub theta_crosses_half_pi: Option<f64>,
    /// The work done.
    pub stats: Stats,
    /// The invariant monitors.
    pub monitors: Monitors,
}

impl Outcome {
    /// The energy lost between the start and the end of the run (J).
    pub fn energy_lost(&self) -> f64 {
        self.first.energy - self.last.energy
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages() {
        let lift = StopReason::LiftOff {
            t: 1.5,
            state: vec![0.1, 2.0],
        };
        assert_eq!(
            lift.to_string(),
            "the body leaves the plane at t = 1.500000000 s (g_n reaches 0), \
             state [1.000000e-1, 2.000000e0]"
        );
        let invalid = StopReason::InvalidModel {
            t: 0.25,
            state: vec![],
        };
        assert!(
            invalid
                .to_string()
                .starts_with("the model is not defined past t = 0.250000000 s: the denominator")
        );
        assert_eq!(invalid.kind(), "invalid_model");
        assert_eq!(invalid.time(), Some(0.25));
        let early = StopReason::MaxSteps { t: 2.5e-9 };
        assert_eq!(
            early.to_string(),
            "the run used up its maximum number of steps at t = 2.500000e-9 s"
        );
        assert!(StopReason::Completed.completed());
        assert_eq!(StopReason::Completed.time(), None);
    }
}
