// in a declared quantity `a` is the contact vector: a parameter `a` (a spheroid's semi-axis) makes it ambiguous
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(shape = spheroid(a, b), inertia = axisymmetric(I1, I3), friction = viscous(mu), quantities = (q = a * I1))]
pub struct Egg { pub m: f64, pub g: f64, pub a: f64, pub b: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
