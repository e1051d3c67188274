//! [`simulate`]: one run of a [`Dynamics`] model.

use std::time::Instant;

use differential_equations::error::Error;
use differential_equations::methods::{ExplicitRungeKutta, ImplicitRungeKutta, Ordinary};
use differential_equations::ode::solve_ode;

use crate::simulate::dynamics::state_name;
use crate::simulate::initial_step::initial_step;
use crate::simulate::observer::Keep;
use crate::simulate::outcome::{Outcome, Stats, StopReason};
use crate::simulate::recorder::Recorder;
use crate::simulate::solver_state::SolverState;
use crate::simulate::system::{Buffer, System};
use crate::simulate::{Dynamics, InitialState, InputError, Method, Observer, Options};

/// Integrates `model` from `y0` at `t = 0` to `options.t_end`, sampling at
/// every `k * options.dt`, and stops at the first event: the body leaving the
/// plane (`g_n <= 0`), the denominator of `g_n` leaving its valid sign, the
/// state leaving the model's domain, a non-finite value, or a failure of the
/// solver. Every sample computed before the stop is kept in
/// [`Outcome::samples`], and the final state is the last of them.
///
/// The model is a `&dyn Dynamics` (a `&EulerEquations<B>` converts at the
/// call): the forms of the generated bodies run with a solver compiled for
/// their own dimension ([`Dynamics::fixed_run`]), any other model with the
/// one for its [`Dynamics::dim`] of those compiled for every supported
/// dimension.
///
/// `y0` is an [`InitialState`]: an [`crate::EulerState`] for either form of
/// a body, a [`crate::VectorState`] for the vector form, or the model's own
/// coordinates as a slice or array.
///
/// Errors only for inputs that cannot start a run (bad options, parameters
/// that break the body's rules, an initial state of the wrong length, not
/// finite, outside the model's domain or where its equations are not
/// defined, an `atol` not below the state's scale); everything that happens
/// during the run is in [`Outcome::stop`]. Never panics.
///
/// ```
/// use tt_model::simulate::{simulate, EulerEquations, InputError, Options};
/// use tt_model::TippeTop;
/// // a struct literal skips the body's rules; simulate does not
/// let top = TippeTop { m: -1.0, g: 9.81, R: 0.02, alpha: 0.3, I1: 3.008e-6, I3: 3.2e-6, mu: 0.3 };
/// let error = simulate(&EulerEquations::new(top), &[0.1, 0.0, 0.0, 155.0, 0.0, 0.0], &Options::default());
/// assert!(matches!(error, Err(InputError::InvalidParameters { .. })));
/// ```
///
/// ```
/// use tt_model::simulate::{simulate, EulerEquations, Options};
/// use tt_model::TippeTop;
/// let top = TippeTop { m: 0.02, g: 9.81, R: 0.02, alpha: 0.3, I1: 3.008e-6, I3: 3.2e-6, mu: 0.3 };
/// let options = Options { t_end: 0.1, ..Options::default() };
/// let outcome = simulate(&EulerEquations::new(top), &[0.1, 0.0, 0.0, 155.0, 0.0, 0.0], &options).unwrap();
/// assert!(outcome.stop.completed());
/// assert_eq!(outcome.samples.len(), 11);
/// assert_eq!(outcome.samples.last(), Some(&outcome.last));
/// assert!(outcome.monitors.jellett_drift.unwrap() < 1e-9);
/// assert!(outcome.monitors.warnings(&options).is_empty());
/// ```
pub fn simulate<S: InitialState>(
    model: &dyn Dynamics,
    y0: S,
    options: &Options,
) -> Result<Outcome, InputError> {
    let mut keep = Keep::default();
    let mut outcome = simulate_streaming(model, y0, options, &mut keep)?;
    outcome.samples = keep.0;
    Ok(outcome)
}

/// [`simulate`], giving every sample to `observer` as it is made instead of
/// keeping it ([`Outcome::samples`] stays empty), so that a run of any
/// length takes constant memory; the observer can also interrupt the run.
pub fn simulate_streaming<S: InitialState>(
    model: &dyn Dynamics,
    y0: S,
    options: &Options,
    observer: &mut dyn Observer,
) -> Result<Outcome, InputError> {
    options.validate()?;
    if let Some(message) = model.parameter_error() {
        return Err(InputError::InvalidParameters { message });
    }
    let y0 = y0.state_vector(model)?;
    let y0: &[f64] = &y0;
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
    let scale = y0.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    if scale > 0.0 && options.atol >= scale {
        return Err(InputError::AtolTooLarge {
            atol: options.atol,
            scale,
        });
    }
    match model.fixed_run() {
        Some(fixed) => fixed.run_fixed(y0, options, observer),
        None => run_any_dimension(model, y0, options, observer),
    }
}

