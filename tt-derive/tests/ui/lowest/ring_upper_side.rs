// a ring whose contact point is on the inner, upper side of its tube
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = -R * e1 - r * ez, inertia = axisymmetric(I1, I3), friction = viscous(mu), requires = (r < R))]
pub struct Ring { pub m: f64, pub g: f64, pub R: f64, pub r: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
