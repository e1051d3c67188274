//! The invariant monitors of a run ([`Monitors`]), the bookkeeping that
//! updates them step by step and sample by sample, and the verdict on whether a run can be
//! trusted ([`Monitors::warnings`]).

use std::fmt;

use crate::simulate::{Options, Sample};

/// A Jellett drift above this many times `rtol` (relative) makes a run
/// untrusted.
pub const JELLETT_DRIFT_PER_RTOL: f64 = 1e4;

/// An energy increase above this many times `rtol` (relative to `|E(0)|`)
/// makes a run untrusted.
pub const ENERGY_INCREASE_PER_RTOL: f64 = 1e4;

/// A deviation of `|e3|` from 1 above this, or above
/// [`AXIS_NORM_PER_RTOL`]` * rtol` where that is larger, makes a run untrusted.
pub const AXIS_NORM_LIMIT: f64 = 1e-6;

/// See [`AXIS_NORM_LIMIT`]: at loose tolerances `|e3|` may drift as much as
/// the solver was allowed to (1e-3 at rtol 1e-6).
pub const AXIS_NORM_PER_RTOL: f64 = 1e3;

/// The invariant monitors, over the initial state, every accepted step, the
/// samples of an observer that reads them whole ([`crate::simulate::Reads`])
/// and the final state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Monitors {
    /// The largest `|lambda(t) - lambda(0)| / |lambda(0)|` of the Jellett
    /// integral (absolute if `lambda(0) = 0`); `None` if the model has none.
    pub jellett_drift: Option<f64>,
    /// Whether `lambda(0) = 0`, so that [`Monitors::jellett_drift`] is absolute.
    pub jellett_drift_absolute: bool,
    /// The largest increase of the energy over its smallest earlier value
    /// (J), `>= 0`: friction only dissipates, so this measures the error.
    pub energy_increase: f64,
    /// [`Monitors::energy_increase`] relative to `|E(0)|`.
    pub energy_increase_relative: f64,
    /// The largest `| |e3| - 1 |`; `None` if the state has no `e3`.
    pub axis_norm_deviation: Option<f64>,
}

/// A monitor showing that a run's result cannot be trusted.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize),
    serde(tag = "kind", rename_all = "snake_case")
)]
pub enum MonitorWarning {
    /// The Jellett integral, conserved by the equations, drifted.
    JellettDrift {
        /// The largest relative drift.
        drift: f64,
        /// The limit it passed ([`JELLETT_DRIFT_PER_RTOL`] `* rtol`).
        limit: f64,
    },
    /// The energy rose, which friction cannot do.
    EnergyIncrease {
        /// The largest increase relative to `|E(0)|`.
        relative: f64,
        /// The limit it passed ([`ENERGY_INCREASE_PER_RTOL`] `* rtol`).
        limit: f64,
    },
    /// The symmetry axis `e3` stopped being a unit vector.
    AxisNorm {
        /// The largest `| |e3| - 1 |`.
        deviation: f64,
        /// The limit it passed (the larger of [`AXIS_NORM_LIMIT`] and
        /// [`AXIS_NORM_PER_RTOL`]` * rtol`).
        limit: f64,
    },
}

