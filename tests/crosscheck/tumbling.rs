//! The tumbling solutions (om_phi_equs) are equilibria of the generated tippe
//! top with g_n = m g.

use crate::support;

use support::*;
use tt_model::{EulerState, TippeTop};

#[test]
fn tumbling_solutions_are_equilibria_with_weight_as_normal_force() {
    let mut r = rng(0x7B);
    let mut checked = 0;
    for case in 0..CASES {
        let mut body: TippeTop = random_tippe_top(&mut r);
        // 1 - alpha < gamma < 1 + alpha: tumbling exists at every inclination
        let gamma = r.random_range((1.0 - body.alpha)..(1.0 + body.alpha));
        body.I1 = gamma * body.I3;
        let theta = r.random_range(0.05..(std::f64::consts::PI - 0.05));
        let Some((phi_dot, omega3)) = tt_paper::tippe_top::tumbling(&paper_tt(&body), theta) else {
            panic!(
                "case {case}: no tumbling solution at theta = {theta} although gamma = {gamma} is inside the interval"
            );
        };
        let state = EulerState {
            theta,
            phi_dot,
            omega3,
            ..Default::default()
        };
        let rates = body.rates(&state);
        // the size of the terms in the angular equations
        let scale = phi_dot * phi_dot + (phi_dot * omega3).abs();
        for (name, v, s) in [
            ("theta_ddot", rates.theta_ddot, scale),
            ("phi_ddot", rates.phi_ddot, scale),
            ("omega3_dot", rates.omega3_dot, scale),
            ("nu_x_dot", rates.nu_x_dot, scale * body.R),
            ("nu_y_dot", rates.nu_y_dot, scale * body.R),
        ] {
            assert!(
                v.abs() <= 1e-12 * s,
                "case {case}: {name} = {v:e} at a tumbling state (scale {s:e})"
            );
        }
        assert!(
            relative_difference(rates.g_n, body.m * body.g, 0.0) <= 1e-12,
            "case {case}: g_n = {}",
            rates.g_n
        );
        checked += 1;
    }
    assert_eq!(checked, CASES);
}

use rand::Rng;
