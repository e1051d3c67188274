// the gliding heavy symmetric top of tt-model, under another name: it compiles and its rates and energy are finite
#![allow(non_snake_case)]
use tt_model::{ContactBody, EulerState};

#[derive(ContactBody)]
#[body(
    contact = -l * e3,
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
)]
pub struct MyGlidingTop {
    pub m: f64,
    pub g: f64,
    pub l: f64,
    pub I1: f64,
    pub I3: f64,
    pub mu: f64,
}

#[test]
fn rates_and_energy_are_finite_and_slices_agree() {
    let top = MyGlidingTop {
        m: 0.1,
        g: 9.81,
        l: 0.05,
        I1: 1e-4,
        I3: 5e-5,
        mu: 0.2,
    };
    let state = EulerState {
        theta: 0.3,
        theta_dot: 0.1,
        phi_dot: 2.0,
        omega3: 60.0,
        nu_x: 0.0,
        nu_y: 0.01,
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
    assert!(top.energy(&state).is_finite());
    // the slice interface agrees with the typed one
    let y = state.to_array();
    assert_eq!(top.normal_force(&y), r.g_n);
    assert_eq!(top.total_energy(&y), top.energy(&state));
    assert!(
        top.normal_force_denominator(&y).is_finite() && top.normal_force_denominator(&y) != 0.0
    );
}
