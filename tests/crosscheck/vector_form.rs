//! The vector form (L, e3, r') generated from the same description describes
//! the same flow as the Euler-angle form.

#![allow(non_snake_case)]

use crate::support;

use support::*;
use tt_model::{ContactBody, EulerState, PreparedBody, TippeTop, VectorForm, VectorState};

fn euler_array(s: &EulerState) -> [f64; 6] {
    s.to_array()
}

#[test]
fn the_maps_between_the_forms_are_inverse() {
    let mut r = rng(0x5EC);
    for case in 0..CASES {
        let body = random_tippe_top(&mut r);
        let s = random_state(&mut r);
        let v = body.to_vector_state(&s);
        assert!((v.axis_norm() - 1.0).abs() < 1e-15);
        let back = body.to_euler_state(&v);
        // the gliding velocities come from r' + omega x a: compare them at the
        // size of omega x a, which they are a difference of
        let spin = (s.omega3.abs() + s.phi_dot.abs() + s.theta_dot.abs()) * body.R;
        for (i, (a, b)) in euler_array(&back).iter().zip(euler_array(&s)).enumerate() {
            let scale = if i >= 4 { spin } else { 1e-9 };
            assert!(
                relative_difference(*a, b, scale) < 1e-12,
                "case {case}: coordinate {i}: {a} vs {b}"
            );
        }
    }
}

#[test]
fn normal_force_energy_and_jellett_agree_between_the_forms() {
    let mut r = rng(0x5ED);
    for case in 0..CASES {
        let body = random_tippe_top(&mut r);
        let s = random_state(&mut r);
        let v = body.to_vector_state(&s);
        for (name, a, b) in [
            ("g_n", body.vector_g_n(&v), body.g_n(&s)),
            ("energy", body.vector_energy(&v), body.energy(&s)),
            ("jellett", body.vector_jellett(&v), body.jellett(&s)),
        ] {
            let scale = if name == "jellett" {
                body.R * body.I3 * (s.omega3.abs() + s.phi_dot.abs())
            } else {
                0.0
            };
            assert!(
                relative_difference(a, b, scale) < 1e-11,
                "case {case}: {name}: vector {a}, Euler {b}"
            );
        }
        assert!(body.vector_rates(&v).g_n == body.vector_g_n(&v));
    }
}

/// The paper's vector formula for g_n (the one with L^2, L_z, L_3 and mu v_A . e3).
fn paper_vector_g_n(b: &TippeTop, v: &VectorState) -> f64 {
    let l2 = v.L_x * v.L_x + v.L_y * v.L_y + v.L_z * v.L_z;
    let l3 = v.L_x * v.e3_x + v.L_y * v.e3_y + v.L_z * v.e3_z;
    let e3z = v.e3_z;
    // v_A = r' + omega x a, with omega = L/I1 + (1/I3 - 1/I1) L3 e3 and a = R (alpha e3 - ez)
    let k = 1.0 / b.I3 - 1.0 / b.I1;
    let w = [
        v.L_x / b.I1 + k * l3 * v.e3_x,
        v.L_y / b.I1 + k * l3 * v.e3_y,
        v.L_z / b.I1 + k * l3 * v.e3_z,
    ];
    let a = [
        b.R * b.alpha * v.e3_x,
        b.R * b.alpha * v.e3_y,
        b.R * b.alpha * v.e3_z - b.R,
    ];
    let wxa = [w[1] * a[2] - w[2] * a[1], w[2] * a[0] - w[0] * a[2]];
    let va_e3 = (v.r_dot_x + wxa[0]) * v.e3_x + (v.r_dot_y + wxa[1]) * v.e3_y;
    let (m, g, r, alpha, i1, mu) = (b.m, b.g, b.R, b.alpha, b.I1, b.mu);
    (m * g * i1 * i1 + m * r * alpha * (e3z * l2 - v.L_z * l3))
        / (i1 * i1
            + m * i1 * r * r * alpha * alpha * (1.0 - e3z * e3z)
            + m * i1 * r * r * alpha * (alpha * e3z - 1.0) * mu * va_e3)
}

#[test]
fn vector_g_n_is_the_papers_vector_formula() {
    let mut r = rng(0x5EE);
    for case in 0..CASES {
        let body = random_tippe_top(&mut r);
        let v = body.to_vector_state(&random_state(&mut r));
        let (a, b) = (body.vector_g_n(&v), paper_vector_g_n(&body, &v));
        assert!(
            relative_difference(a, b, 0.0) < 1e-11,
            "case {case}: generated {a}, paper {b}"
        );
    }
}

