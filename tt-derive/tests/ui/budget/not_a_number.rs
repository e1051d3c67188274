// the budget is a whole number of units
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = R * (alpha * e3 - ez), inertia = axisymmetric(I1, I3), friction = viscous(mu), budget = 1.5)]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub alpha: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
