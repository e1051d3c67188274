// `friction = none`: a frictionless body compiles, its rates are finite and its energy is conserved to first order
#![allow(non_snake_case)]
use tt_model::{ContactBody, EulerState};

#[derive(ContactBody)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = none,
)]
pub struct SmoothTop {
    pub m: f64,
    pub g: f64,
    pub R: f64,
    pub alpha: f64,
    pub I1: f64,
    pub I3: f64,
}

#[test]
fn rates_are_finite_and_energy_is_conserved() {
    let top = SmoothTop {
        m: 0.02,
        g: 9.81,
        R: 0.02,
        alpha: 0.3,
        I1: 3e-6,
        I3: 3.2e-6,
    };
    let y = [0.4, 0.5, 1.0, 155.0, 0.01, -0.02];
    let state = EulerState::from_slice(&y);
    let r = top.rates(&state);
    for x in [
        r.theta_ddot,
        r.phi_ddot,
        r.omega3_dot,
        r.nu_x_dot,
        r.nu_y_dot,
        r.g_n,
    ] {
        assert!(x.is_finite());
    }
    // without friction dE/dt = grad E . f(y) vanishes: check it by a central difference
    let f = [
        state.theta_dot,
        r.theta_ddot,
        r.phi_ddot,
        r.omega3_dot,
        r.nu_x_dot,
        r.nu_y_dot,
    ];
    let h = 1e-6;
    let plus: Vec<f64> = y.iter().zip(&f).map(|(a, b)| a + h * b).collect();
    let minus: Vec<f64> = y.iter().zip(&f).map(|(a, b)| a - h * b).collect();
    let de = (top.total_energy(&plus) - top.total_energy(&minus)) / (2.0 * h);
    let e = top.energy(&state);
    assert!(e.is_finite());
    assert!(de.abs() < 1e-6 * e.abs().max(1.0), "dE/dt = {de}");
}
