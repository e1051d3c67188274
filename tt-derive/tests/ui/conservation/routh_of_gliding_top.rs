// Routh's function is an integral of the rolling tippe top only: gliding changes it
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
    conserved = (routh = omega3 * sqrt(I1 * I3 + m * R.powi(2) * I3 * (alpha - cos(theta)).powi(2) + m * R.powi(2) * I1 * sin(theta).powi(2))),
)]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub alpha: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
