//! A user's own body in a few lines, with no hand-written equations: a tippe
//! top with viscous plus regularised Coulomb friction, a frictionless one, and
//! one whose inertia is written as an expression.

#![allow(non_snake_case)]

use crate::support;

use support::*;
use tt_model::{ContactBody, EulerState, TippeTop};

/// A tippe top with Coulomb friction added to the viscous one.
#[derive(ContactBody, Debug, Clone, Copy)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu) + coulomb(mu_c, smooth = eps),
)]
struct CoulombTop {
    m: f64,
    g: f64,
    R: f64,
    alpha: f64,
    I1: f64,
    I3: f64,
    mu: f64,
    mu_c: f64,
    eps: f64,
}

/// The tippe top on a frictionless plane.
#[derive(ContactBody, Debug, Clone, Copy)]
#[body(contact = R * (alpha * e3 - ez), inertia = axisymmetric(I1, I3), friction = none)]
struct SmoothTop {
    m: f64,
    g: f64,
    R: f64,
    alpha: f64,
    I1: f64,
    I3: f64,
}

/// The paper's tippe top, its inertia given by the mass and radius.
#[derive(ContactBody, Debug, Clone, Copy)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(235.0 / 625.0 * m * R.powi(2), 2.0 / 5.0 * m * R.powi(2)),
    friction = viscous(mu),
)]
struct PaperTop {
    m: f64,
    g: f64,
    R: f64,
    alpha: f64,
    mu: f64,
}

fn coulomb(t: &TippeTop, mu_c: f64, eps: f64) -> CoulombTop {
    CoulombTop {
        m: t.m,
        g: t.g,
        R: t.R,
        alpha: t.alpha,
        I1: t.I1,
        I3: t.I3,
        mu: t.mu,
        mu_c,
        eps,
    }
}

/// Whether two bodies' rates agree to `tol` relative to each rate's size or
/// its physical scale, whichever is larger: g/R for the angular
/// accelerations, g for those of the centre of mass, m g for g_n. A rate
/// that cancels to near 0 keeps the rounding of its terms, which are of that
/// scale, and bodies derived from different descriptions round differently.
fn close(a: &tt_model::EulerRates, b: &tt_model::EulerRates, top: &TippeTop, tol: f64) -> bool {
    let scales = [
        top.g / top.R,
        top.g / top.R,
        top.g / top.R,
        top.g,
        top.g,
        top.m * top.g,
    ];
    euler_rates(a)
        .into_iter()
        .zip(euler_rates(b))
        .zip(scales)
        .all(|(((_, x), (_, y)), scale)| relative_difference(x, y, scale) <= tol)
}

#[test]
fn without_coulomb_friction_it_is_the_tippe_top() {
    let mut r = rng(0xC0);
    for _ in 0..CASES {
        let t = random_tippe_top(&mut r);
        let s = random_state(&mut r);
        assert!(close(
            &coulomb(&t, 0.0, 1e-3).rates(&s),
            &t.rates(&s),
            &t,
            1e-13
        ));
    }
}

#[test]
fn coulomb_friction_dissipates_as_its_law_says() {
    let mut r = rng(0xC1);
    for case in 0..CASES {
        let t = random_tippe_top(&mut r);
        let body = coulomb(&t, r.random_range(0.0..0.5), 1e-3);
        let s = random_state(&mut r);
        let (rate, scale) = rate_along(&body, &s.to_array(), |y| body.total_energy(y));
        let v2 = s.nu_x * s.nu_x + s.nu_y * s.nu_y;
        let k = body.mu + body.mu_c / (v2 + body.eps * body.eps).sqrt();
        let expected = -k * body.g_n(&s) * v2;
        assert!(
            (rate - expected).abs() <= 1e-9 * scale,
            "case {case}: {rate:e} vs {expected:e}"
        );
        // Coulomb friction keeps the Jellett integral, as any force at the contact point does
        let (dj, js) = rate_along(&body, &s.to_array(), |y| {
            body.jellett(&EulerState::from_slice(y))
        });
        assert!(dj.abs() <= 1e-9 * js, "case {case}: d lambda/dt = {dj:e}");
    }
}

