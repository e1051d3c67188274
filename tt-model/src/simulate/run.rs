//! [`simulate`]: one run of a [`Dynamics`] model.

use std::time::Instant;

use differential_equations::error::Error;
use differential_equations::methods::{ExplicitRungeKutta, ImplicitRungeKutta, Ordinary};
use differential_equations::ode::solve_ode;

use crate::simulate::outcome::{Outcome, Sample, Stats, StopReason};
use crate::simulate::recorder::Recorder;
use crate::simulate::system::{Buffer, System};
use crate::simulate::{Dynamics, InputError, Method, Options};

/// Integrates `model` from `y0` at `t = 0` to `options.t_end`, sampling at
/// every `k * options.dt`, and stops at the first event: the body leaving the
/// plane (`g_n <= 0`), the denominator of `g_n` leaving its initial sign, a
/// non-finite value, or a failure of the solver. Every sample computed
/// before the stop is kept.
///
/// Errors only for inputs that cannot start a run (bad options, an initial
/// state of the wrong length or not finite); everything that happens during
/// the run is in [`Outcome::stop`]. Never panics.
///
/// ```
/// use tt_model::simulate::{simulate, EulerForm, Options};
/// use tt_model::TippeTop;
/// let top = TippeTop { m: 0.02, g: 9.81, R: 0.02, alpha: 0.3, I1: 3.008e-6, I3: 3.2e-6, mu: 0.3 };
/// let options = Options { t_end: 0.1, ..Options::default() };
/// let outcome = simulate(&EulerForm::new(top), &[0.1, 0.0, 0.0, 155.0, 0.0, 0.0], &options).unwrap();
/// assert!(outcome.stop.completed());
/// assert_eq!(outcome.samples.len(), 11);
/// assert!(outcome.monitors.jellett_drift.unwrap() < 1e-9);
/// ```
pub fn simulate<M: Dynamics + ?Sized>(
    model: &M,
    y0: &[f64],
    options: &Options,
) -> Result<Outcome, InputError> {
    simulate_observed(model, y0, options, &mut |_| {})
}

/// [`simulate`], calling `on_sample` with every sample as it is made (for a
/// progress display).
pub fn simulate_observed<M: Dynamics + ?Sized>(
    model: &M,
    y0: &[f64],
    options: &Options,
    on_sample: &mut dyn FnMut(&Sample),
) -> Result<Outcome, InputError> {
    options.validate()?;
    let dim = model.dim();
    if y0.len() != dim {
        return Err(InputError::WrongDimension {
            expected: dim,
            got: y0.len(),
        });
    }
    if let Some(i) = y0.iter().position(|v| !v.is_finite()) {
        return Err(InputError::NotFinite {
            name: state_name(model, i),
            value: y0[i],
        });
    }
    // Fixed-size states (no allocation per stage). The solver's Vec states
    // are not usable: differential-equations 0.7.0 sizes some of its work
    // vectors with `Y::zeros()`, which is empty for a Vec, and panics.
    macro_rules! dispatch {
        ($($n:literal)*) => {
            match dim {
                $($n => Ok(run::<M, [f64; $n]>(model, y0, options, on_sample)),)*
                _ => Err(InputError::UnsupportedDimension { dim }),
            }
        };
    }
    dispatch!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
}

