// the derive on an enum
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = R * (alpha * e3 - ez), inertia = axisymmetric(I1, I3), friction = viscous(mu))]
pub enum Top { A, B }

fn main() {}