impl Monitors {
    /// What the monitors say against the tolerance the run was asked for:
    /// the Jellett integral drifting by more than
    /// [`JELLETT_DRIFT_PER_RTOL`]` * rtol` (relative; not checked where
    /// `lambda(0) = 0`, which has no scale), the energy rising by more than
    /// [`ENERGY_INCREASE_PER_RTOL`]` * rtol` of `|E(0)|`, `|e3|` off 1 by more
    /// than [`AXIS_NORM_LIMIT`] (or [`AXIS_NORM_PER_RTOL`]` * rtol` where that
    /// is larger). Empty for a run that can be trusted.
    ///
    /// ```
    /// use tt_model::simulate::{MonitorWarning, Monitors, Options};
    /// let options = Options::default(); // rtol 1e-10
    /// let good = Monitors { jellett_drift: Some(1e-11), ..Monitors::default() };
    /// assert!(good.warnings(&options).is_empty());
    /// let bad = Monitors { jellett_drift: Some(2e-5), ..Monitors::default() };
    /// assert!(matches!(bad.warnings(&options)[..], [MonitorWarning::JellettDrift { .. }]));
    /// ```
    pub fn warnings(&self, options: &Options) -> Vec<MonitorWarning> {
        let mut warnings = Vec::new();
        if let Some(drift) = self.jellett_drift {
            let limit = JELLETT_DRIFT_PER_RTOL * options.rtol;
            if !self.jellett_drift_absolute && drift > limit {
                warnings.push(MonitorWarning::JellettDrift { drift, limit });
            }
        }
        let limit = ENERGY_INCREASE_PER_RTOL * options.rtol;
        if self.energy_increase_relative > limit {
            warnings.push(MonitorWarning::EnergyIncrease {
                relative: self.energy_increase_relative,
                limit,
            });
        }
        if let Some(deviation) = self.axis_norm_deviation {
            let limit = AXIS_NORM_LIMIT.max(AXIS_NORM_PER_RTOL * options.rtol);
            if deviation > limit {
                warnings.push(MonitorWarning::AxisNorm { deviation, limit });
            }
        }
        warnings
    }
}

impl fmt::Display for MonitorWarning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MonitorWarning::JellettDrift { drift, limit } => write!(
                f,
                "the Jellett integral drifted by {drift:.3e} (relative), more than {limit:.1e}: \
                 the solver did not meet its tolerance"
            ),
            MonitorWarning::EnergyIncrease { relative, limit } => write!(
                f,
                "the energy rose by {relative:.3e} of E(0), more than {limit:.1e}; \
                 friction cannot do that: the solver did not meet its tolerance"
            ),
            MonitorWarning::AxisNorm { deviation, limit } => write!(
                f,
                "|e3| deviates from 1 by {deviation:.3e}, more than {limit:.1e}: \
                 the solver did not meet its tolerance"
            ),
        }
    }
}

/// The running state behind [`Monitors`]: the reference values at the start
/// and the smallest energy so far.
#[derive(Debug, Clone)]
pub(crate) struct Monitoring {
    jellett0: Option<f64>,
    energy0: f64,
    energy_min: f64,
    pub(crate) monitors: Monitors,
}

impl Monitoring {
    /// The monitors of a run starting at `first`.
    pub(crate) fn new(first: &Sample) -> Self {
        Monitoring {
            jellett0: first.jellett,
            energy0: first.energy,
            energy_min: first.energy,
            monitors: Monitors {
                jellett_drift: first.jellett.map(|_| 0.0),
                jellett_drift_absolute: first.jellett == Some(0.0),
                axis_norm_deviation: first.axis_norm.map(|a| (a - 1.0).abs()),
                ..Monitors::default()
            },
        }
    }

    /// The name of the first non-finite monitored quantity of `sample`.
    pub(crate) fn non_finite(sample: &Sample) -> Option<&'static str> {
        Monitored::of(sample).non_finite()
    }

    /// Updates the monitors with `sample` (whose monitored quantities are
    /// finite).
    pub(crate) fn update(&mut self, sample: &Sample) {
        self.update_with(&Monitored::of(sample));
    }

    /// Updates the monitors with the monitored quantities at one state
    /// (finite): the energy increase is measured from the smallest energy so
    /// far, not from E(0), so that a rise after a dip is seen.
    pub(crate) fn update_with(&mut self, sample: &Monitored) {
        let m = &mut self.monitors;
        let increase = (sample.energy - self.energy_min).max(0.0);
        if increase > m.energy_increase {
            m.energy_increase = increase;
            m.energy_increase_relative = increase / self.energy0.abs().max(f64::MIN_POSITIVE);
        }
        self.energy_min = self.energy_min.min(sample.energy);
        if let (Some(j0), Some(j)) = (self.jellett0, sample.jellett) {
            let drift = if j0 == 0.0 {
                j.abs()
            } else {
                ((j - j0) / j0).abs()
            };
            let largest = m.jellett_drift.get_or_insert(0.0);
            *largest = largest.max(drift);
        }
        if let Some(a) = sample.axis_norm {
            let largest = m.axis_norm_deviation.get_or_insert(0.0);
            *largest = largest.max((a - 1.0).abs());
        }
    }
}

