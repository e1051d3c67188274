//! [`Options`] of a run and the [`InputError`]s that keep it from starting.

use std::fmt;

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize),
    serde(rename_all = "lowercase")
)]
pub enum Method {
    /// Dormand and Prince's explicit Runge-Kutta method of order 8(5,3) with
    /// its dense output of order 7: the default, for non-stiff runs.
    #[default]
    Dop853,
    /// Radau IIA of order 5 (implicit, L-stable; Hairer and Wanner's
    /// RADAU5 as `differential-equations` 0.7.0 implements it, with the
    /// settings that work around its defects, see `docs/integration.md`),
    /// for stiff runs (large friction): uses
    /// [`crate::simulate::Dynamics::jacobian`] when the model has one, finite
    /// differences otherwise. Over the default top's first second (rtol
    /// 1e-6 to 1e-12, atol = rtol / 100) its samples are within 2 to 33 rtol
    /// of a converged reference (DOP853: 3 to 4 rtol), in 3 to 7 times
    /// DOP853's steps; its global error goes as rtol^(5/6), and its dense
    /// output is the collocation polynomial (order 3).
    Radau5,
}

impl Method {
    /// The method's name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Method::Dop853 => "dop853",
            Method::Radau5 => "radau5",
        }
    }
}

impl fmt::Display for Method {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// How to run an integration from `t = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Options {
    /// The end time (s), `> 0`.
    pub t_end: f64,
    /// The relative tolerance of the local error, `> 0`.
    pub rtol: f64,
    /// The absolute tolerance of the local error, `> 0`.
    pub atol: f64,
    /// The output sampling interval (s), `> 0`: the run is sampled at every
    /// `k * dt <= t_end` (from the solver's dense output).
    pub dt: f64,
    /// The integration method.
    pub method: Method,
    /// The most steps (accepted and rejected) before the run stops.
    pub max_steps: usize,
}

impl Default for Options {
    /// The defaults of `tt simulate`: 12 s, rtol 1e-10, atol 1e-12, samples
    /// every 0.01 s, DOP853, at most ten million steps.
    fn default() -> Self {
        Options {
            t_end: 12.0,
            rtol: 1e-10,
            atol: 1e-12,
            dt: 0.01,
            method: Method::Dop853,
            max_steps: 10_000_000,
        }
    }
}

/// The most samples one run may produce (`t_end / dt`), to keep a typing
/// mistake from running for days or filling a disk.
pub const MAX_SAMPLES: f64 = 1.0e8;

/// The smallest relative tolerance: ten machine epsilons (about 2.2e-15).
/// Below it the local error cannot be estimated in double precision (Hairer's
/// codes refuse `rtol <= 10 u` for the same reason).
pub const MIN_RTOL: f64 = 10.0 * f64::EPSILON;

/// How many times tighter the tolerances of a run's check are
/// ([`crate::simulate::reference_run`]).
pub const CHECK_FACTOR: f64 = 100.0;

