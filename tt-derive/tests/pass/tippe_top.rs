// the tippe top of tt-model, under another name: it compiles and its rates and energy are finite
#![allow(non_snake_case)]
use tt_model::{ContactBody, EulerState};

#[derive(ContactBody)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
)]
pub struct MyTippeTop {
    pub m: f64,
    pub g: f64,
    pub R: f64,
    pub alpha: f64,
    pub I1: f64,
    pub I3: f64,
    pub mu: f64,
}

#[test]
fn rates_and_energy_are_finite() {
    let top = MyTippeTop {
        m: 0.02,
        g: 9.81,
        R: 0.02,
        alpha: 0.3,
        I1: 235.0 / 625.0 * 0.02 * 0.0004,
        I3: 0.4 * 0.02 * 0.0004,
        mu: 0.3,
    };
    let state = EulerState {
        theta: 0.1,
        theta_dot: 0.5,
        phi_dot: 1.0,
        omega3: 155.0,
        nu_x: 0.01,
        nu_y: -0.02,
    };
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
    assert!(r.g_n > 0.0);
    assert!(top.energy(&state).is_finite() && top.energy(&state) > 0.0);
    assert!(top.jellett(&state).is_finite());
    assert_eq!(MyTippeTop::STATE.len(), 6);
}
