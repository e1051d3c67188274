// a planar body with a misspelt key: the one error names the key; the uses
// of the body's planar methods add nothing
#![allow(non_snake_case)]
use tt_model::{ContactBody, PlanarState};

#[derive(ContactBody)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = planar(I),
    fricton = viscous(mu),
    motion = planar,
)]
pub struct Cylinder { pub m: f64, pub g: f64, pub R: f64, pub alpha: f64, pub I: f64, pub mu: f64 }

fn main() {
    let c = Cylinder { m: 1.0, g: 9.81, R: 0.1, alpha: 0.2, I: 0.01, mu: 0.1 };
    let s = PlanarState { theta: 0.3, theta_dot: 1.0, nu_x: 0.0 };
    let r = c.rates(&s);
    let j: [f64; 9] = c.jacobian(&s);
    println!("{} {} {} {}", r.theta_ddot, j[0], c.energy(&s), Cylinder::STATE.len());
}
