// a field named `omega3` would be shadowed by the state's spin in a declared quantity
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = R * (alpha * e3 - ez), inertia = axisymmetric(I1, I3), friction = viscous(mu), quantities = (q = omega3 + 0.0 * R))]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub alpha: f64, pub I1: f64, pub I3: f64, pub mu: f64, pub omega3: f64 }

fn main() {}
