// the eccentric cylinder of tt-model (planar motion), under another name: it compiles and its rates and energy are finite
#![allow(non_snake_case)]
use tt_model::{ContactBody, PlanarState};

#[derive(ContactBody)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = planar(I),
    friction = viscous(mu),
    motion = planar,
)]
pub struct MyCylinder {
    pub m: f64,
    pub g: f64,
    pub R: f64,
    pub alpha: f64,
    pub I: f64,
    pub mu: f64,
}

#[test]
fn rates_and_energy_are_finite() {
    let c = MyCylinder {
        m: 1.0,
        g: 9.81,
        R: 0.1,
        alpha: 0.3,
        I: 0.004,
        mu: 0.3,
    };
    let state = PlanarState {
        theta: 0.7,
        theta_dot: 1.0,
        nu_x: 0.05,
    };
    let r = c.rates(&state);
    for x in [r.theta_ddot, r.nu_x_dot, r.g_n] {
        assert!(x.is_finite());
    }
    assert!(c.energy(&state).is_finite());
    assert_eq!(MyCylinder::STATE, &["theta", "theta_dot", "nu_x"]);
}
