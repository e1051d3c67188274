//! [`Check`]: a run compared with the same run at a tighter tolerance, which
//! says whether the tolerance asked for answers the question asked of it.
//!
//! The invariant monitors only see errors that break a conservation law; an
//! error along the trajectory that keeps them (a phase error, an event moved
//! or missed) is seen only by solving again more accurately. The reference
//! run is made with `rtol` and `atol` [`CHECK_FACTOR`] times smaller, and the
//! two are compared at their common sample times and on their events.

use std::fmt;

use crate::simulate::{
    CHECK_FACTOR, Dynamics, InitialState, InputError, MIN_RTOL, Observer, Options, Outcome, Sample,
    simulate_streaming,
};

/// The default largest difference between a run and its reference at which
/// they agree: relative to each coordinate's largest magnitude along the
/// reference, and to the run's duration for event times.
pub const CHECK_TOLERANCE: f64 = 1e-3;

/// The most samples of each run kept for the comparison (evenly thinned
/// beyond).
pub const CHECK_SAMPLES: usize = 10_000;

/// The samples of a run kept for [`Check`]: every `stride`-th, so that at
/// most [`CHECK_SAMPLES`] are kept. An [`Observer`] on its own or beside
/// another ([`Thinned::keep`]).
#[derive(Debug, Clone)]
pub struct Thinned {
    stride: usize,
    seen: usize,
    samples: Vec<(f64, Vec<f64>)>,
}

impl Thinned {
    /// Room for the samples of a run with `options`.
    pub fn new(options: &Options) -> Self {
        let count = options.sample_count().max(1);
        Thinned {
            stride: count.div_ceil(CHECK_SAMPLES).max(1),
            seen: 0,
            samples: Vec::with_capacity(count.min(CHECK_SAMPLES) + 1),
        }
    }

    /// Keeps `sample` if it is one of every `stride`.
    pub fn keep(&mut self, sample: &Sample) {
        if self.seen.is_multiple_of(self.stride) {
            self.samples.push((sample.t, sample.y.clone()));
        }
        self.seen += 1;
    }
}

impl Observer for Thinned {
    fn sample(&mut self, sample: &Sample) {
        self.keep(sample);
    }
}

/// What the comparison of a run with its reference found.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Check {
    /// The reference run's relative tolerance.
    pub rtol: f64,
    /// The largest difference at which the runs agree ([`CHECK_TOLERANCE`]
    /// by default).
    pub tolerance: f64,
    /// Whether they agree: the same stop, at times within `tolerance` of the
    /// duration; both or neither crossing pi/2, at such times; and every
    /// common sample within `tolerance`.
    pub agrees: bool,
    /// The largest difference of a common sample, relative to its
    /// coordinate's largest magnitude along the reference.
    pub trajectory_difference: f64,
    /// The coordinate and time of that difference.
    pub worst: Option<(String, f64)>,
    /// How the reference stopped (`StopReason::kind`).
    pub reference_stop: &'static str,
    /// When the reference stopped (`None`: at its end time).
    pub reference_stop_time: Option<f64>,
    /// The difference of the stop times, where both runs stopped early the
    /// same way.
    pub stop_time_difference: Option<f64>,
    /// When the reference's theta first crossed pi/2.
    pub reference_crossing: Option<f64>,
    /// The difference of the times theta first crossed pi/2, where both did.
    pub crossing_difference: Option<f64>,
}

/// The options of the reference run of `options`: `rtol` and `atol`
/// [`CHECK_FACTOR`] times smaller; an error if the tighter `rtol` is below
/// what double precision can serve.
///
/// ```
/// use tt_model::simulate::{check_options, Options};
/// let reference = check_options(&Options::default())?; // rtol 1e-10
/// assert!((reference.rtol - 1e-12).abs() < 1e-25);
/// assert!(check_options(&Options { rtol: 1e-14, ..Options::default() }).is_err());
/// # Ok::<(), tt_model::simulate::InputError>(())
/// ```
pub fn check_options(options: &Options) -> Result<Options, InputError> {
    let reference = Options {
        rtol: options.rtol / CHECK_FACTOR,
        atol: options.atol / CHECK_FACTOR,
        ..*options
    };
    if reference.rtol < MIN_RTOL {
        return Err(InputError::CheckRtolTooSmall {
            rtol: options.rtol,
            smallest: MIN_RTOL * CHECK_FACTOR,
        });
    }
    reference.validate()?;
    Ok(reference)
}

