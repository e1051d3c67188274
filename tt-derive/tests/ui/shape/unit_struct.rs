// the derive on a unit struct
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(contact = R * (alpha * e3 - ez), inertia = axisymmetric(I1, I3), friction = viscous(mu))]
pub struct Top;

fn main() {}