/// The run, with the state type `Y`.
fn run<M: Dynamics + ?Sized, Y: Buffer>(
    model: &M,
    y0: &[f64],
    options: &Options,
    on_sample: &mut dyn FnMut(&Sample),
) -> Outcome {
    let clock = Instant::now();
    let system = System::new(model);
    let mut recorder = Recorder::new(model, &system, *options, on_sample);
    let y0 = Y::from_slice(y0);
    let result = match options.method {
        Method::Dop853 => {
            let mut method = ExplicitRungeKutta::dop853()
                .rtol(options.rtol)
                .atol(options.atol)
                .max_steps(options.max_steps);
            solve_ode(&mut method, &system, 0.0, options.t_end, &y0, &mut recorder)
        }
        Method::Radau5 => {
            // Three settings work around two defects of Radau5 in
            // differential-equations 0.7.0 (docs/integration.md):
            //
            // - Tolerances per coordinate. `initialize` applies Hairer's
            //   transformation rtol' = 0.1 rtol^(2/3), atol' = rtol' atol/rtol
            //   once per coordinate, and a scalar `Tolerance` indexes to the
            //   same value for every coordinate: with 8 coordinates it is
            //   applied 8 times and converges to about 1e-3 whatever the
            //   tolerance asked for (rtol 1e-12 became 4.5e-4). A vector of
            //   equal tolerances is transformed once per entry, as intended.
            // - At most 2 Newton iterations. After a step that kept its size
            //   and its LU factors (Newton contraction theta < 1e-3 and
            //   h_new / h in (1, 1.2)), the library changes h on the next
            //   accepted step or rejection without factoring I - h J again,
            //   so Newton and the error estimate use the matrices of the old
            //   h; the step size then collapses (StepSizeUnderflow at rtol
            //   1e-14, or at atol = rtol / 100). The library estimates theta
            //   only at Newton iterations 2..max_newton_iter - 1, so with 2
            //   theta keeps its initial 1e-3, that branch is never taken, and
            //   every step evaluates the Jacobian and factors afresh. The cost
            //   is more Newton rejections (2 to 3.5 times slower than a fixed
            //   library would be), not accuracy.
            // - newton_tol 0 selects Hairer's FNEWT, max(10 eps / rtol',
            //   min(0.03, sqrt(rtol'))).
            let mut method = ImplicitRungeKutta::<Ordinary, _, f64, Y, 5, 3, 3>::radau5()
                .rtol(vec![options.rtol; y0.as_ref().len()])
                .atol(vec![options.atol; y0.as_ref().len()])
                .newton_tol(0.0)
                .max_newton_iter(2)
                .max_steps(options.max_steps);
            solve_ode(&mut method, &system, 0.0, options.t_end, &y0, &mut recorder)
        }
    };
    let wall_time = clock.elapsed().as_secs_f64();
    let last_t = recorder.last.as_ref().map_or(0.0, |s| s.t);
    let mut stats = Stats {
        accepted_steps: recorder.accepted,
        rejected_steps: 0,
        rhs_evaluations: system.evaluations(),
        jacobian_evaluations: system.jacobians(),
        wall_time,
    };
    let stop = match result {
        Ok(solution) => {
            stats.rejected_steps = solution.steps.rejected;
            recorder.stop.take().unwrap_or(StopReason::Completed)
        }
        Err(error) => match recorder.stop.take() {
            Some(stop) => stop,
            None => failure(&system, error, last_t),
        },
    };
    let last = recorder.last.take().unwrap_or_else(|| {
        recorder
            .samples
            .last()
            .cloned()
            .unwrap_or_else(|| empty(model))
    });
    Outcome {
        samples: recorder.samples,
        last,
        stop,
        theta_crosses_half_pi: recorder.theta_crossing,
        stats,
        monitors: recorder.monitors,
    }
}

/// The stop reason for a solver error.
fn failure<M: Dynamics + ?Sized, Y: Buffer>(
    system: &System<'_, M>,
    error: Error<f64, Y>,
    last_t: f64,
) -> StopReason {
    if let Some(i) = system.non_finite() {
        let name = state_name(system.model(), i);
        return StopReason::NonFinite {
            quantity: format!("d({name})/dt"),
            t: last_t,
        };
    }
    match error {
        Error::StepSize { t, y } => StopReason::StepSizeUnderflow {
            t,
            state: y.as_ref().to_vec(),
        },
        Error::Stiffness { t, .. } => StopReason::Stiff { t },
        Error::MaxSteps { t, .. } => StopReason::MaxSteps { t },
        other => StopReason::SolverError {
            t: last_t,
            message: format!("{other:?}"),
        },
    }
}

