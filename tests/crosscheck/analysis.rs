//! The analysis of section 1.3 and 2 of the paper (tt_model::analysis) at
//! seeded random tippe tops and states: the main equation (METT), the recovery
//! of omega3 and phi_dot from (lambda, D), the stability threshold, the
//! tumbling solutions and the ends of an inversion.

use crate::support;

use std::f64::consts::PI;

use rand::Rng;
use support::*;
use tt_model::analysis::TippeTopAnalysis;
use tt_model::{EulerState, TippeTop};

fn analysis(top: &TippeTop) -> TippeTopAnalysis {
    TippeTopAnalysis::new(top).expect("a random tippe top is a valid one")
}

fn cross(u: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

fn dot(u: [f64; 3], v: [f64; 3]) -> f64 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// E~ = 1/2 m |omega x a|^2 + 1/2 omega . L + m g s . ez, written out in the
/// frame (e1, e2, e3) as the paper defines it: omega = -phi_dot sin th e1 +
/// theta_dot e2 + omega3 e3, L = I1 (omega1 e1 + omega2 e2) + I3 omega3 e3,
/// ez = -sin th e1 + cos th e3, a = R (alpha e3 - ez), and s . ez = -a . ez
/// (the contact point on the plane z = 0).
fn rolling_energy(top: &TippeTop, s: &EulerState) -> f64 {
    let (sin, cos) = s.theta.sin_cos();
    let omega = [-s.phi_dot * sin, s.theta_dot, s.omega3];
    let l = [top.I1 * omega[0], top.I1 * omega[1], top.I3 * omega[2]];
    let ez = [-sin, 0.0, cos];
    let e3 = [0.0, 0.0, 1.0];
    let a = [
        top.R * (top.alpha * e3[0] - ez[0]),
        top.R * (top.alpha * e3[1] - ez[1]),
        top.R * (top.alpha * e3[2] - ez[2]),
    ];
    let height = -dot(a, ez);
    let wxa = cross(omega, a);
    0.5 * top.m * dot(wxa, wxa) + 0.5 * dot(omega, l) + top.m * top.g * height
}

#[test]
fn main_equation_holds_at_random_states() {
    let mut r = rng(0xA1);
    for case in 0..CASES {
        let top = random_tippe_top(&mut r);
        let state = random_state(&mut r);
        let an = analysis(&top);
        let z = state.theta.cos();
        let lambda = an.jellett(&state);
        let d = an.routh(&state);
        let mett = an.g(z).unwrap() * state.theta_dot.powi(2) + an.potential(z, d, lambda).unwrap();
        let e = rolling_energy(&top, &state);
        assert!(
            relative_difference(e, mett, 0.0) <= 1e-11,
            "case {case}: E~ = {e:e}, g theta_dot^2 + V = {mett:e} ({top:?}, {state:?})"
        );
        // the library's own E~ agrees with the test's
        assert!(relative_difference(an.rolling_energy(&state), e, 0.0) <= 1e-12);
        // lambda is -L . a
        let (sin, cos) = state.theta.sin_cos();
        let l = [
            -top.I1 * state.phi_dot * sin,
            top.I1 * state.theta_dot,
            top.I3 * state.omega3,
        ];
        let a = [top.R * sin, 0.0, top.R * (top.alpha - cos)];
        let scale = top.R * (top.I1 * state.phi_dot.abs() + top.I3 * state.omega3.abs());
        assert!(relative_difference(lambda, -dot(l, a), scale) <= 1e-12);
    }
}

#[test]
fn omega3_and_phi_dot_are_recovered_from_lambda_and_d() {
    let mut r = rng(0xA2);
    for case in 0..CASES {
        let top = random_tippe_top(&mut r);
        let state = random_state(&mut r);
        let an = analysis(&top);
        let (lambda, d) = (an.jellett(&state), an.routh(&state));
        let omega3 = an.omega3(state.theta, d).unwrap();
        let phi_dot = an.phi_dot(state.theta, lambda, d).unwrap();
        // phi_dot is recovered from a difference of lambda and the omega3 term
        let scale = state.phi_dot.abs() + state.omega3.abs();
        assert!(
            relative_difference(omega3, state.omega3, 0.0) <= 1e-12,
            "case {case}: omega3 {omega3} vs {}",
            state.omega3
        );
        assert!(
            relative_difference(phi_dot, state.phi_dot, scale) <= 1e-11,
            "case {case}: phi_dot {phi_dot} vs {}",
            state.phi_dot
        );
    }
}

/// The indices of the interior local minima of `values`.
fn interior_minima(values: &[f64]) -> Vec<usize> {
    (1..values.len() - 1)
        .filter(|&k| values[k] <= values[k - 1] && values[k] <= values[k + 1])
        .collect()
}

/// A random tippe top with `1 - alpha < gamma < 1 + alpha` whose upright
/// position is unstable at the threshold: where `gamma` comes close to
/// `1 - alpha`, the upright spinning top is stable up to a `|lambda|` above the
/// threshold and "just below the threshold, the minimum is inside" does not
/// hold (the minimum is at theta = 0); the paper's statement concerns tops
/// that invert. `E_lambda'` at `z = cos theta = 1` is
/// `lambda^2 (gamma - 1 + alpha) / (R^2 I3 (1 - alpha)^4) - m g R alpha`.
fn random_inverting_top(r: &mut rand::rngs::StdRng) -> TippeTop {
    loop {
        let mut top = random_tippe_top(r);
        let gamma = r.random_range((1.0 - top.alpha)..(1.0 + top.alpha));
        top.I1 = gamma * top.I3;
        let threshold = analysis(&top).lambda_threshold().unwrap();
        let l = 0.99 * threshold;
        let slope_at_upright = l * l * (gamma - 1.0 + top.alpha)
            / (top.R * top.R * top.I3 * (1.0 - top.alpha).powi(4))
            - top.m * top.g * top.R * top.alpha;
        if slope_at_upright > 0.0 {
            return top;
        }
    }
}

#[test]
fn above_the_threshold_only_the_inverted_position_is_stable() {
    let mut r = rng(0xA3);
    let grid: Vec<f64> = (0..=4000).map(|k| PI * k as f64 / 4000.0).collect();
    for case in 0..200 {
        let top = random_inverting_top(&mut r);
        let an = analysis(&top);
        let threshold = an.lambda_threshold().unwrap();
        for sign in [1.0, -1.0] {
            // just above: the minimum at theta = pi, no well inside
            let lambda = sign * 1.01 * threshold;
            let min = an.e_lambda_minimum(lambda).unwrap();
            // E_lambda is flat to second order at pi: its minimiser is only
            // determined to about sqrt(eps) (relative), its value to rounding
            let at_pi = an.e_lambda(PI, lambda).unwrap();
            assert!(
                (min.theta - PI).abs() < 1e-5 && at_pi - min.value <= 1e-14 * at_pi,
                "case {case}: above the threshold the minimum is at theta = {}",
                min.theta
            );
            let values: Vec<f64> = grid
                .iter()
                .map(|&t| an.e_lambda(t, lambda).unwrap())
                .collect();
            assert_eq!(
                interior_minima(&values),
                Vec::<usize>::new(),
                "case {case}: a well inside (0, pi) above the threshold ({top:?})"
            );
            assert!(values.iter().all(|&v| v >= min.value));
            // just below: the minimum is inside, and theta = pi is not a minimum
            let lambda = sign * 0.99 * threshold;
            let min = an.e_lambda_minimum(lambda).unwrap();
            assert!(
                min.theta > 1e-6 && min.theta < PI - 1e-6,
                "case {case}: below the threshold the minimum is at theta = {} ({top:?})",
                min.theta
            );
            assert!(min.value < an.e_lambda(PI, lambda).unwrap());
            let values: Vec<f64> = grid
                .iter()
                .map(|&t| an.e_lambda(t, lambda).unwrap())
                .collect();
            assert!(!interior_minima(&values).is_empty(), "case {case}");
        }
    }
}

#[test]
fn no_threshold_without_room() {
    let mut top = TippeTopAnalysis::paper_top();
    for gamma in [1.3, 1.31, 2.0] {
        top.I1 = gamma * top.I3;
        assert!(analysis(&top).lambda_threshold().is_err(), "gamma {gamma}");
    }
}

/// Inclinations covering (0, pi), their ends included closely.
fn inclinations() -> Vec<f64> {
    let mut thetas: Vec<f64> = (1..2000).map(|k| PI * k as f64 / 2000.0).collect();
    thetas.extend([1e-7, 1e-4, PI - 1e-4, PI - 1e-7]);
    thetas
}

#[test]
fn tumbling_exists_at_every_inclination_exactly_inside_the_gamma_interval() {
    let mut r = rng(0xA4);
    let thetas = inclinations();
    for case in 0..50 {
        let top = random_tippe_top(&mut r);
        let alpha = top.alpha;
        // both sides of both ends of 1 - alpha < gamma < 1 + alpha
        let gammas = [
            0.5 * (1.0 - alpha),
            1.0 - alpha - 0.05,
            1.0 - alpha - 1e-3,
            1.0 - alpha + 1e-3,
            1.0 - alpha + 0.05,
            1.0,
            1.0 + alpha - 0.05,
            1.0 + alpha - 1e-3,
            1.0 + alpha + 1e-3,
            1.0 + alpha + 0.05,
            2.0 * (1.0 + alpha),
        ];
        for gamma in gammas {
            let mut top = top;
            top.I1 = gamma * top.I3;
            let an = analysis(&top);
            let inside = 1.0 - alpha < gamma && gamma < 1.0 + alpha;
            assert_eq!(an.tumbling_at_every_inclination(), inside);
            let missing: Vec<f64> = thetas
                .iter()
                .copied()
                .filter(|&t| an.tumbling(t).is_none())
                .collect();
            assert_eq!(
                missing.is_empty(),
                inside,
                "case {case}: gamma = {gamma}, alpha = {alpha}: no tumbling at {} inclinations",
                missing.len()
            );
            // where they exist they solve (om_phi_rel)
            for &theta in &thetas {
                let Some(s) = an.tumbling(theta) else {
                    continue;
                };
                let c = theta.cos();
                let scale = s.phi_dot * s.phi_dot;
                assert!((s.omega3 + s.phi_dot * (alpha - c)).abs() <= 1e-12 * s.phi_dot);
                let lhs = top.I3 * s.phi_dot * s.omega3 - top.I1 * s.phi_dot * s.phi_dot * c;
                assert!(
                    relative_difference(lhs, -top.m * top.R * alpha * top.g, top.I3 * scale)
                        <= 1e-12
                );
                let back = s.reversed();
                assert_eq!((back.phi_dot, back.omega3), (-s.phi_dot, -s.omega3));
            }
        }
    }
}

#[test]
fn inversion_ends_are_the_spinning_states() {
    let mut r = rng(0xA5);
    for case in 0..CASES {
        let top = random_tippe_top(&mut r);
        let an = analysis(&top);
        let l0 = top.I3 * r.random_range(-200.0..200.0);
        let ends = an.inversion(l0).unwrap();
        let upright = EulerState {
            theta: 0.0,
            omega3: l0 / top.I3,
            ..Default::default()
        };
        // inverted, the spin about e3 = -ez is reversed: L . ez = L_1 as before
        let inverted = EulerState {
            theta: PI,
            omega3: -ends.l1 / top.I3,
            ..Default::default()
        };
        let scale = l0.abs();
        for (name, got, expected) in [
            ("D_0", ends.d0, an.routh(&upright)),
            ("D_1", ends.d1, an.routh(&inverted)),
            ("lambda upright", ends.lambda, an.jellett(&upright)),
            ("lambda inverted", ends.lambda, an.jellett(&inverted)),
            ("L_1", ends.l1, l0 * (1.0 - top.alpha) / (1.0 + top.alpha)),
        ] {
            let s = if name.starts_with("lambda") {
                scale * top.R
            } else {
                scale
            };
            assert!(
                relative_difference(got, expected, s) <= 1e-12,
                "case {case}: {name} = {got:e}, the spinning state has {expected:e}"
            );
        }
        // the ends lie on the spinning lines of the minimal surface
        let lines = an.spinning_lines(ends.lambda).unwrap();
        assert!(relative_difference(lines.upright, ends.d0, scale) <= 1e-12);
        assert!(relative_difference(lines.inverted, ends.d1, scale) <= 1e-12);
        let back = an.inversion_at_jellett(ends.lambda).unwrap();
        assert!(relative_difference(back.l0, l0, scale) <= 1e-12);
    }
}

#[test]
fn the_minimum_of_v_moves_from_theta_zero_to_pi_between_d0_and_d1() {
    // Fig. 4: lambda = 10 lambda_thres at the paper's top
    let an = analysis(&TippeTopAnalysis::paper_top());
    let lambda = 10.0 * an.lambda_threshold().unwrap();
    let ends = an.inversion_at_jellett(lambda).unwrap();
    let mut previous = -1.0;
    for k in 0..=40 {
        let d = ends.d0 + (ends.d1 - ends.d0) * k as f64 / 40.0;
        let f = an.minimal_surface(d, lambda).unwrap();
        assert!(f.theta >= previous - 1e-9, "k {k}: theta {}", f.theta);
        previous = f.theta;
        // F is the minimum: no sampled V is below it
        for j in 1..200 {
            let z = -1.0 + 2.0 * j as f64 / 200.0;
            assert!(an.potential(z, d, lambda).unwrap() >= f.value * (1.0 - 1e-12));
        }
    }
    assert!(an.minimal_surface(ends.d0, lambda).unwrap().theta < 1e-4);
    assert!(an.minimal_surface(ends.d1, lambda).unwrap().theta > PI - 1e-4);
}

#[test]
fn invalid_input_gives_none_or_an_error() {
    let mut bad = TippeTopAnalysis::paper_top();
    bad.R = -1.0;
    assert!(TippeTopAnalysis::new(&bad).is_err());
    bad = TippeTopAnalysis::paper_top();
    bad.I3 = f64::NAN;
    assert!(TippeTopAnalysis::new(&bad).is_err());
    let an = analysis(&TippeTopAnalysis::paper_top());
    assert_eq!(an.d(f64::NAN), None);
    assert_eq!(an.g(-1.5), None);
    assert_eq!(an.potential(-1.0, 1e-4, 1e-6), None);
    assert_eq!(an.potential(0.0, f64::INFINITY, 1e-6), None);
    assert_eq!(an.omega3(f64::NAN, 1.0), None);
    assert_eq!(an.phi_dot(PI, 1e-6, 1e-4), None);
    assert_eq!(an.tumbling(f64::INFINITY), None);
    assert_eq!(an.e_lambda_minimum(f64::NAN), None);
    assert_eq!(an.minimal_surface(f64::NAN, 1.0), None);
    assert_eq!(an.spinning_lines(f64::INFINITY), None);
    assert_eq!(an.inversion(f64::NAN), None);
}
