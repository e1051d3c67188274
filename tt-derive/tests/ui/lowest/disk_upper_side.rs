// a disk touching at the wrong side of its rim: its centre of mass hangs below the plane
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = -R * e1, inertia = axisymmetric(I1, I3), friction = viscous(mu))]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
