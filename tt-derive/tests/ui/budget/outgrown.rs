// a derivation that needs more than its budget: factors, each of cos(theta), multiplied out
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(budget = 10_000, inertia = axisymmetric(I1, I3), friction = viscous(mu), shape = support(R + c*(1 + cos(theta))*(2 + cos(theta))*(3 + cos(theta))))]
pub struct Bulb { pub m: f64, pub g: f64, pub R: f64, pub c: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