/// The run of `model`, whose state has `N` coordinates, with the solver for
/// that dimension (what a generated body's [`crate::PreparedBody`] runs).
#[doc(hidden)]
pub fn run_with_dimension<M: Dynamics + ?Sized, const N: usize>(
    model: &M,
    y0: &[f64],
    options: &Options,
    observer: &mut dyn Observer,
) -> Result<Outcome, InputError> {
    run::<M, SolverState<N>>(model, y0, options, observer)
}

/// The run of `model` with the solver for its [`Dynamics::dim`], chosen
/// among those compiled for every dimension from 1 to 16.
#[doc(hidden)]
pub fn run_any_dimension<M: Dynamics + ?Sized>(
    model: &M,
    y0: &[f64],
    options: &Options,
    observer: &mut dyn Observer,
) -> Result<Outcome, InputError> {
    // Fixed-size states (no allocation per stage). The solver's Vec states
    // are not usable: differential-equations 0.7.0 sizes some of its work
    // vectors with `Y::zeros()`, which is empty for a Vec, and panics.
    let dim = model.dim();
    macro_rules! dispatch {
        ($($n:literal)*) => {
            match dim {
                $($n => run::<M, SolverState<$n>>(model, y0, options, observer),)*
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
    observer: &mut dyn Observer,
) -> Result<Outcome, InputError> {
    let clock = Instant::now();
    let system = System::new(model);
    let mut recorder = Recorder::new(model, &system, *options, observer, y0)?;
    let result = if recorder.stop.is_some() {
        // the run ends at its initial state
        None
    } else {
        let mut f0 = vec![0.0; y0.len()];
        model.rhs(y0, &mut f0);
        let tolerances = (options.rtol, options.atol);
        let y0 = Y::from_slice(y0);
        Some(match options.method {
            Method::Dop853 => {
                let h0 = initial_step(model, y0.as_ref(), &f0, 8, tolerances, options.t_end);
                let mut method = ExplicitRungeKutta::dop853()
                    .rtol(options.rtol)
                    .atol(options.atol)
                    .h0(h0)
                    .max_steps(options.max_steps);
                solve_ode(&mut method, &system, 0.0, options.t_end, &y0, &mut recorder)
            }
            Method::Radau5 => {
                let h0 = initial_step(model, y0.as_ref(), &f0, 5, tolerances, options.t_end);
                // newton_tol 0 selects Hairer's FNEWT, max(10 eps / rtol',
                // min(0.03, sqrt(rtol'))). The other settings are the library's
                // defaults, which are Hairer's: at most 7 Newton iterations, and
                // h and the LU factors of I - h J kept for the next step when
                // Newton contracted by less than 1e-3 and the new h would be
                // within a factor (1, 1.2). Two defects of Radau5 in
                // differential-equations 0.7.0 are fixed in the vendored crate
                // (docs/upstream.md): a scalar tolerance was transformed once per
                // coordinate (with 8 coordinates rtol 1e-12 became 4.5e-4), and
                // the factors were kept also when h changed (the step size then
                // collapsed, at atol = rtol / 100 for instance).
                let mut method = ImplicitRungeKutta::<Ordinary, _, f64, Y, 5, 3, 3>::radau5()
                    .rtol(options.rtol)
                    .atol(options.atol)
                    .h0(h0)
                    .newton_tol(0.0)
                    .max_steps(options.max_steps);
                solve_ode(&mut method, &system, 0.0, options.t_end, &y0, &mut recorder)
            }
        })
    };
    let wall_time = clock.elapsed().as_secs_f64();
    let mut stats = Stats {
        accepted_steps: recorder.accepted,
        rejected_steps: 0,
        rhs_evaluations: system.evaluations(),
        jacobian_evaluations: system.jacobians(),
        wall_time,
    };
    let stop = match result {
        None => recorder.stop.take().unwrap_or(StopReason::Completed),
        Some(Ok(solution)) => {
            stats.rejected_steps = solution.steps.rejected;
            recorder.stop.take().unwrap_or(StopReason::Completed)
        }
        Some(Err(error)) => match recorder.stop.take() {
            Some(stop) => stop,
            None => failure(&system, error, recorder.last_time()),
        },
    };
    let last = recorder.finish(&stop);
    Ok(Outcome {
        samples: Vec::new(),
        first: recorder.first.clone(),
        last,
        stop,
        theta_crosses_half_pi: recorder.theta_crossing,
        stats,
        monitors: recorder.monitoring.monitors,
    })
}

/// The stop reason for a solver error after the last accepted time
/// `last_t`, in the user's terms.
fn failure<M: Dynamics + ?Sized, Y: Buffer>(
    system: &System<'_, M>,
    error: Error<f64, Y>,
    last_t: f64,
) -> StopReason {
    if let Some(i) = system.non_finite() {
        // the solver could not find a step whose trial states have finite rates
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
        Error::LinearAlgebra { t, .. } => StopReason::SolverError {
            t,
            message: "the Newton iteration's linear system is singular \
                      (try a tighter rtol, or --method dop853)"
                .into(),
        },
        Error::BadInput { msg } => StopReason::SolverError {
            t: last_t,
            message: format!("the solver refused its input: {msg}"),
        },
        other => StopReason::SolverError {
            t: last_t,
            message: format!("{other:?}"),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulate::Sample;

    #[test]
    fn a_generated_body_runs_with_its_own_dimension_and_the_same_numbers() {
        use crate::simulate::{EulerEquations, VectorEquations};
        use crate::{EulerState, TippeTop, VectorForm};
        let top = TippeTop {
            m: 0.02,
            g: 9.81,
            R: 0.02,
            alpha: 0.3,
            I1: 3.008e-6,
            I3: 3.2e-6,
            mu: 0.3,
        };
        let start = EulerState {
            theta: 0.1,
            omega3: 155.0,
            ..EulerState::default()
        };
        let options = Options {
            t_end: 0.5,
            ..Options::default()
        };
        let euler = EulerEquations::new(top);
        let vector = VectorEquations::new(top);
        let y_euler = start.to_array();
        let y_vector = top.euler_to_vector(&y_euler);
        for (model, y0) in [
            (&euler as &dyn Dynamics, &y_euler[..]),
            (&vector as &dyn Dynamics, &y_vector[..]),
        ] {
            // the forms of a generated body hand the run to the solver of
            // their own dimension ...
            assert!(model.fixed_run().is_some());
            let fixed = simulate(model, y0, &options).expect("runs");
            // ... which gives the samples of the solver chosen at run time
            let mut samples = Vec::new();
            let mut keep = |sample: &Sample| samples.push(sample.clone());
            let any = run_any_dimension(model, y0, &options, &mut keep).expect("runs");
            assert_eq!(fixed.stop, any.stop);
            assert_eq!(fixed.stats.rhs_evaluations, any.stats.rhs_evaluations);
            assert_eq!(fixed.samples.len(), samples.len());
            assert!(
                fixed
                    .samples
                    .iter()
                    .zip(&samples)
                    .all(|(a, b)| a.y == b.y && a.t == b.t)
            );
        }
    }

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
        fn euler_state(&self, y: &[f64]) -> crate::EulerState {
            crate::EulerState::from_array([y[0], y[1], 0.0, 0.0, 0.0, 0.0])
        }
        fn axis_norm(&self, _y: &[f64]) -> Option<f64> {
            None
        }
    }

    /// The samples of x'' = -x from x = 1 at rtol 1e-10 against cos t and
    /// -sin t, over 10 s sampled every 0.01 s (mostly inside the steps, which
    /// are about 0.3 s long).
    ///
    /// DOP853: its steps are accurate to 7e-11 at t = 10, and the order-7
    /// dense output of the vendored library keeps the samples as accurate, so
    /// the bound is 1e-9. The published differential-equations 0.7.0, which
    /// evaluates the interpolant's order-7 part at 1 - s, is off by 6e-7
    /// (docs/upstream.md): this test fails with its interpolant.
    ///
    /// Radau5: its steps are off by 1.4e-10 at t = 10, and its samples, from
    /// the collocation polynomial (of order 3 between the steps), by up to
    /// 4.1e-9 (docs/integration.md); the bound is 1e-8. A sample taken from
    /// the wrong step or at the wrong time is off by about 1e-2 at dt = 0.01.
    #[test]
    fn dense_output_is_accurate() {
        for (method, bound) in [(Method::Dop853, 1e-9), (Method::Radau5, 1e-8)] {
            let options = Options {
                t_end: 10.0,
                dt: 0.01,
                rtol: 1e-10,
                atol: 1e-12,
                method,
                ..Options::default()
            };
            let outcome = simulate(&Oscillator, &[1.0, 0.0], &options).unwrap();
            assert_eq!(outcome.stop, StopReason::Completed);
            assert_eq!(outcome.samples.len(), 1001);
            let error = |s: &Sample| (s.y[0] - s.t.cos()).abs().max((s.y[1] + s.t.sin()).abs());
            let worst = outcome
                .samples
                .iter()
                .max_by(|a, b| error(a).total_cmp(&error(b)))
                .unwrap();
            assert!(
                error(worst) < bound,
                "{method}: the samples are off by up to {:e} (at t = {}), beyond {bound:e}; \
                 at the end t = {} by {:e} ({:?})",
                error(worst),
                worst.t,
                outcome.last.t,
                error(&outcome.last),
                outcome.stats
            );
        }
    }

    /// A clock: y = [t], dy/dt = 1, with the monitors given as functions of t.
    struct Clock {
        g_n: fn(f64) -> f64,
        denominator: fn(f64) -> f64,
        theta: fn(f64) -> f64,
        rate: fn(f64) -> f64,
        /// The value of the one domain condition, [`CLOCK_DOMAIN`].
        domain: fn(f64) -> f64,
    }

    /// The clock's domain condition.
    static CLOCK_DOMAIN: [crate::DomainCondition; 1] = [crate::DomainCondition {
        text: "h(t) > 0",
        failure: "h reaches 0",
        strict: true,
    }];

    impl Default for Clock {
        fn default() -> Self {
            Clock {
                g_n: |_| 1.0,
                denominator: |_| 1.0,
                theta: |_| 0.1,
                rate: |_| 1.0,
                domain: |_| 1.0,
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
        fn euler_state(&self, y: &[f64]) -> crate::EulerState {
            crate::EulerState::from_array([(self.theta)(y[0]), 0.0, 0.0, 0.0, 0.0, 0.0])
        }
        fn axis_norm(&self, _y: &[f64]) -> Option<f64> {
            None
        }
        fn state_names(&self) -> &[&str] {
            &["clock"]
        }
        fn domain_conditions(&self) -> &'static [crate::DomainCondition] {
            &CLOCK_DOMAIN
        }
        fn domain(&self, y: &[f64], out: &mut [f64]) {
            out[0] = (self.domain)(y[0]);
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
        // The samples before the event, 0, 0.1, ..., 0.5, and the event state.
        assert_eq!(outcome.samples.len(), 7);
        assert!((outcome.last.t - 0.55).abs() < 1e-12);
        assert_eq!(outcome.samples.last(), Some(&outcome.last));
        assert!(
            outcome
                .stop
                .to_string()
                .starts_with("the body leaves the plane at t = 0.55")
        );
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
        // 0, 0.1, 0.2, 0.3 and the state at 0.35
        assert_eq!(outcome.samples.len(), 5);
        assert!(
            outcome
                .stop
                .to_string()
                .contains("denominator of g_n vanishes")
        );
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
        assert_eq!(outcome.samples.len(), 5);
        // g_n is positive up to the stop, where it is not defined
        let (last, before) = outcome.samples.split_last().unwrap();
        assert!(before.iter().all(|s| s.g_n > 0.0));
        assert!(last.g_n.is_nan());
    }

    /// The clock's steps are long (its rate is constant): these dips last
    /// 2e-3 and lie inside one step, whose ends are on the good side.
    fn clock_steps_are_long() {
        let outcome = run_clock(&Clock::default());
        assert!(outcome.stats.accepted_steps <= 10, "{:?}", outcome.stats);
    }

    /// The clock's dense output over any step: y = t, exactly.
    struct ExactClock;

    impl differential_equations::interpolate::Interpolation<f64, SolverState<1>> for ExactClock {
        fn interpolate(&mut self, t: f64) -> Result<SolverState<1>, Error<f64, SolverState<1>>> {
            Ok(SolverState([t]))
        }
    }

    /// One accepted step [0, 1] of the clock, handed to the recorder as the
    /// solver hands it: how the step ends.
    fn one_step(clock: &Clock) -> Option<StopReason> {
        use differential_equations::solout::Solout;
        let options = Options {
            t_end: 1.0,
            dt: 1.0,
            ..Options::default()
        };
        let system = System::new(clock);
        let mut observer = |_: &Sample| {};
        let mut recorder = Recorder::new(clock, &system, options, &mut observer, &[0.0]).unwrap();
        let mut solution = differential_equations::solution::Solution::new();
        let (y0, y1) = (SolverState([0.0]), SolverState([1.0]));
        let _ = recorder.solout(1.0, 0.0, &y1, &y0, &mut ExactClock, &mut solution);
        recorder.stop.take()
    }

    /// g_n of [`the_quarters_find_a_dip_that_the_ends_and_the_middle_do_not_show`].
    fn quarter_dip(t: f64) -> f64 {
        0.1 + 0.8 * (t - 0.5).powi(2) - 0.5 * (-((t - 0.25) / 0.03).powi(2)).exp()
    }

    #[test]
    fn the_quarters_find_a_dip_that_the_ends_and_the_middle_do_not_show() {
        // g_n is 0.3, 0.1, 0.3 at 0, 1/2, 1 (near its bad side: the quarters
        // are looked at), and the parabola through those stays above 0.1;
        // a narrow dip at t = 0.25 takes it to -0.35 there
        let clock = Clock {
            g_n: quarter_dip,
            ..Clock::default()
        };
        let Some(StopReason::LiftOff { t, .. }) = one_step(&clock) else {
            panic!("the dip at the quarter is not seen")
        };
        assert!(t > 0.15 && t < 0.25, "{t}");
        assert!(
            quarter_dip(t).abs() < 1e-9,
            "g_n = {} at {t}",
            quarter_dip(t)
        );
    }

    #[test]
    fn a_lift_off_inside_one_step_is_found() {
        clock_steps_are_long();
        let clock = Clock {
            g_n: |t| (t - 0.55).powi(2) - 1e-6,
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        let StopReason::LiftOff { t, .. } = &outcome.stop else {
            panic!("{:?}", outcome.stop)
        };
        assert!((t - 0.549).abs() < 1e-9, "{t}");
        assert!(outcome.samples.iter().all(|s| s.g_n > 0.0 || s.t == *t));
    }

    #[test]
    fn leaving_the_domain_inside_one_step_is_found() {
        clock_steps_are_long();
        let clock = Clock {
            domain: |t| (t - 0.35).powi(2) - 1e-6,
            // g_n dips later: the domain comes first
            g_n: |t| (t - 0.55).powi(2) - 1e-6,
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        let StopReason::LeftDomain { t, condition, .. } = &outcome.stop else {
            panic!("{:?}", outcome.stop)
        };
        assert!((t - 0.349).abs() < 1e-9, "{t}");
        assert_eq!(condition, "h(t) > 0");
    }

    #[test]
    fn a_lift_off_before_leaving_the_domain_in_the_same_step_wins() {
        let clock = Clock {
            domain: |t| (t - 0.352).powi(2) - 1e-6,
            g_n: |t| (t - 0.35).powi(2) - 1e-6,
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        let StopReason::LiftOff { t, .. } = &outcome.stop else {
            panic!("{:?}", outcome.stop)
        };
        assert!((t - 0.349).abs() < 1e-9, "{t}");
    }

    #[test]
    fn a_dip_that_stays_above_zero_is_no_event() {
        let clock = Clock {
            g_n: |t| (t - 0.55).powi(2) + 1e-6,
            domain: |t| (t - 0.35).powi(2) + 1e-9,
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        assert_eq!(outcome.stop, StopReason::Completed);
    }

    #[test]
    fn theta_passing_pi_2_and_back_inside_one_step_is_a_crossing() {
        clock_steps_are_long();
        let clock = Clock {
            theta: |t| std::f64::consts::FRAC_PI_2 - (t - 0.55).powi(2) + 1e-6,
            ..Clock::default()
        };
        let outcome = run_clock(&clock);
        assert_eq!(outcome.stop, StopReason::Completed);
        let t = outcome.theta_crosses_half_pi.expect("crossed");
        assert!((t - 0.549).abs() < 1e-9, "{t}");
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
        // The equations are not defined at the initial state: refused.
        let clock = Clock {
            denominator: |_| 0.0,
            ..Clock::default()
        };
        let options = Options {
            t_end: 1.0,
            dt: 0.1,
            ..Options::default()
        };
        assert_eq!(
            simulate(&clock, &[0.0], &options).unwrap_err(),
            InputError::UndefinedAtStart { denominator: 0.0 }
        );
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
            fn euler_state(&self, y: &[f64]) -> crate::EulerState {
                crate::EulerState::from_array([y[0], 0.0, 0.0, 0.0, 0.0, 0.0])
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
            // steps) and 6e-12 for Radau5 (26 steps; 3e-6 in 5 steps when
            // its scalar tolerance was transformed once per coordinate, see
            // `run`).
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