/// Runs the reference of a run of `model` from `y0` with `options`, keeping
/// its samples for [`compare`]; it stops at its next step once
/// `interrupted()` (its stop is then `StopReason::Interrupted`).
pub fn reference_run<S: InitialState>(
    model: &dyn Dynamics,
    y0: S,
    options: &Options,
    interrupted: &dyn Fn() -> bool,
) -> Result<(Outcome, Thinned), InputError> {
    let reference = check_options(options)?;
    let mut observer = Interruptible {
        thinned: Thinned::new(&reference),
        interrupted,
    };
    let outcome = simulate_streaming(model, y0, &reference, &mut observer)?;
    Ok((outcome, observer.thinned))
}

/// [`Thinned`], stopping once `interrupted()`.
struct Interruptible<'a> {
    thinned: Thinned,
    interrupted: &'a dyn Fn() -> bool,
}

impl Observer for Interruptible<'_> {
    fn sample(&mut self, sample: &Sample) {
        self.thinned.keep(sample);
    }

    fn interrupted(&mut self) -> bool {
        (self.interrupted)()
    }
}

/// Compares a run (`outcome`, its samples `thinned`) of `model` with
/// `options` and its reference, the differences judged against `tolerance`.
pub fn compare(
    model: &dyn Dynamics,
    options: &Options,
    (outcome, thinned): (&Outcome, &Thinned),
    (reference, reference_samples): (&Outcome, &Thinned),
    tolerance: f64,
) -> Check {
    let names = model.state_names();
    let dim = model.dim();
    // each coordinate's scale: its largest magnitude along the reference
    let mut scale = vec![0.0f64; dim];
    for (_, y) in &reference_samples.samples {
        for (s, v) in scale.iter_mut().zip(y) {
            *s = s.max(v.abs());
        }
    }
    let mut trajectory_difference = 0.0f64;
    let mut worst = None;
    for ((t, y), (t_ref, y_ref)) in thinned.samples.iter().zip(&reference_samples.samples) {
        if t != t_ref {
            // the last sample of a run that stopped between sample times
            break;
        }
        for (j, (v, v_ref)) in y.iter().zip(y_ref).enumerate() {
            let difference = (v - v_ref).abs() / scale[j].max(f64::MIN_POSITIVE);
            if difference > trajectory_difference || difference.is_nan() {
                trajectory_difference = if difference.is_nan() {
                    f64::INFINITY
                } else {
                    difference
                };
                let name = names
                    .get(j)
                    .map_or_else(|| format!("y[{j}]"), |n| n.to_string());
                worst = Some((name, *t));
            }
        }
    }
    let duration = options.t_end;
    let same_stop = outcome.stop.kind() == reference.stop.kind();
    let stop_time_difference = match (outcome.stop.time(), reference.stop.time()) {
        (Some(a), Some(b)) if same_stop => Some((a - b).abs()),
        _ => None,
    };
    let crossing_difference = match (
        outcome.theta_crosses_half_pi,
        reference.theta_crosses_half_pi,
    ) {
        (Some(a), Some(b)) => Some((a - b).abs()),
        _ => None,
    };
    let same_crossing =
        outcome.theta_crosses_half_pi.is_some() == reference.theta_crosses_half_pi.is_some();
    let within = |d: Option<f64>| d.is_none_or(|d| d <= tolerance * duration);
    let agrees = same_stop
        && same_crossing
        && within(stop_time_difference)
        && within(crossing_difference)
        && trajectory_difference <= tolerance;
    Check {
        rtol: options.rtol / CHECK_FACTOR,
        tolerance,
        agrees,
        trajectory_difference,
        worst,
        reference_stop: reference.stop.kind(),
        reference_stop_time: reference.stop.time(),
        stop_time_difference,
        reference_crossing: reference.theta_crosses_half_pi,
        crossing_difference,
    }
}

