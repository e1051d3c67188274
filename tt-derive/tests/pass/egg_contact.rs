// the spheroid's contact vector written out, with a square root and a quotient by an expression of theta
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(
    contact = -(-a.powi(2) * sin(theta) * e1 + b.powi(2) * cos(theta) * e3)
        / sqrt(a.powi(2) * sin(theta).powi(2) + b.powi(2) * cos(theta).powi(2))
        - h * e3,
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
)]
pub struct Egg {
    pub m: f64,
    pub g: f64,
    pub a: f64,
    pub b: f64,
    pub h: f64,
    pub I1: f64,
    pub I3: f64,
    pub mu: f64,
}

#[test]
fn normal_force_is_positive_inside_the_domain() {
    let egg = Egg {
        m: 0.05,
        g: 9.81,
        a: 0.02,
        b: 0.03,
        h: 0.0,
        I1: 1.3e-5,
        I3: 8e-6,
        mu: 0.3,
    };
    let state = tt_model::EulerState {
        theta: 1.0,
        phi_dot: 20.0,
        ..Default::default()
    };
    assert!(egg.rates(&state).g_n > 0.0);
    assert!(egg.domain(&state).iter().all(|v| *v > 0.0));
}
