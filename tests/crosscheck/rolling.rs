//! The rolling tippe top (friction = rolling: v_A = 0) against the paper's
//! (EOM_rTT_Euler_1)-(EOM_rTT_Euler_3), its three integrals E, lambda and
//! D along the generated flow and along integrated trajectories, and its
//! contact force against Newton's equation F = m g ez + m s''.

#![allow(non_snake_case)]

use crate::support;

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

type V3 = [f64; 3];

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `x a + y b`.
fn combine(x: f64, a: V3, y: f64, b: V3) -> V3 {
    [0, 1, 2].map(|i| x * a[i] + y * b[i])
}

fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

const EZ: V3 = [0.0, 0.0, 1.0];

/// The kinematics of the rolling tippe top at a vector state, computed here
/// rather than generated: omega from L by the axisymmetric inertia (L = I1
/// omega + (I3 - I1) (omega . e3) e3, so L . e3 = I3 omega . e3 and omega =
/// L / I1 + (1/I3 - 1/I1) (L . e3) e3), the contact vector a = R (alpha e3 -
/// ez), and, rolling (v_A = 0), the velocity of the centre of mass s' =
/// -omega x a.
struct Kinematics {
    omega: V3,
    a: V3,
    s_dot: V3,
}

fn kinematics(b: &RollingTippeTop, v: &tt_model::VectorState) -> Kinematics {
    let (l, e3) = ([v.L_x, v.L_y, v.L_z], [v.e3_x, v.e3_y, v.e3_z]);
    let omega = combine(1.0 / b.I1, l, (1.0 / b.I3 - 1.0 / b.I1) * dot(l, e3), e3);
    let a = combine(b.R * b.alpha, e3, -b.R, EZ);
    let s_dot = cross(a, omega);
    Kinematics { omega, a, s_dot }
}

/// omega' = L' / I1 + (1/I3 - 1/I1) ((L' . e3 + L . e3') e3 + (L . e3) e3'),
/// from the vector form's generated L' and e3'.
fn omega_dot(b: &RollingTippeTop, v: &tt_model::VectorState) -> V3 {
    let vr = b.vector_rates(v);
    let (l, e3) = ([v.L_x, v.L_y, v.L_z], [v.e3_x, v.e3_y, v.e3_z]);
    let (l_dot, e3_dot) = (
        [vr.L_x_dot, vr.L_y_dot, vr.L_z_dot],
        [vr.e3_x_dot, vr.e3_y_dot, vr.e3_z_dot],
    );
    let c = 1.0 / b.I3 - 1.0 / b.I1;
    let axis_rate = combine(
        c * (dot(l_dot, e3) + dot(l, e3_dot)),
        e3,
        c * dot(l, e3),
        e3_dot,
    );
    combine(1.0 / b.I1, l_dot, 1.0, axis_rate)
}

/// The size of the terms of the contact force F = m g ez + m s'' at a state
/// (gravity, the centripetal and the angular-acceleration parts of m s''):
/// the scale its components are compared at.
fn force_scale(b: &RollingTippeTop, v: &tt_model::VectorState) -> f64 {
    let k = kinematics(b, v);
    let a = norm(k.a);
    b.m * (b.g + dot(k.omega, k.omega) * a + norm(omega_dot(b, v)) * a)
}

/// The contact force of the rolling tippe top, the force on the body at the
/// contact point (docs/engine.md: m s'' = F - m g ez, F = g_n ez + F_x x + F_y
/// y), against Newton's equation F = m g ez + m s'' with s'' worked out here.
/// Rolling, s' = -omega x a, so s'' = -(omega' x a + omega x a'), with a' = R
/// alpha e3' and omega' from the vector form's generated L' and e3'
/// ([`omega_dot`]). Checked: the Euler form's (F_x, F_y, g_n) at phi = 0,
/// where the frame K is the inertial one (X = x, Y = y), and the vector
/// form's m r'' (= F_h) and g_n.
///
/// Everything is evaluated, nothing differenced: the only error is the
/// rounding of the generated rates and of the products here, a few ulps of
/// F's terms (gravity, m |omega|^2 |a|, m |omega'| |a|; measured: below
/// 1e-15 of them over the 1000 cases), hence the tolerance 1e-12 of their
/// size. Swapping F_x and F_y makes a difference of the order of F.
#[test]
fn the_contact_force_is_m_g_ez_plus_m_s_ddot() {
    let mut r = rng(0x207A);
    for case in 0..CASES {
        let body = rolling(&random_tippe_top(&mut r));
        let s = random_rolling_state(&mut r);
        let rates = body.rates(&s);
        let v = body.to_vector_state(&s);
        let vr = body.vector_rates(&v);
        let k = kinematics(&body, &v);
        // the state rolls: r' is the horizontal part of s' = -omega x a
        for (i, r_dot) in [v.r_dot_x, v.r_dot_y].into_iter().enumerate() {
            assert!(
                (r_dot - k.s_dot[i]).abs() <= 1e-12 * norm(k.s_dot),
                "case {case}: r'[{i}] = {r_dot}, -omega x a = {:?}",
                k.s_dot
            );
        }
        let e3_dot = [vr.e3_x_dot, vr.e3_y_dot, vr.e3_z_dot];
        let a_dot = combine(body.R * body.alpha, e3_dot, 0.0, EZ);
        let s_ddot = combine(
            -1.0,
            cross(omega_dot(&body, &v), k.a),
            -1.0,
            cross(k.omega, a_dot),
        );
        let force = combine(body.m * body.g, EZ, body.m, s_ddot);
        let scale = force_scale(&body, &v);
        for (name, got, expected) in [
            ("Euler F_x", rates.F_x, force[0]),
            ("Euler F_y", rates.F_y, force[1]),
            ("Euler g_n", rates.g_n, force[2]),
            ("vector m r''_x", body.m * vr.r_ddot_x, force[0]),
            ("vector m r''_y", body.m * vr.r_ddot_y, force[1]),
            ("vector g_n", vr.g_n, force[2]),
        ] {
            let d = (got - expected).abs() / scale;
            assert!(
                d <= 1e-12,
                "case {case}: {name} = {got}, m g ez + m s'' = {expected} ({d:e} of {scale})"
            );
        }
    }
}