impl fmt::Display for Check {
    /// The check's verdict and what it measured, in one sentence.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let verdict = if self.agrees {
            "agrees with"
        } else {
            "DISAGREES with"
        };
        write!(
            f,
            "the run {verdict} its rerun at rtol {:.0e}: the samples differ by {:.3e} of their scale",
            self.rtol, self.trajectory_difference
        )?;
        if let Some((name, t)) = &self.worst {
            write!(f, " ({name} at t = {t:.6} s)")?;
        }
        match (self.stop_time_difference, self.reference_stop_time) {
            (Some(d), _) => write!(f, ", the stop times by {d:.3e} s")?,
            (None, Some(t)) => write!(
                f,
                "; the rerun stops with {} at t = {t:.6} s",
                self.reference_stop
            )?,
            (None, None) => write!(f, "; the rerun reaches its end time")?,
        }
        match (self.crossing_difference, self.reference_crossing) {
            (Some(d), _) => write!(f, ", theta's crossings of pi/2 by {d:.3e} s")?,
            (None, Some(t)) => write!(f, "; the rerun's theta crosses pi/2 at t = {t:.6} s")?,
            (None, None) => {}
        }
        write!(f, " (agreement: within {:.0e})", self.tolerance)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulate::{EulerEquations, VectorEquations};
    use crate::{EulerState, TippeTop};

    fn top() -> TippeTop {
        TippeTop {
            m: 0.02,
            g: 9.81,
            R: 0.02,
            alpha: 0.3,
            I1: 3.008e-6,
            I3: 3.2e-6,
            mu: 0.3,
        }
    }

    fn checked(model: &dyn Dynamics, rtol: f64, t_end: f64) -> Check {
        let start = EulerState {
            theta: 0.1,
            omega3: 155.0,
            ..EulerState::default()
        };
        let options = Options {
            t_end,
            rtol,
            ..Options::default()
        };
        let mut thinned = Thinned::new(&options);
        let outcome = simulate_streaming(model, start, &options, &mut thinned).unwrap();
        let (reference, samples) = reference_run(model, start, &options, &|| false).unwrap();
        compare(
            model,
            &options,
            (&outcome, &thinned),
            (&reference, &samples),
            CHECK_TOLERANCE,
        )
    }

    #[test]
    fn a_loose_tolerance_disagrees_and_the_default_agrees() {
        // rtol 1e-3 over 5 s: theta 0.26 (vector) or 0.54 (Euler) where
        // the accurate answer is 0.5416; the monitors do not see it
        let vector = VectorEquations::new(top());
        let euler = EulerEquations::new(top());
        for model in [&vector as &dyn Dynamics, &euler] {
            let loose = checked(model, 1e-3, 5.0);
            assert!(!loose.agrees, "{loose}");
            assert!(loose.trajectory_difference > 1e-2, "{loose}");
            let tight = checked(model, 1e-10, 5.0);
            assert!(tight.agrees, "{tight}");
            assert!(tight.trajectory_difference < 1e-6, "{tight}");
        }
    }

    #[test]
    fn thinning_keeps_at_most_the_limit_and_the_first_sample() {
        let options = Options {
            t_end: 1.0,
            dt: 1e-5,
            ..Options::default()
        };
        let mut thinned = Thinned::new(&options);
        for k in 0..options.sample_count() {
            thinned.keep(&Sample {
                t: k as f64 * options.dt,
                y: vec![0.0],
                euler_state: EulerState::default(),
                g_n: 1.0,
                g_n_denominator: 1.0,
                energy: 1.0,
                jellett: None,
                axis_norm: None,
                quantities: Vec::new(),
            });
        }
        assert!(
            thinned.samples.len() <= CHECK_SAMPLES,
            "{}",
            thinned.samples.len()
        );
        assert!(thinned.samples.len() >= CHECK_SAMPLES / 2);
        assert_eq!(thinned.samples[0].0, 0.0);
    }

    #[test]
    fn a_check_tighter_than_double_precision_is_refused() {
        let options = Options {
            rtol: 1e-14,
            ..Options::default()
        };
        let error = check_options(&options).unwrap_err();
        assert!(error.to_string().contains("--check"), "{error}");
    }
}
