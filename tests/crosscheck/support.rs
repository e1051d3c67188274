//! Shared support of the cross-checks: seeded random bodies and states, and
//! conversions between the generated types and the hand transcription's.
#![allow(dead_code, non_snake_case)]

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use tt_model::{
    ContactBody, EccentricCylinder, EulerRates, EulerState, GlidingHst, PlanarRates, PlanarState,
    TippeTop,
};

/// The paper's tippe top (m = 0.02 kg, R = 0.02 m, alpha = 0.3,
/// I1 = 235/625 m R^2, I3 = 2/5 m R^2) with friction `mu`.
pub fn paper_top(mu: f64) -> TippeTop {
    let (m, r) = (0.02, 0.02);
    TippeTop {
        m,
        g: 9.81,
        R: r,
        alpha: 0.3,
        I1: 235.0 / 625.0 * m * r * r,
        I3: 0.4 * m * r * r,
        mu,
    }
}

/// The paper's initial state: theta = 0.1 rad, omega3 = 155 rad/s.
pub const PAPER_START: [f64; 6] = [0.1, 0.0, 0.0, 155.0, 0.0, 0.0];

/// The number of random cases each property is checked on.
pub const CASES: usize = 1000;

/// A seeded generator: every test names its own seed, so failures reproduce.
pub fn rng(seed: u64) -> StdRng {
    StdRng::seed_from_u64(seed)
}

/// A tippe top with parameters around the paper's (m = 20 g, R = 2 cm).
pub fn random_tippe_top(r: &mut StdRng) -> TippeTop {
    let m = r.random_range(0.01..0.05);
    let R = r.random_range(0.01..0.03);
    TippeTop {
        m,
        g: 9.81,
        R,
        alpha: r.random_range(0.1..0.5),
        I1: r.random_range(0.3..0.5) * m * R * R,
        I3: r.random_range(0.3..0.5) * m * R * R,
        mu: r.random_range(0.0..1.0),
    }
}

/// A gliding heavy symmetric top.
pub fn random_gliding_hst(r: &mut StdRng) -> GlidingHst {
    let m = r.random_range(0.01..0.05);
    let l = r.random_range(0.005..0.03);
    GlidingHst {
        m,
        g: 9.81,
        l,
        I1: r.random_range(0.3..1.0) * m * l * l,
        I3: r.random_range(0.1..0.5) * m * l * l,
        mu: r.random_range(0.0..1.0),
    }
}

/// An eccentric cylinder.
pub fn random_cylinder(r: &mut StdRng) -> EccentricCylinder {
    let m = r.random_range(0.01..0.5);
    let R = r.random_range(0.01..0.1);
    EccentricCylinder {
        m,
        g: 9.81,
        R,
        alpha: r.random_range(0.0..0.9),
        I: r.random_range(0.2..0.6) * m * R * R,
        mu: r.random_range(0.0..1.0),
    }
}

/// A state away from the coordinate singularities theta = 0, pi.
pub fn random_state(r: &mut StdRng) -> EulerState {
    EulerState {
        theta: r.random_range(0.2..(std::f64::consts::PI - 0.2)),
        theta_dot: r.random_range(-5.0..5.0),
        phi_dot: r.random_range(-20.0..20.0),
        omega3: r.random_range(-100.0..100.0),
        nu_x: r.random_range(-0.2..0.2),
        nu_y: r.random_range(-0.2..0.2),
    }
}

/// A planar state.
pub fn random_planar_state(r: &mut StdRng) -> PlanarState {
    PlanarState {
        theta: r.random_range(-std::f64::consts::PI..std::f64::consts::PI),
        theta_dot: r.random_range(-10.0..10.0),
        nu_x: r.random_range(-0.2..0.2),
    }
}

/// The paper's parameters for the hand transcription.
pub fn paper_tt(b: &TippeTop) -> tt_paper::tippe_top::Params {
    tt_paper::tippe_top::Params {
        m: b.m,
        g: b.g,
        R: b.R,
        alpha: b.alpha,
        I1: b.I1,
        I3: b.I3,
        mu: b.mu,
    }
}