/// The contact force along integrated trajectories of the rolling tippe top
/// (the vector form, DOP853 at rtol 1e-12), against m g ez + m s'' with s''
/// the derivative in time of s' = -omega x a along the samples (five-point
/// central differences, step dt = 1e-4 s): no derivative of the rates is
/// worked out by hand. The Euler form's (F_x, F_y) is turned into the
/// inertial frame by x = e3_h / |e3_h|, y = ez x x.
///
/// s' = -omega x a turns with the precession and nutation (the spin about e3
/// leaves a in place), |phi'|, |theta'| <= 20 rad/s here: the differences'
/// truncation error is about (20 dt)^4 / 30 ~ 5e-13 of F's terms. The error
/// of the samples, about 1e-13 relative at rtol 1e-12 over 2 ms, enters as
/// 1e-13 |s'| / dt against m |omega|^2 |a|, that is 1e-13 / (|omega| dt) ~
/// 1e-11. The tolerance is 1e-9 of the size of F's terms (measured: at most
/// 4e-12).
#[test]
fn the_contact_force_is_the_rate_of_momentum_along_trajectories() {
    use tt_model::VectorForm;
    use tt_model::simulate::{Options, StopReason, VectorEquations, simulate};
    let mut r = rng(0x207B);
    let dt = 1e-4;
    for case in 0..5 {
        let body = rolling(&random_tippe_top(&mut r));
        let s = random_rolling_state(&mut r);
        let options = Options {
            t_end: 20.0 * dt,
            dt,
            rtol: 1e-12,
            atol: 1e-15,
            ..Options::default()
        };
        let y0 = body.euler_to_vector(&s.to_array());
        let outcome = simulate(&VectorEquations::new(body), &y0, &options).expect("valid");
        assert_eq!(outcome.stop, StopReason::Completed, "case {case}");
        let states: Vec<tt_model::VectorState> = outcome
            .samples
            .iter()
            .map(|sample| tt_model::VectorState::from_slice(&sample.y))
            .collect();
        let s_dot: Vec<V3> = states.iter().map(|v| kinematics(&body, v).s_dot).collect();
        for i in 2..states.len() - 2 {
            let s_ddot: V3 = [0, 1, 2].map(|c| {
                (s_dot[i - 2][c] - 8.0 * s_dot[i - 1][c] + 8.0 * s_dot[i + 1][c] - s_dot[i + 2][c])
                    / (12.0 * dt)
            });
            let force = combine(body.m * body.g, EZ, body.m, s_ddot);
            let v = &states[i];
            let vr = body.vector_rates(v);
            let e = VectorForm::vector_to_euler(&body, &v.to_array());
            let rates = body.rates(&RollingState::from_slice(&e[..4]));
            let sin_theta = v.e3_x.hypot(v.e3_y);
            let x = [v.e3_x / sin_theta, v.e3_y / sin_theta, 0.0];
            let y = cross(EZ, x);
            let euler_force = combine(rates.F_x, x, rates.F_y, y);
            let scale = force_scale(&body, v);
            for (name, got, expected) in [
                ("Euler F . X", euler_force[0], force[0]),
                ("Euler F . Y", euler_force[1], force[1]),
                ("Euler g_n", rates.g_n, force[2]),
                ("vector m r''_x", body.m * vr.r_ddot_x, force[0]),
                ("vector m r''_y", body.m * vr.r_ddot_y, force[1]),
                ("vector g_n", vr.g_n, force[2]),
            ] {
                let d = (got - expected).abs() / scale;
                assert!(
                    d <= 1e-9,
                    "case {case}, t = {}: {name} = {got}, m g ez + m s'' = {expected} ({d:e} of {scale})",
                    outcome.samples[i].t
                );
            }
        }
    }
}
