// a misspelled motion `motion = planr` with planar(I): did-you-mean hint, and a follow-on error about planar(I)
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = R * (alpha * e3 - ez), inertia = planar(I1), friction = viscous(mu), motion = planr)]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub alpha: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