/// The monitored quantities at one state.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Monitored {
    pub(crate) energy: f64,
    pub(crate) jellett: Option<f64>,
    pub(crate) axis_norm: Option<f64>,
}

impl Monitored {
    /// Those of `sample`.
    pub(crate) fn of(sample: &Sample) -> Self {
        Monitored {
            energy: sample.energy,
            jellett: sample.jellett,
            axis_norm: sample.axis_norm,
        }
    }

    /// The name of the first non-finite one.
    pub(crate) fn non_finite(&self) -> Option<&'static str> {
        if !self.energy.is_finite() {
            return Some("energy");
        }
        if self.jellett.is_some_and(|j| !j.is_finite()) {
            return Some("jellett");
        }
        if self.axis_norm.is_some_and(|a| !a.is_finite()) {
            return Some("|e3|");
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(energy: f64, jellett: f64) -> Sample {
        Sample {
            t: 0.0,
            y: vec![],
            euler_state: crate::EulerState::default(),
            g_n: 1.0,
            g_n_denominator: 1.0,
            energy,
            jellett: Some(jellett),
            axis_norm: Some(1.0),
            quantities: Vec::new(),
        }
    }

    #[test]
    fn an_energy_rise_after_a_dip_is_seen() {
        // E: 1.0, 0.5, 0.8: never above E(0), but 0.3 above the minimum.
        let mut monitoring = Monitoring::new(&sample(1.0, 2.0));
        for e in [0.5, 0.8] {
            monitoring.update(&sample(e, 2.0));
        }
        let m = monitoring.monitors;
        assert!((m.energy_increase - 0.3).abs() < 1e-15, "{m:?}");
        assert!((m.energy_increase_relative - 0.3).abs() < 1e-15);
        assert_eq!(m.jellett_drift, Some(0.0));
        let warnings = m.warnings(&Options::default());
        assert!(matches!(
            warnings[..],
            [MonitorWarning::EnergyIncrease { .. }]
        ));
    }

    #[test]
    fn a_falling_energy_is_no_increase() {
        let mut monitoring = Monitoring::new(&sample(1.0, 2.0));
        for e in [0.9, 0.7, 0.7, 0.1] {
            monitoring.update(&sample(e, 2.0));
        }
        assert_eq!(monitoring.monitors.energy_increase, 0.0);
        assert!(monitoring.monitors.warnings(&Options::default()).is_empty());
    }

    #[test]
    fn jellett_and_axis_limits_follow_rtol() {
        let mut monitoring = Monitoring::new(&sample(1.0, 2.0));
        monitoring.update(&Sample {
            axis_norm: Some(1.0 + 2e-6),
            ..sample(1.0, 2.0 * (1.0 + 1e-7))
        });
        let m = monitoring.monitors;
        assert!((m.jellett_drift.unwrap() - 1e-7).abs() < 1e-12);
        // rtol 1e-10: the limit is 1e-6, the drift 1e-7 passes; |e3| does not.
        let options = Options::default();
        assert!(matches!(
            m.warnings(&options)[..],
            [MonitorWarning::AxisNorm { .. }]
        ));
        // rtol 1e-12: the limit is 1e-8, and the drift fails too.
        let tight = Options {
            rtol: 1e-12,
            ..Options::default()
        };
        assert_eq!(m.warnings(&tight).len(), 2);
        // rtol 1e-8: |e3| may drift by up to 1e-5.
        let loose = Options {
            rtol: 1e-8,
            ..Options::default()
        };
        assert!(m.warnings(&loose).is_empty());
        // lambda(0) = 0: an absolute drift has no scale and is not judged.
        let zero = Monitoring::new(&sample(1.0, 0.0)).monitors;
        assert!(zero.jellett_drift_absolute);
    }
}
