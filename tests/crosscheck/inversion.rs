//! Integration (`tt_model::simulate`) of the paper's tippe top: the full
//! inversion in the vector form, the invariant monitors along runs of both
//! forms, the validity event for large friction, and Radau5 against DOP853.

use crate::support;

use support::{PAPER_START, paper_top};
use tt_model::simulate::{
    Dynamics, EulerEquations, InputError, Method, Options, Outcome, StopReason, VectorEquations,
    simulate,
};
use tt_model::{EulerState, TippeTop, VectorForm};

fn run(top: TippeTop, y0: &[f64], options: &Options) -> Outcome {
    simulate(&EulerEquations::new(top), y0, options).expect("valid inputs")
}

/// The default run (t from 0 to 12 s, rtol 1e-10) in the vector form, which
/// goes through theta close to 0 without a coordinate singularity.
#[test]
fn the_default_tippe_top_inverts_onto_the_state_jellett_predicts() {
    let top = paper_top(0.3);
    let y0 = top.euler_to_vector(&PAPER_START);
    let outcome =
        simulate(&VectorEquations::new(top), &y0, &Options::default()).expect("valid inputs");
    assert_eq!(outcome.stop, StopReason::Completed, "{}", outcome.stop);
    assert_eq!(outcome.samples.len(), 1201);
    let end = &outcome.last;
    assert!(
        (end.theta() - std::f64::consts::PI).abs() < 0.01,
        "final theta {}",
        end.theta()
    );
    // spinning on the handle, theta = pi: lambda = -R (1 + alpha) I3 omega3
    let lambda = top.vector_jellett_integral(&y0);
    let omega3 = -lambda / (top.R * top.I3 * (1.0 + top.alpha));
    let d = (end.omega3() - omega3).abs() / omega3.abs();
    assert!(
        d < 1e-4,
        "final omega3 {} vs {omega3} predicted ({d:e})",
        end.omega3()
    );
    let inverted = EulerState {
        theta: std::f64::consts::PI,
        omega3,
        ..Default::default()
    };
    let energy = top.energy(&inverted);
    let d = (end.energy - energy).abs() / energy;
    assert!(
        d < 1e-4,
        "final energy {} vs {energy} of the inverted spinning state ({d:e})",
        end.energy
    );
    // the invariants along the whole run
    let drift = outcome
        .monitors
        .jellett_drift
        .expect("the tippe top has one");
    assert!(drift < 1e-9, "Jellett drift {drift:e}");
    assert!(outcome.monitors.energy_increase_relative <= 1e-12);
    assert!(
        outcome
            .monitors
            .axis_norm_deviation
            .expect("e3 is in the state")
            < 1e-9
    );
    assert!(outcome.theta_crosses_half_pi.is_some());
}

/// The long run: the default top for 1000 s (the default tolerances, samples
/// every 0.1 s). Once inverted it stays on the inverted spinning state that
/// Jellett's integral predicts, and the integral drifts by less than 1e-8.
#[test]
fn the_default_tippe_top_stays_inverted_for_1000_s() {
    let top = paper_top(0.3);
    let y0 = top.euler_to_vector(&PAPER_START);
    let options = Options {
        t_end: 1000.0,
        dt: 0.1,
        ..Options::default()
    };
    let outcome = simulate(&VectorEquations::new(top), &y0, &options).expect("valid inputs");
    assert_eq!(outcome.stop, StopReason::Completed, "{}", outcome.stop);
    assert_eq!(outcome.samples.len(), 10_001);
    let lambda = top.vector_jellett_integral(&y0);
    let omega3 = -lambda / (top.R * top.I3 * (1.0 + top.alpha));
    // the inversion takes about 6 s in the paper's Figure; from 20 s on the
    // top spins on its handle: theta near pi, omega3 at Jellett's value
    let inverted: Vec<_> = outcome.samples.iter().filter(|s| s.t >= 20.0).collect();
    assert!(!inverted.is_empty());
    for sample in &inverted {
        assert!(
            (sample.theta() - std::f64::consts::PI).abs() < 1e-3,
            "theta = {} at t = {}",
            sample.theta(),
            sample.t
        );
        let d = (sample.omega3() - omega3).abs() / omega3.abs();
        assert!(
            d < 1e-4,
            "omega3 = {} at t = {} ({d:e})",
            sample.omega3(),
            sample.t
        );
        assert!(sample.g_n > 0.0);
    }
    // and the inversion is complete: theta tends to pi
    let end = (outcome.last.theta() - std::f64::consts::PI).abs();
    let at_20 = (inverted[0].theta() - std::f64::consts::PI).abs();
    assert!(
        end <= at_20,
        "theta moves away from pi: {at_20:e} at 20 s, {end:e} at 1000 s"
    );
    let drift = outcome
        .monitors
        .jellett_drift
        .expect("the tippe top has one");
    assert!(drift < 1e-8, "Jellett drift {drift:e} over 1000 s");
    assert!(outcome.monitors.energy_increase_relative <= 1e-10);
    assert!(
        outcome
            .monitors
            .axis_norm_deviation
            .expect("e3 is in the state")
            < 1e-8
    );
    println!(
        "1000 s: {} accepted steps, Jellett drift {drift:.3e}, | |e3| - 1 | <= {:.3e}, final theta - pi = {:.3e}",
        outcome.stats.accepted_steps,
        outcome.monitors.axis_norm_deviation.unwrap_or(0.0),
        outcome.last.theta() - std::f64::consts::PI
    );
}