impl Options {
    /// Checks the options: every number finite and positive, `rtol` in
    /// `[MIN_RTOL, 1)` and not too many samples. (The absolute tolerance is
    /// checked against the initial state by [`crate::simulate::simulate`].)
    /// A `dt` longer than the run is allowed: the samples are the initial
    /// and the final state.
    ///
    /// ```
    /// use tt_model::simulate::{InputError, Options};
    /// assert!(Options::default().validate().is_ok());
    /// let tight = Options { rtol: 1e-16, ..Options::default() };
    /// assert!(matches!(tight.validate(), Err(InputError::RtolTooSmall { .. })));
    /// let sparse = Options { t_end: 1.0, dt: 2.0, ..Options::default() };
    /// assert!(sparse.validate().is_ok());
    /// assert_eq!(sparse.sample_count(), 1); // and the final state
    /// ```
    pub fn validate(&self) -> Result<(), InputError> {
        let positive = [
            ("t_end", self.t_end),
            ("rtol", self.rtol),
            ("atol", self.atol),
            ("dt", self.dt),
        ];
        for (name, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(InputError::NotPositive { name, value });
            }
        }
        if self.rtol < MIN_RTOL {
            return Err(InputError::RtolTooSmall { rtol: self.rtol });
        }
        if self.rtol >= 1.0 {
            return Err(InputError::RtolTooLarge { rtol: self.rtol });
        }
        if self.t_end / self.dt > MAX_SAMPLES {
            return Err(InputError::TooManySamples {
                t_end: self.t_end,
                dt: self.dt,
            });
        }
        if self.max_steps == 0 {
            return Err(InputError::NoSteps);
        }
        Ok(())
    }

    /// The number of sample times `k * dt` in `[0, t_end]` (with a tolerance
    /// of a millionth of `dt`, so that `t_end = 0.05, dt = 0.01` gives 6).
    pub fn sample_count(&self) -> usize {
        // Validated options keep this below MAX_SAMPLES + 2.
        (self.t_end / self.dt + 1e-6).floor() as usize + 1
    }

    /// The `k`-th sample time.
    pub fn sample_time(&self, k: usize) -> f64 {
        (k as f64 * self.dt).min(self.t_end)
    }
}

/// Why a run could not start.
#[derive(Debug, Clone, PartialEq)]
pub enum InputError {
    /// An option that must be a finite positive number is not.
    NotPositive {
        /// The option's name.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// `t_end / dt` is beyond [`MAX_SAMPLES`].
    TooManySamples {
        /// The end time.
        t_end: f64,
        /// The sampling interval.
        dt: f64,
    },
    /// `max_steps` is 0.
    NoSteps,
    /// `rtol` is below [`MIN_RTOL`].
    RtolTooSmall {
        /// The relative tolerance.
        rtol: f64,
    },
    /// `rtol` is too small for a check at a tolerance [`CHECK_FACTOR`] times
    /// tighter.
    CheckRtolTooSmall {
        /// The relative tolerance.
        rtol: f64,
        /// The smallest that can be checked.
        smallest: f64,
    },
    /// `rtol` is 1 or more: no digit would be right.
    RtolTooLarge {
        /// The relative tolerance.
        rtol: f64,
    },
    /// `atol` is not smaller than the scale of the initial state (its
    /// largest coordinate): the solver would control no digit of it.
    AtolTooLarge {
        /// The absolute tolerance.
        atol: f64,
        /// The largest `|y0_i|`.
        scale: f64,
    },
    /// The initial state is outside the domain of the model's description
    /// ([`crate::ContactBody::DOMAIN`]).
    OutsideDomain {
        /// The condition that fails.
        condition: String,
        /// What that means.
        failure: String,
    },
    /// The equations are not defined at the initial state: the denominator
    /// of `g_n` is 0 or has the sign it has where friction cannot act.
    UndefinedAtStart {
        /// The denominator of `g_n` there.
        denominator: f64,
    },
    /// The initial state does not have the model's dimension.
    WrongDimension {
        /// The model's dimension.
        expected: usize,
        /// The length of the initial state.
        got: usize,
    },
    /// The model's parameters break a rule of its body (`m > 0`, `I3 <= 2 I1`, ...).
    InvalidParameters {
        /// Which rule, and the value.
        message: String,
    },
    /// The model's dimension is beyond what [`crate::simulate::simulate`]
    /// supports (16).
    UnsupportedDimension {
        /// The model's dimension.
        dim: usize,
    },
    /// An Euler initial state gives a coordinate that the model's state does
    /// not have a value other than 0 (`nu_x` of a rolling body, `phi_dot` of a
    /// planar one).
    NotInState {
        /// The coordinate.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The model's coordinates.
        state: &'static [&'static str],
    },
    /// The initial state is an [`crate::EulerState`] but the model has no
    /// map from Euler coordinates ([`crate::simulate::Dynamics::state_from_euler`]).
    NoEulerMap,
    /// A coordinate of the initial state is not finite.
    NotFinite {
        /// The coordinate's name (or `y[i]`).
        name: String,
        /// Its value.
        value: f64,
    },
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            InputError::NotPositive { name, value } => {
                write!(f, "{name} must be a finite number > 0, got {value}")
            }
            InputError::TooManySamples { t_end, dt } => write!(
                f,
                "t_end / dt = {} samples is too many (at most {MAX_SAMPLES:e}); increase dt",
                t_end / dt
            ),
            InputError::NoSteps => write!(f, "max_steps must be at least 1"),
            InputError::RtolTooSmall { rtol } => write!(
                f,
                "rtol = {rtol:e} is below what double precision can deliver; \
                 use at least {MIN_RTOL:.1e} (ten machine epsilons)"
            ),
            InputError::CheckRtolTooSmall { rtol, smallest } => write!(
                f,
                "--check reruns at rtol {:.1e}, below what double precision can deliver; \
                 check runs of rtol {smallest:.1e} or more (this one has {rtol:e})",
                rtol / CHECK_FACTOR
            ),
            InputError::RtolTooLarge { rtol } => {
                write!(
                    f,
                    "rtol = {rtol:e} must be below 1 (1e-6 to 1e-12 is usual)"
                )
            }
            InputError::AtolTooLarge { atol, scale } => write!(
                f,
                "atol = {atol:e} is not smaller than the initial state's scale \
                 (its largest coordinate is {scale:.3e}): no digit would be controlled; \
                 use a much smaller atol"
            ),
            InputError::OutsideDomain { condition, failure } => write!(
                f,
                "the initial state is outside the body's domain: {condition} does not hold \
                 ({failure})"
            ),
            InputError::UndefinedAtStart { denominator } => write!(
                f,
                "the equations are not defined at the initial state: the denominator of g_n \
                 is {denominator:e}, of the wrong sign (the friction mu is too large for this \
                 state)"
            ),
            InputError::WrongDimension { expected, got } => write!(
                f,
                "the initial state has {got} coordinates, the model has {expected}"
            ),
            InputError::InvalidParameters { message } => {
                write!(f, "bad parameters: {message}")
            }
            InputError::UnsupportedDimension { dim } => write!(
                f,
                "models of dimension {dim} are not supported (at most 16)"
            ),
            InputError::NotInState { name, value, state } => write!(
                f,
                "the initial {name} = {value} is not a coordinate of this body, whose state is \
                 ({}): leave it 0",
                state.join(", ")
            ),
            InputError::NoEulerMap => write!(
                f,
                "this model takes no Euler state: give its own coordinates"
            ),
            InputError::NotFinite { name, value } => {
                write!(f, "the initial {name} is not finite ({value})")
            }
        }
    }
}