#[test]
fn the_map_carries_the_vector_flow_to_the_euler_flow() {
    let mut r = rng(0x5EF);
    for case in 0..CASES {
        let body = random_tippe_top(&mut r);
        let s = random_state(&mut r);
        let y = body.to_vector_state(&s).to_array();
        let mut f = [0.0; 8];
        body.vector_rhs(&y, &mut f);
        // d/dt vector_to_euler(y) along the vector flow, Richardson-extrapolated central differences
        let speed = y
            .iter()
            .zip(&f)
            .map(|(yi, fi)| fi.abs() / yi.abs().max(1e-3))
            .fold(0.0, f64::max);
        let h = 1e-3 / speed;
        let central = |h: f64| {
            let (mut p, mut m) = (y, y);
            for i in 0..8 {
                p[i] += h * f[i];
                m[i] -= h * f[i];
            }
            let (ep, em) = (body.vector_to_euler(&p), body.vector_to_euler(&m));
            let mut d = [0.0; 6];
            for i in 0..6 {
                d[i] = (ep[i] - em[i]) / (2.0 * h);
            }
            d
        };
        let (d1, d2) = (central(h), central(h / 2.0));
        let mut euler_rhs = [0.0; 6];
        body.rhs(&s.to_array(), &mut euler_rhs);
        for i in 0..6 {
            let d = (4.0 * d2[i] - d1[i]) / 3.0;
            // against the size of the Euler state's change that h resolves
            let scale = euler_rhs.iter().map(|x| x.abs()).fold(0.0, f64::max) * 1e-3;
            assert!(
                relative_difference(d, euler_rhs[i], scale) < 1e-6,
                "case {case}: component {i}: d/dt of the map {d}, Euler rhs {}",
                euler_rhs[i]
            );
        }
    }
}

fn rk4<const N: usize>(f: &dyn Fn(&[f64; N], &mut [f64; N]), y: &mut [f64; N], h: f64) {
    let (mut k1, mut k2, mut k3, mut k4) = ([0.0; N], [0.0; N], [0.0; N], [0.0; N]);
    let mut t = *y;
    f(y, &mut k1);
    for i in 0..N {
        t[i] = y[i] + 0.5 * h * k1[i];
    }
    f(&t, &mut k2);
    for i in 0..N {
        t[i] = y[i] + 0.5 * h * k2[i];
    }
    f(&t, &mut k3);
    for i in 0..N {
        t[i] = y[i] + h * k3[i];
    }
    f(&t, &mut k4);
    for i in 0..N {
        y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

#[test]
fn both_forms_integrate_to_the_same_trajectory() {
    let mut r = rng(0x5F0);
    for case in 0..10 {
        let body = random_tippe_top(&mut r);
        let mut s = random_state(&mut r);
        s.theta = r.random_range(0.8..2.3);
        s.omega3 = r.random_range(20.0..60.0);
        let euler = body.prepare();
        let vector = body.prepare_vector();
        let mut ye = s.to_array();
        let mut yv = body.to_vector_state(&s).to_array();
        let (steps, h) = (20_000, 1e-5);
        for _ in 0..steps {
            rk4(
                &|y: &[f64; 6], d: &mut [f64; 6]| euler.rhs(y, d),
                &mut ye,
                h,
            );
            rk4(
                &|y: &[f64; 8], d: &mut [f64; 8]| vector.rhs(y, d),
                &mut yv,
                h,
            );
        }
        let back = body.vector_to_euler(&yv);
        for i in 0..6 {
            assert!(
                relative_difference(back[i], ye[i], 1e-6 * (1.0 + ye[i].abs())) < 1e-7,
                "case {case}: coordinate {i} after 0.2 s: vector form {}, Euler form {}",
                back[i],
                ye[i]
            );
        }
        assert!((VectorState::from_slice(&yv).axis_norm() - 1.0).abs() < 1e-9);
    }
}

use rand::Rng;

/// What a run evaluates at every step and sample without the full Euler
/// state (`Dynamics::theta`, `Dynamics::quantities_at`) is what the full
/// conversion gives, bit for bit, also off the unit sphere (|e3| != 1 as the
/// solver's error leaves it).
#[test]
fn the_runs_shortcuts_are_the_full_conversion() {
    use tt_model::simulate::{Dynamics, VectorEquations};
    let mut r = rng(0x7E7A);
    for _ in 0..CASES {
        let body = random_tippe_top(&mut r);
        let form = VectorEquations::new(body);
        let mut y = body.to_vector_state(&random_state(&mut r)).to_array();
        let stretch = 1.0 + 1e-7 * (rand::Rng::random_range(&mut r, 0.0..1.0) - 0.5);
        for e in &mut y[3..6] {
            *e *= stretch;
        }
        let euler = form.euler_state(&y);
        assert_eq!(form.theta(&y).to_bits(), euler.theta.to_bits());
        let n = form.quantity_names().len();
        assert!(n > 0);
        let (mut full, mut at) = (vec![0.0; n], vec![0.0; n]);
        form.quantities(&y, &mut full);
        form.quantities_at(&y, &euler, &mut at);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&full), bits(&at));
        // and they are the Euler form's outputs at the Euler state
        let mut outputs = vec![0.0; TippeTop::OUTPUTS.len()];
        body.outputs(&euler.to_array(), &mut outputs);
        let routh = TippeTop::OUTPUTS
            .iter()
            .position(|o| *o == "routh")
            .unwrap();
        let index = form
            .quantity_names()
            .iter()
            .position(|q| *q == "routh")
            .unwrap();
        assert_eq!(outputs[routh].to_bits(), at[index].to_bits());
    }
}