#[test]
fn coulomb_friction_has_the_same_vector_form() {
    use tt_model::VectorForm;
    let mut r = rng(0xC4);
    for case in 0..CASES {
        let t = random_tippe_top(&mut r);
        let body = coulomb(&t, r.random_range(0.0..0.5), 1e-3);
        let s = random_state(&mut r);
        let v = body.to_vector_state(&s);
        for (name, a, b) in [
            ("g_n", body.vector_g_n(&v), body.g_n(&s)),
            ("energy", body.vector_energy(&v), body.energy(&s)),
        ] {
            assert!(
                relative_difference(a, b, 0.0) < 1e-11,
                "case {case}: {name}: vector {a}, Euler {b}"
            );
        }
        // the vector rates carried back by the map's derivative equal the Euler rates:
        // here through omega3' = (L . e3)' / I3 = (L' . e3 + L . e3') / I3
        let rv = body.vector_rates(&v);
        let l_dot_e3 = rv.L_x_dot * v.e3_x
            + rv.L_y_dot * v.e3_y
            + rv.L_z_dot * v.e3_z
            + v.L_x * rv.e3_x_dot
            + v.L_y * rv.e3_y_dot
            + v.L_z * rv.e3_z_dot;
        let omega3_dot = l_dot_e3 / body.I3;
        let scale = body.R * body.mu_c.max(body.mu) * body.m * body.g / body.I3;
        assert!(
            relative_difference(omega3_dot, body.rates(&s).omega3_dot, scale) < 1e-9,
            "case {case}: omega3' {omega3_dot} vs {}",
            body.rates(&s).omega3_dot
        );
        assert_eq!(
            VectorForm::vector_total_energy(&body, &v.to_array()),
            body.vector_energy(&v)
        );
    }
}

#[test]
fn without_friction_energy_is_conserved() {
    let mut r = rng(0xC2);
    for case in 0..CASES {
        let t = random_tippe_top(&mut r);
        let body = SmoothTop {
            m: t.m,
            g: t.g,
            R: t.R,
            alpha: t.alpha,
            I1: t.I1,
            I3: t.I3,
        };
        let s = random_state(&mut r);
        let (rate, scale) = rate_along(&body, &s.to_array(), |y| body.total_energy(y));
        assert!(rate.abs() <= 1e-9 * scale, "case {case}: dE/dt = {rate:e}");
        // and it is the tippe top with mu = 0
        let mut viscous = t;
        viscous.mu = 0.0;
        assert!(close(&body.rates(&s), &viscous.rates(&s), &t, 1e-13));
    }
}

#[test]
fn inertia_written_as_an_expression_is_the_same_body() {
    let mut r = rng(0xC3);
    for _ in 0..CASES {
        let t = random_tippe_top(&mut r);
        let paper = PaperTop {
            m: t.m,
            g: t.g,
            R: t.R,
            alpha: t.alpha,
            mu: t.mu,
        };
        let explicit = TippeTop {
            I1: 235.0 / 625.0 * t.m * t.R * t.R,
            I3: 2.0 / 5.0 * t.m * t.R * t.R,
            ..t
        };
        let s = random_state(&mut r);
        let (a, b) = (paper.rates(&s), explicit.rates(&s));
        // the two forms round differently; a rate that nearly cancels (theta''
        // near a tumbling balance) is compared at the size of its equation's terms
        let angular = t.m * t.g * t.R / explicit.I1
            + s.phi_dot * s.phi_dot
            + s.theta_dot * s.theta_dot
            + (explicit.I3 / explicit.I1 * s.omega3 * s.phi_dot).abs();
        let scales = [
            angular,
            angular,
            angular,
            angular * t.R,
            angular * t.R,
            t.m * t.g,
        ];
        for (((name, x), (_, y)), scale) in
            euler_rates(&a).into_iter().zip(euler_rates(&b)).zip(scales)
        {
            let d = relative_difference(x, y, scale);
            assert!(d <= 1e-12, "{name}: {x} vs {y} ({d:e})");
        }
        assert_eq!(PaperTop::PARAMETERS, &["m", "g", "R", "alpha", "mu"]);
    }
}

use rand::Rng;