/// The paper's parameters of a gliding top.
pub fn paper_hst(b: &GlidingHst) -> tt_paper::gliding_hst::Params {
    tt_paper::gliding_hst::Params {
        m: b.m,
        g: b.g,
        l: b.l,
        I1: b.I1,
        I3: b.I3,
        mu: b.mu,
    }
}

/// The paper's parameters of a cylinder.
pub fn paper_cylinder(b: &EccentricCylinder) -> tt_paper::eccentric_cylinder::Params {
    tt_paper::eccentric_cylinder::Params {
        m: b.m,
        g: b.g,
        R: b.R,
        alpha: b.alpha,
        I: b.I,
        mu: b.mu,
    }
}

/// A state for the hand transcription.
pub fn paper_state(s: &EulerState) -> tt_paper::EulerState {
    tt_paper::EulerState {
        theta: s.theta,
        theta_dot: s.theta_dot,
        phi_dot: s.phi_dot,
        omega3: s.omega3,
        nu_x: s.nu_x,
        nu_y: s.nu_y,
    }
}

/// A planar state for the hand transcription.
pub fn paper_planar_state(s: &PlanarState) -> tt_paper::PlanarState {
    tt_paper::PlanarState {
        theta: s.theta,
        theta_dot: s.theta_dot,
        nu_x: s.nu_x,
    }
}

/// The rates as named arrays, for comparisons.
pub fn euler_rates(r: &EulerRates) -> [(&'static str, f64); 6] {
    [
        ("theta_ddot", r.theta_ddot),
        ("phi_ddot", r.phi_ddot),
        ("omega3_dot", r.omega3_dot),
        ("nu_x_dot", r.nu_x_dot),
        ("nu_y_dot", r.nu_y_dot),
        ("g_n", r.g_n),
    ]
}

/// The hand transcription's rates as named arrays.
pub fn paper_euler_rates(r: &tt_paper::EulerRates) -> [(&'static str, f64); 6] {
    [
        ("theta_ddot", r.theta_ddot),
        ("phi_ddot", r.phi_ddot),
        ("omega3_dot", r.omega3_dot),
        ("nu_x_dot", r.nu_x_dot),
        ("nu_y_dot", r.nu_y_dot),
        ("g_n", r.g_n),
    ]
}

/// Planar rates as named arrays.
pub fn planar_rates(r: &PlanarRates) -> [(&'static str, f64); 3] {
    [
        ("theta_ddot", r.theta_ddot),
        ("nu_x_dot", r.nu_x_dot),
        ("g_n", r.g_n),
    ]
}

/// The relative difference of two numbers, measured against `scale` when both are
/// smaller than it (so that a component that vanishes is compared absolutely
/// at the size of its equation's terms).
pub fn relative_difference(a: f64, b: f64, scale: f64) -> f64 {
    let d = (a - b).abs();
    if d == 0.0 {
        return 0.0;
    }
    d / a.abs().max(b.abs()).max(scale)
}

/// d/dt q(y) along dy/dt = f(y) (the body's generated right-hand side), by
/// central differences with one Richardson step (error O(h^4)), and the size
/// of the change that h resolves, to scale tolerances: `(rate, |q| / h)`.
pub fn rate_along<B: ContactBody>(
    body: &B,
    y: &[f64; 6],
    q: impl Fn(&[f64; 6]) -> f64,
) -> (f64, f64) {
    let mut f = [0.0; 6];
    body.rhs(y, &mut f);
    let speed = y
        .iter()
        .zip(&f)
        .map(|(yi, fi)| fi.abs() / yi.abs().max(1e-2))
        .fold(0.0, f64::max);
    let h = 1e-3 / speed;
    let central = |h: f64| {
        let (mut plus, mut minus) = (*y, *y);
        for i in 0..6 {
            plus[i] += h * f[i];
            minus[i] -= h * f[i];
        }
        (q(&plus) - q(&minus)) / (2.0 * h)
    };
    (
        (4.0 * central(h / 2.0) - central(h)) / 3.0,
        q(y).abs() * speed,
    )
}