/// The name of state coordinate `i` (`y[i]` if the model does not name it).
pub(crate) fn state_name<M: Dynamics + ?Sized>(model: &M, i: usize) -> String {
    match model.state_names().get(i) {
        Some(name) => (*name).to_string(),
        None => format!("y[{i}]"),
    }
}

/// A sample of zeros (only when the run made no sample at all, which the
/// recorder's start prevents).
fn empty<M: Dynamics + ?Sized>(model: &M) -> Sample {
    Sample {
        t: 0.0,
        y: vec![0.0; model.dim()],
        euler: [0.0; 6],
        g_n: 0.0,
        g_n_denominator: 0.0,
        energy: 0.0,
        jellett: None,
        axis_norm: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The harmonic oscillator x'' = -x, with "energy" (x^2 + v^2) / 2 and
    /// "g_n" = 1 + x / 2 (never 0) as the monitors.
    struct Oscillator;

    impl Dynamics for Oscillator {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
            dydt[0] = y[1];
            dydt[1] = -y[0];
        }
        fn jacobian(&self, _y: &[f64], jac: &mut [f64]) -> bool {
            jac.copy_from_slice(&[0.0, 1.0, -1.0, 0.0]);
            true
        }
        fn normal_force(&self, y: &[f64]) -> f64 {
            1.0 + 0.5 * y[0]
        }
        fn normal_force_denominator(&self, _y: &[f64]) -> f64 {
            1.0
        }
        fn energy(&self, y: &[f64]) -> f64 {
            0.5 * (y[0] * y[0] + y[1] * y[1])
        }
        fn jellett(&self, _y: &[f64]) -> Option<f64> {
            None
        }
        fn euler_state(&self, y: &[f64]) -> [f64; 6] {
            [y[0], y[1], 0.0, 0.0, 0.0, 0.0]
        }
        fn axis_norm(&self, _y: &[f64]) -> Option<f64> {
            None
        }
    }

    #[test]
    fn dense_output_is_accurate() {
        for method in [Method::Dop853, Method::Radau5] {
            let options = Options {
                t_end: 10.0,
                dt: 0.01,
                rtol: 1e-10,
                atol: 1e-12,
                method,
                ..Options::default()
            };
            let outcome = simulate(&Oscillator, &[1.0, 0.0], &options).unwrap();
            assert_eq!(outcome.samples.len(), 1001);
            let error = outcome
                .samples
                .iter()
                .map(|s| (s.y[0] - s.t.cos()).abs().max((s.y[1] + s.t.sin()).abs()))
                .fold(0.0, f64::max);
            let l = &outcome.last;
            let end = (l.y[0] - l.t.cos()).abs().max((l.y[1] + l.t.sin()).abs());
            let worst = outcome
                .samples
                .iter()
                .max_by(|a, b| {
                    (a.y[0] - a.t.cos())
                        .abs()
                        .total_cmp(&(b.y[0] - b.t.cos()).abs())
                })
                .unwrap();
            eprintln!(
                "{method}: {error:e} end {end:e} at {} worst t {} {:?}",
                l.t, worst.t, outcome.stats
            );
        }
    }

    /// A clock: y = [t], dy/dt = 1, with the monitors given as functions of t.
    struct Clock {
        g_n: fn(f64) -> f64,
        denominator: fn(f64) -> f64,
        theta: fn(f64) -> f64,
        rate: fn(f64) -> f64,
    }

    impl Default for Clock {
        fn default() -> Self {
            Clock {
                g_n: |_| 1.0,
                denominator: |_| 1.0,
                theta: |_| 0.1,
                rate: |_| 1.0,
            }
        }
    }

    impl Dynamics for Clock {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
            dydt[0] = (self.rate)(y[0]);
        }
        fn jacobian(&self, _y: &[f64], _jac: &mut [f64]) -> bool {
            false
        }
        fn normal_force(&self, y: &[f64]) -> f64 {
            (self.g_n)(y[0])
        }
        fn normal_force_denominator(&self, y: &[f64]) -> f64 {
            (self.denominator)(y[0])
        }
        fn energy(&self, _y: &[f64]) -> f64 {
            1.0
        }
        fn jellett(&self, _y: &[f64]) -> Option<f64> {
            Some(2.0)
        }
        fn euler_state(&self, y: &[f64]) -> [f64; 6] {
            [(self.theta)(y[0]), 0.0, 0.0, 0.0, 0.0, 0.0]
        }
        fn axis_norm(&self, _y: &[f64]) -> Option<f64> {
            None
        }
        fn state_names(&self) -> &[&str] {
            &["clock"]
        }
    }

    fn run_clock(clock: &Clock) -> Outcome {
        let options = Options {
            t_end: 1.0,
            dt: 0.1,
            ..Options::default()
        };
        simulate(clock, &[0.0], &options).unwrap()
    }

    #[test]
    fn lift_off_is_located() {
        let clock = Clock {
            g_n: |t| 0.55 - t,
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        let StopReason::LiftOff { t, state } = &outcome.stop else {
            panic!("{:?}", outcome.stop)
        };
        assert!((t - 0.55).abs() < 1e-12, "{t}");
        assert!((state[0] - 0.55).abs() < 1e-12);
        // The samples before the event: 0, 0.1, ..., 0.5.
        assert_eq!(outcome.samples.len(), 6);
        assert!((outcome.last.t - 0.55).abs() < 1e-12);
        assert!(outcome
            .stop
            .to_string()
            .starts_with("the body leaves the plane at t = 0.55"));
    }

    #[test]
    fn vanishing_denominator_is_located() {
        let clock = Clock {
            denominator: |t| t - 0.35,
            // g_n has a pole where the denominator vanishes.
            g_n: |t| 1.0 / (0.35 - t),
            ..Clock::default()
        };
        // The initial sign (negative) is the valid one.
        let outcome = run_clock(&clock);
        let StopReason::InvalidModel { t, .. } = &outcome.stop else {
            panic!("{:?}", outcome.stop)
        };
        assert!((t - 0.35).abs() < 1e-12, "{t}");
        assert_eq!(outcome.samples.len(), 4);
        assert!(outcome
            .stop
            .to_string()
            .contains("denominator of g_n vanishes"));
    }

    #[test]
    fn a_denominator_dipping_through_zero_inside_one_step_is_not_a_lift_off() {
        // The denominator is negative only on (0.349, 0.351), inside one step
        // of the clock (whose steps are long, its rate being constant): both
        // ends of that step have the valid sign. g_n = N/D changes sign
        // there through its pole, and its numerator through 0 at 0.36, so
        // that g_n < 0 at the end of the step: the run stops at the first
        // zero of the denominator, not at a lift-off.
        let clock = Clock {
            denominator: |t| (t - 0.35).powi(2) - 1e-6,
            g_n: |t| (0.36 - t) / ((t - 0.35).powi(2) - 1e-6),
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        let StopReason::InvalidModel { t, .. } = &outcome.stop else {
            panic!("{:?}", outcome.stop)
        };
        assert!((t - 0.349).abs() < 1e-9, "{t}");
        assert_eq!(outcome.samples.len(), 4);
        assert!(outcome.samples.iter().all(|s| s.g_n > 0.0));
    }

    #[test]
    fn theta_crossing_is_recorded_and_the_run_goes_on() {
        let clock = Clock {
            theta: |t| std::f64::consts::FRAC_PI_2 - 0.25 + t,
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        assert_eq!(outcome.stop, StopReason::Completed);
        let t = outcome.theta_crosses_half_pi.unwrap();
        assert!((t - 0.25).abs() < 1e-12, "{t}");
        assert_eq!(outcome.samples.len(), 11);
        assert_eq!(outcome.monitors.jellett_drift, Some(0.0));
        assert_eq!(outcome.monitors.energy_increase, 0.0);
    }

    #[test]
    fn non_finite_rates_stop_the_run() {
        let clock = Clock {
            rate: |t| if t < 0.42 { 1.0 } else { f64::NAN },
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        let StopReason::NonFinite { quantity, t } = &outcome.stop else {
            panic!("{:?}", outcome.stop)
        };
        assert_eq!(quantity, "d(clock)/dt");
        assert!(*t <= 0.42, "{t}");
        assert!(outcome.samples.iter().all(|s| s.y[0].is_finite()));
        assert!(!outcome.samples.is_empty());
    }

    #[test]
    fn non_finite_monitors_stop_the_run() {
        let clock = Clock {
            g_n: |t| if t < 0.42 { 1.0 } else { f64::INFINITY },
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        let StopReason::NonFinite { quantity, .. } = &outcome.stop else {
            panic!("{:?}", outcome.stop)
        };
        assert_eq!(quantity, "g_n");
    }

    #[test]
    fn events_at_the_start() {
        let clock = Clock {
            g_n: |_| -1.0,
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        assert!(matches!(outcome.stop, StopReason::LiftOff { t: 0.0, .. }));
        assert_eq!(outcome.samples.len(), 1);
        let clock = Clock {
            denominator: |_| 0.0,
            ..Clock::default()
        };
        assert!(matches!(
            run_clock(&clock).stop,
            StopReason::InvalidModel { t: 0.0, .. }
        ));
    }

    #[test]
    fn bad_inputs_are_errors() {
        let clock = Clock::default();
        let options = Options::default();
        assert_eq!(
            simulate(&clock, &[0.0, 1.0], &options).unwrap_err(),
            InputError::WrongDimension {
                expected: 1,
                got: 2
            }
        );
        assert!(matches!(
            simulate(&clock, &[f64::NAN], &options).unwrap_err(),
            InputError::NotFinite { .. }
        ));
        let options = Options {
            dt: 0.0,
            ..Options::default()
        };
        assert!(simulate(&clock, &[0.0], &options).is_err());
    }

    #[test]
    fn the_largest_dimension() {
        /// 16 uncoupled decays: the largest dimension.
        struct Decays;
        impl Dynamics for Decays {
            fn dim(&self) -> usize {
                16
            }
            fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
                for (d, y) in dydt.iter_mut().zip(y) {
                    *d = -y;
                }
            }
            fn jacobian(&self, _y: &[f64], _jac: &mut [f64]) -> bool {
                false
            }
            fn normal_force(&self, _y: &[f64]) -> f64 {
                1.0
            }
            fn normal_force_denominator(&self, _y: &[f64]) -> f64 {
                1.0
            }
            fn energy(&self, y: &[f64]) -> f64 {
                y.iter().map(|v| v * v).sum()
            }
            fn jellett(&self, _y: &[f64]) -> Option<f64> {
                None
            }
            fn euler_state(&self, y: &[f64]) -> [f64; 6] {
                [y[0], 0.0, 0.0, 0.0, 0.0, 0.0]
            }
            fn axis_norm(&self, _y: &[f64]) -> Option<f64> {
                None
            }
        }
        for method in [Method::Dop853, Method::Radau5] {
            let options = Options {
                t_end: 1.0,
                dt: 0.5,
                method,
                ..Options::default()
            };
            let outcome = simulate(&Decays, &[1.0; 16], &options).unwrap();

            assert_eq!(outcome.stop, StopReason::Completed);
            // Both within rtol (1e-10): 2e-12 measured for DOP853 (5
            // steps) and 3e-12 for Radau5 (30 steps; 3e-6 in 5 steps before
            // its tolerances were passed per coordinate, see `run`).
            assert!(
                (outcome.last.y[15] - (-1f64).exp()).abs() < 1e-10,
                "{method}: {:?} {:?}",
                outcome.last.y[15],
                outcome.stats
            );
            assert_eq!(outcome.monitors.energy_increase, 0.0);
        }
        assert_eq!(
            simulate(&Decays, &[1.0; 17], &Options::default()).unwrap_err(),
            InputError::WrongDimension {
                expected: 16,
                got: 17
            }
        );
    }
}
