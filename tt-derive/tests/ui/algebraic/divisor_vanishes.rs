// a divisor that vanishes identically on the circle sin^2 + cos^2 = 1
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = -R * ez / (sin(theta).powi(2) + cos(theta).powi(2) - 1.0), inertia = axisymmetric(I1, I3), friction = viscous(mu))]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
