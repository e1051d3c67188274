// the energy of the gliding tippe top declared conserved: friction dissipates it
#![allow(non_snake_case)]
use tt_model::ContactBody;

#[derive(ContactBody)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
    conserved = (energy = 0.5 * m * dot(v_A - cross(omega, a), v_A - cross(omega, a)) + 0.5 * dot(omega, L) + m * g * dot(s, ez)),
)]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub alpha: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn main() {}
