//! The rolling tippe top (friction = rolling: v_A = 0) against the paper's
//! (EOM_rTT_Euler_1)-(EOM_rTT_Euler_3), and its three integrals E, lambda and
//! D along the generated flow and along integrated trajectories.

#![allow(non_snake_case)]

mod support;

use support::*;
use tt_model::{ContactBody, RollingState, RollingTippeTop};

fn rolling(t: &tt_model::TippeTop) -> RollingTippeTop {
    RollingTippeTop {
        m: t.m,
        g: t.g,
        R: t.R,
        alpha: t.alpha,
        I1: t.I1,
        I3: t.I3,
    }
}

fn paper(b: &RollingTippeTop) -> tt_paper::rolling_tippe_top::Params {
    tt_paper::rolling_tippe_top::Params {
        m: b.m,
        g: b.g,
        R: b.R,
        alpha: b.alpha,
        I1: b.I1,
        I3: b.I3,
    }
}

fn euler(s: &RollingState) -> tt_paper::EulerState {
    tt_paper::EulerState {
        theta: s.theta,
        theta_dot: s.theta_dot,
        phi_dot: s.phi_dot,
        omega3: s.omega3,
        nu_x: 0.0,
        nu_y: 0.0,
    }
}

fn random_rolling_state(r: &mut rand::rngs::StdRng) -> RollingState {
    let s = random_state(r);
    RollingState {
        theta: s.theta,
        theta_dot: s.theta_dot,
        phi_dot: s.phi_dot,
        omega3: s.omega3,
    }
}

#[test]
fn rolling_tippe_top_equals_eom_rtt_euler_1_to_3() {
    let mut r = rng(0x2077);
    for case in 0..CASES {
        let body = rolling(&random_tippe_top(&mut r));
        let s = random_rolling_state(&mut r);
        let got = body.rates(&s);
        let (theta_ddot, phi_ddot, omega3_dot) =
            tt_paper::rolling_tippe_top::rates(&paper(&body), &euler(&s));
        // theta'' may nearly cancel: measure it against its gravitational and gyroscopic terms
        let scale =
            body.m * body.g * body.R / body.I1 + s.phi_dot.powi(2) + (s.phi_dot * s.omega3).abs();
        for (name, a, b, sc) in [
            ("theta_ddot", got.theta_ddot, theta_ddot, scale),
            ("phi_ddot", got.phi_ddot, phi_ddot, 0.0),
            ("omega3_dot", got.omega3_dot, omega3_dot, 0.0),
        ] {
            let d = relative_difference(a, b, sc);
            assert!(
                d <= 1e-10,
                "case {case}: {name} generated {a}, paper {b} ({d:e})"
            );
        }
    }
}

/// One classical Runge-Kutta step.
fn rk4(b: &RollingTippeTop, y: &mut [f64; 4], h: f64) {
    let f = |y: &[f64; 4]| {
        let mut d = [0.0; 4];
        b.rhs(y, &mut d);
        d
    };
    let k1 = f(y);
    let k2 = f(&std::array::from_fn(|i| y[i] + 0.5 * h * k1[i]));
    let k3 = f(&std::array::from_fn(|i| y[i] + 0.5 * h * k2[i]));
    let k4 = f(&std::array::from_fn(|i| y[i] + h * k3[i]));
    for i in 0..4 {
        y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

#[test]
fn rolling_conserves_energy_jellett_and_routh_along_trajectories() {
    let mut r = rng(0x2078);
    for case in 0..10 {
        let body = rolling(&random_tippe_top(&mut r));
        let mut s = random_rolling_state(&mut r);
        s.theta = r.random_range(0.5..2.6);
        s.theta_dot = r.random_range(-1.0..1.0);
        let mut y = s.to_array();
        let p = paper(&body);
        let start = (
            body.energy(&s),
            body.jellett(&s),
            tt_paper::rolling_tippe_top::routh(&p, &euler(&s)),
        );
        let h = 1e-5;
        for _ in 0..20_000 {
            rk4(&body, &mut y, h);
        }
        let end_state = RollingState::from_slice(&y);
        let end = (
            body.energy(&end_state),
            body.jellett(&end_state),
            tt_paper::rolling_tippe_top::routh(&p, &euler(&end_state)),
        );
        for (name, a, b) in [
            ("energy", start.0, end.0),
            ("jellett", start.1, end.1),
            ("routh", start.2, end.2),
        ] {
            let drift = (a - b).abs() / a.abs();
            assert!(
                drift < 1e-9,
                "case {case}: {name} drifts by {drift:e} over 0.2 s ({a} -> {b})"
            );
        }
    }
}

#[test]
fn the_engine_proves_the_rolling_energy_conserved() {
    use tt_symbolic::{Derivation, Description};
    let d = Derivation::new(
        Description::parse(RollingTippeTop::description())
            .expect("parses")
            .check()
            .expect("checks"),
    )
    .expect("derives");
    assert!(
        d.rate_along_flow(&d.energy).expect("rate").is_zero(),
        "dE/dt is not identically zero"
    );
    assert!(d.jellett.is_some(), "lambda is conserved when rolling");
}

use rand::Rng;