#[test]
fn the_default_top_keeps_its_invariants_for_a_second() {
    let options = Options {
        t_end: 1.0,
        ..Options::default()
    };
    let outcome = run(paper_top(0.3), &PAPER_START, &options);
    assert_eq!(outcome.stop, StopReason::Completed);
    assert_eq!(outcome.samples.len(), 101);
    let drift = outcome
        .monitors
        .jellett_drift
        .expect("the tippe top has one");
    assert!(drift < 1e-9, "Jellett drift {drift:e}");
    let increase = outcome.monitors.energy_increase_relative;
    assert!(increase <= 1e-12, "energy increase {increase:e}");
    // Sample by sample, too.
    let e0 = outcome.samples[0].energy;
    for pair in outcome.samples.windows(2) {
        assert!(
            pair[1].energy <= pair[0].energy + 1e-12 * e0.abs(),
            "the energy increases at t = {}",
            pair[1].t
        );
    }
    // The top loses energy to friction and does not cross pi/2 in a second.
    assert!(outcome.energy_lost() > 0.0);
    assert_eq!(outcome.theta_crosses_half_pi, None);
    assert!(outcome.samples.iter().all(|s| s.g_n > 0.0));
}

#[test]
fn large_friction_at_a_state_where_the_model_is_undefined_is_refused() {
    // mu = 50 s/m with the contact point gliding at 0.1 m/s: the denominator
    // of g_n has the sign opposite to the frictionless one, so the model is
    // not defined at this state, and the run does not start.
    let top = paper_top(50.0);
    let y0 = [0.5, 0.0, 0.0, 155.0, 0.1, 0.0];
    let form = EulerEquations::new(top);
    let denominator = form.normal_force_denominator(&y0);
    assert!(denominator > 0.0);
    assert_eq!(form.valid_denominator_sign(&y0), Some(-1.0));
    let error = simulate(&form, &y0, &Options::default()).unwrap_err();
    assert_eq!(error, InputError::UndefinedAtStart { denominator });
    let message = error.to_string();
    assert!(
        message.starts_with(
            "the equations are not defined at the initial state: the denominator of g_n is"
        ) && message.ends_with("(the friction mu is too large for this state)"),
        "{message}"
    );
}

#[test]
fn large_friction_in_the_valid_branch_runs_without_nan() {
    // mu = 200 s/m, gliding against the spin: stiff (thousands of steps a
    // second) but valid; any stop must be a typed one, never NaN.
    let y0 = [0.5, 0.0, 0.0, 155.0, -0.1, 0.0];
    let options = Options {
        t_end: 0.2,
        ..Options::default()
    };
    let outcome = run(paper_top(200.0), &y0, &options);
    assert!(
        matches!(
            outcome.stop,
            StopReason::Completed | StopReason::LiftOff { .. }
        ),
        "{}",
        outcome.stop
    );
    assert!(
        outcome
            .samples
            .iter()
            .all(|s| s.y.iter().all(|v| v.is_finite()))
    );
    assert!(outcome.monitors.jellett_drift.unwrap() < 1e-9);
    assert!(outcome.monitors.energy_increase_relative <= 1e-12);
}

