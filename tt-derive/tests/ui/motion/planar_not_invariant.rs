// `motion = planar` for a body whose contact leaves the plane of motion
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = R * e2 + R * e1, inertia = planar(I1), friction = viscous(mu), motion = planar)]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub alpha: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
