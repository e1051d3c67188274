// `crate = ...` takes the path of tt-model, not an expression
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(crate = "tt_model", contact = R * (alpha * e3 - ez), inertia = axisymmetric(I1, I3), friction = viscous(mu))]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub alpha: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
