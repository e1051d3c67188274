// `contact = R * e1` is accepted: a point fixed in the frame (e1, e2, e3) on the circle of radius R about e3 is the rim of a rolling disk
#![allow(non_snake_case)]
use tt_model::{ContactBody, EulerState};

#[derive(ContactBody)]
#[body(contact = R * e1, inertia = axisymmetric(I1, I3), friction = viscous(mu))]
pub struct Disk {
    pub m: f64,
    pub g: f64,
    pub R: f64,
    pub I1: f64,
    pub I3: f64,
    pub mu: f64,
}

#[test]
fn rates_are_finite_and_energy_at_rest_is_potential() {
    // a thin disk: I1 = m R^2 / 4, I3 = m R^2 / 2
    let d = Disk {
        m: 0.1,
        g: 9.81,
        R: 0.05,
        I1: 0.1 * 0.0025 / 4.0,
        I3: 0.1 * 0.0025 / 2.0,
        mu: 0.3,
    };
    let state = EulerState {
        theta: 1.2,
        theta_dot: 0.0,
        phi_dot: 3.0,
        omega3: 20.0,
        nu_x: 0.0,
        nu_y: 0.0,
    };
    let r = d.rates(&state);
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
    // at rest, tilted, the centre of mass is R sin(theta) above the plane
    let rest = EulerState {
        theta: 1.2,
        ..Default::default()
    };
    let e = d.energy(&rest);
    assert!((e - d.m * d.g * d.R * 1.2f64.sin()).abs() < 1e-12, "{e}");
}
