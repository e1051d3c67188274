// a domain condition is about theta, not the velocities
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(shape = disk(R), inertia = axisymmetric(I1, I3), friction = viscous(mu), domain = (mu * theta_dot < 1.0))]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