impl std::error::Error for InputError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        assert_eq!(Options::default().validate(), Ok(()));
        assert_eq!(Options::default().sample_count(), 1201);
    }

    #[test]
    fn sample_count_tolerates_rounding() {
        let options = Options {
            t_end: 0.05,
            dt: 0.01,
            ..Options::default()
        };
        assert_eq!(options.sample_count(), 6);
        let options = Options {
            t_end: 0.055,
            dt: 0.01,
            ..Options::default()
        };
        assert_eq!(options.sample_count(), 6);
        assert_eq!(options.sample_time(5), 0.05);
    }

    #[test]
    fn bad_options() {
        for (t_end, rtol, atol, dt) in [
            (0.0, 1e-6, 1e-6, 0.1),
            (1.0, -1e-6, 1e-6, 0.1),
            (1.0, 1e-6, f64::NAN, 0.1),
            (1.0, 1e-6, 1e-6, f64::INFINITY),
        ] {
            let options = Options {
                t_end,
                rtol,
                atol,
                dt,
                ..Options::default()
            };
            assert!(matches!(
                options.validate(),
                Err(InputError::NotPositive { .. })
            ));
        }
        let options = Options {
            t_end: 1e10,
            dt: 1e-3,
            ..Options::default()
        };
        assert!(matches!(
            options.validate(),
            Err(InputError::TooManySamples { .. })
        ));
    }
}
