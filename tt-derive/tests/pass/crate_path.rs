// `crate = path` names tt-model explicitly, here through a re-export
#![allow(non_snake_case)]
mod runtime {
    pub use tt_model as model;
}
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(crate = crate::crate_path::runtime::model, contact = R * (alpha * e3 - ez), inertia = axisymmetric(I1, I3), friction = viscous(mu))]
pub struct Top {
    pub m: f64,
    pub g: f64,
    pub R: f64,
    pub alpha: f64,
    pub I1: f64,
    pub I3: f64,
    pub mu: f64,
}

#[test]
fn derives_through_the_given_path() {
    let top = Top {
        m: 0.02,
        g: 9.81,
        R: 0.02,
        alpha: 0.3,
        I1: 3.008e-6,
        I3: 3.2e-6,
        mu: 0.3,
    };
    let state = tt_model::EulerState {
        theta: 0.1,
        omega3: 155.0,
        ..Default::default()
    };
    assert!(top.rates(&state).g_n > 0.0);
}