#[test]
fn radau5_agrees_with_dop853_on_a_stiff_run() {
    let y0 = [0.5, 0.0, 0.0, 155.0, -0.1, 0.0];
    let top = paper_top(200.0);
    let short = Options {
        t_end: 0.05,
        dt: 0.01,
        ..Options::default()
    };
    // The reference: DOP853 converged (rtol 1e-13).
    let explicit = run(
        top,
        &y0,
        &Options {
            rtol: 1e-13,
            atol: 1e-15,
            ..short
        },
    );
    let implicit = run(
        top,
        &y0,
        &Options {
            method: Method::Radau5,
            // Radau5 turns rtol into 0.1 rtol^(2/3) (Hairer's convention):
            // 1e-13 asks it for about 2e-10.
            rtol: 1e-13,
            atol: 1e-15,
            ..short
        },
    );
    assert_eq!(explicit.stop, StopReason::Completed);
    assert_eq!(implicit.stop, StopReason::Completed, "{}", implicit.stop);
    assert_eq!(explicit.samples.len(), implicit.samples.len());
    // Radau5 uses a finite-difference Jacobian with the Euler form.
    assert!(implicit.stats.jacobian_evaluations > 0);
    // The scale of each coordinate over the run.
    let scale: Vec<f64> = (0..6)
        .map(|i| {
            explicit
                .samples
                .iter()
                .map(|s| s.y[i].abs())
                .fold(1e-3, f64::max)
        })
        .collect();
    // Within 1e-10 of the reference, half of what Radau5 is asked for
    // (9.4e-11 measured). At rtol 1e-12 (about 1e-9 asked) it is 1.1e-10:
    // Hairer's step control takes 717 steps there; the 1.4e-11 it gave with
    // stale LU factors came from 2,144 steps, most of them rejected.
    // (1e-5 whatever the tolerance before the fixes of the vendored solver.)
    let mut largest: f64 = 0.0;
    for (a, b) in explicit.samples.iter().zip(&implicit.samples) {
        for (i, scale) in scale.iter().enumerate() {
            let difference = (a.y[i] - b.y[i]).abs() / scale;
            largest = largest.max(difference);
            assert!(
                difference < 1e-10,
                "t = {}, coordinate {i}: {} vs {} ({difference:e})",
                a.t,
                a.y[i],
                b.y[i]
            );
        }
    }
    eprintln!("largest difference {largest:e}, {:?}", implicit.stats);
}

/// The Routh function D of a simulated inversion moves from D_0 (spinning
/// upright) to D_1 (spinning inverted), the ends the analysis predicts from the
/// run's Jellett integral: the run drawn in the paper's (D, lambda) picture.
#[test]
fn a_simulated_inversion_moves_d_from_d0_to_d1() {
    let top = paper_top(0.3);
    let form = VectorEquations::new(top);
    let routh = form
        .quantity_names()
        .iter()
        .position(|n| *n == "routh")
        .expect("the tippe top declares its Routh function");
    let outcome = simulate(
        &form,
        &top.euler_to_vector(&PAPER_START),
        &Options::default(),
    )
    .expect("valid inputs");
    let analysis = tt_model::analysis::TippeTopAnalysis::new(&top).unwrap();
    let lambda = outcome.first.jellett.unwrap();
    // lambda = L_0 R (1 - alpha) for the upright spinning top with the same lambda
    let ends = analysis
        .inversion(lambda / (top.R * (1.0 - top.alpha)))
        .unwrap();
    let d_start = outcome.first.quantities[routh];
    let d_end = outcome.last.quantities[routh];
    // theta(0) = 0.1: D(0) is D_0 up to O(theta^2)
    assert!(
        ((d_start - ends.d0) / ends.d0).abs() < 2e-2,
        "{d_start} vs {}",
        ends.d0
    );
    // theta(12 s) = pi - 1.5e-3: D is D_1 up to O((pi - theta)^2)
    assert!(
        ((d_end - ends.d1) / ends.d1).abs() < 1e-4,
        "{d_end} vs {}",
        ends.d1
    );
    assert!(d_start > 0.0 && d_end < 0.0);
}
