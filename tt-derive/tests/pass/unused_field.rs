// a field the description never uses is allowed (docs/description.md): it is
// a parameter like the others, in PARAMETERS, and the equations do not depend on it
#![allow(non_snake_case)]
use tt_model::{ContactBody, EulerState};

#[derive(ContactBody)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
)]
pub struct LabeledTop {
    pub m: f64,
    pub g: f64,
    pub R: f64,
    pub alpha: f64,
    pub I1: f64,
    pub I3: f64,
    pub mu: f64,
    pub batch: f64,
}

#[test]
fn unused_field_is_a_parameter_the_equations_ignore() {
    assert_eq!(
        LabeledTop::PARAMETERS,
        &["m", "g", "R", "alpha", "I1", "I3", "mu", "batch"]
    );
    let state = EulerState {
        theta: 0.4,
        theta_dot: 0.5,
        phi_dot: 1.0,
        omega3: 155.0,
        nu_x: 0.01,
        nu_y: -0.02,
    };
    let a = LabeledTop {
        m: 0.02,
        g: 9.81,
        R: 0.02,
        alpha: 0.3,
        I1: 3e-6,
        I3: 3.2e-6,
        mu: 0.3,
        batch: 1.0,
    };
    let b = LabeledTop::from_parameters(&[0.02, 9.81, 0.02, 0.3, 3e-6, 3.2e-6, 0.3, -7.0])
        .expect("any finite label");
    assert_eq!(a.rates(&state), b.rates(&state));
    assert_eq!(a.energy(&state), b.energy(&state));
}
