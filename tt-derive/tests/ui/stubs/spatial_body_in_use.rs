// an error in the description is the only error: the body's uses (its
// methods, prepared form, vector form, declared quantities and trait impls)
// find stub items and add no follow-on errors
#![allow(non_snake_case)]
use tt_model::{ContactBody, EulerState, PreparedBody, VectorForm};

#[derive(ContactBody)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
    quantities = (spin = I3 * omega3 * beta),
)]
pub struct Top { pub m: f64, pub g: f64, pub R: f64, pub alpha: f64, pub I1: f64, pub I3: f64, pub mu: f64 }

fn integrate<B: ContactBody + VectorForm>(body: &B) -> f64 {
    let mut dydt = [0.0; 8];
    body.vector_rhs(&[0.0; 8], &mut dydt);
    body.prepare().rhs(&[0.0; 6], &mut dydt[..6]);
    dydt[0]
}

fn main() {
    let top = Top { m: 0.02, g: 9.81, R: 0.025, alpha: 0.3, I1: 1.6e-6, I3: 1.5e-6, mu: 0.3 };
    let state = EulerState { theta: 0.1, theta_dot: 0.0, phi_dot: 0.0, omega3: 155.0, nu_x: 0.0, nu_y: 0.0 };
    let rates = top.rates(&state);
    let prepared = top.prepare().rates(&state);
    let e = top.energy(&state) + top.jellett(&state) + top.g_n(&state) + top.spin(&state) + top.spin_rate(&state);
    let v = top.vector_g_n(&top.to_vector_state(&state));
    let inside = top.domain(&state).iter().all(|c| *c > 0.0)
        && top.vector_domain(&top.to_vector_state(&state)).iter().all(|c| *c > 0.0);
    assert!(inside);
    println!("{} {} {e} {v} {}", rates.theta_ddot, prepared.g_n, integrate(&top));
    let _ = Top::from_parameters(&[1.0; 7]);
}
