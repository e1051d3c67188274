// dividing by a parameter is allowed: its reciprocal enters the algebra (a top of length R / alpha)
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = -R / alpha * e3, inertia = axisymmetric(I1, I3), friction = viscous(mu))]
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
fn derives_with_its_parameters() {
    assert_eq!(Top::PARAMETERS, &["m", "g", "R", "alpha", "I1", "I3", "mu"]);
}
