// -L . a is not conserved for a spheroid: the claim is refused with the terms that remain
// (the semi-axis is called `ae`: with a field `a`, `a` in a quantity would be ambiguous)
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(shape = spheroid(ae, b), centre_of_mass = h * e3, inertia = axisymmetric(I1, I3), friction = viscous(mu), conserved = (jellett = -dot(L, a)))]
pub struct Egg { pub m: f64, pub g: f64, pub ae: f64, pub b: f64, pub h: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
