//! The eccentric cylinder as the reduction phi_dot = omega3 = nu_y = 0 of the
//! tippe top, and the paper's exponential solution of the alpha = 0 cylinder.

use crate::support;

use support::*;
use tt_model::{ContactBody, EulerState, PlanarState, TippeTop};

#[test]
fn the_tippe_top_reduces_to_the_cylinder_and_stays_reduced() {
    let mut r = rng(0xCC);
    for case in 0..CASES {
        let cyl = random_cylinder(&mut r);
        let planar = random_planar_state(&mut r);
        // any I3: it does not enter when omega3 = 0
        let top = TippeTop {
            m: cyl.m,
            g: cyl.g,
            R: cyl.R,
            alpha: cyl.alpha,
            I1: cyl.I,
            I3: cyl.I * r.random_range(0.5..2.0),
            mu: cyl.mu,
        };
        let state = EulerState {
            theta: planar.theta,
            theta_dot: planar.theta_dot,
            nu_x: planar.nu_x,
            ..Default::default()
        };
        // away from sin(theta) = 0, where the tippe top's phi'' is 0/0
        if state.theta.sin().abs() < 1e-3 {
            continue;
        }
        let t = top.rates(&state);
        let c = cyl.rates(&planar);
        for (name, a, b) in [
            ("theta_ddot", t.theta_ddot, c.theta_ddot),
            ("nu_x_dot", t.nu_x_dot, c.nu_x_dot),
            ("g_n", t.g_n, c.g_n),
        ] {
            let d = relative_difference(a, b, 0.0);
            assert!(
                d <= 1e-12,
                "case {case}: {name}: tippe top {a}, cylinder {b} ({d:e})"
            );
        }
        // the reduced set is invariant: the dropped rates vanish there
        assert_eq!(
            [t.phi_ddot, t.omega3_dot, t.nu_y_dot],
            [0.0, 0.0, 0.0],
            "case {case}"
        );
        let de = relative_difference(top.energy(&state), cyl.energy(&planar), 0.0);
        assert!(de <= 1e-12, "case {case}: energies differ by {de:e}");
    }
}

use rand::Rng;

/// One classical Runge-Kutta step of the generated right-hand side.
fn rk4_step<B: ContactBody>(b: &B, y: &mut [f64; 3], h: f64) {
    let mut k = [[0.0; 3]; 4];
    let mut tmp = *y;
    b.rhs(&tmp, &mut k[0]);
    for i in 0..3 {
        tmp[i] = y[i] + 0.5 * h * k[0][i];
    }
    b.rhs(&tmp, &mut k[1]);
    for i in 0..3 {
        tmp[i] = y[i] + 0.5 * h * k[1][i];
    }
    b.rhs(&tmp, &mut k[2]);
    for i in 0..3 {
        tmp[i] = y[i] + h * k[2][i];
    }
    b.rhs(&tmp, &mut k[3]);
    for i in 0..3 {
        y[i] += h / 6.0 * (k[0][i] + 2.0 * k[1][i] + 2.0 * k[2][i] + k[3][i]);
    }
}

#[test]
fn the_centred_cylinder_follows_the_exponential_solution() {
    let mut r = rng(0xE4B);
    for case in 0..20 {
        let mut cyl = random_cylinder(&mut r);
        cyl.alpha = 0.0;
        let start = random_planar_state(&mut r);
        let mut y = start.to_array();
        let (steps, h) = (20_000, 5e-6);
        for _ in 0..steps {
            rk4_step(&cyl, &mut y, h);
        }
        let t = steps as f64 * h;
        let (nu_x, theta_dot) = tt_paper::eccentric_cylinder::exponential_solution(
            &paper_cylinder(&cyl),
            start.nu_x,
            start.theta_dot,
            t,
        );
        let end = PlanarState::from_slice(&y);
        let scale = start.nu_x.abs() * 1e-3;
        assert!(
            relative_difference(end.nu_x, nu_x, scale) < 1e-9,
            "case {case}: nu_x {} vs {nu_x}",
            end.nu_x
        );
        assert!(
            relative_difference(end.theta_dot, theta_dot, 0.0) < 1e-9,
            "case {case}: theta_dot {} vs {theta_dot}",
            end.theta_dot
        );
        // g_n = m g when the centre of mass is on the axis
        assert!(relative_difference(cyl.g_n(&end), cyl.m * cyl.g, 0.0) < 1e-14);
    }
}
