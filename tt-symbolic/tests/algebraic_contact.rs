//! Contact vectors with square roots and quotients: the spheroid derives,
//! checks and converts to the vector form, exactly.

use tt_symbolic::{Derivation, Description, VectorForm};

const SPHEROID: &str = "name = Egg; params = m, g, a, b, h, I1, I3, mu; \
    contact = -(-a^2*sin(theta)*e1 + b^2*cos(theta)*e3) / sqrt(a^2*sin(theta)^2 + b^2*cos(theta)^2) - h*e3; \
    inertia = axisymmetric(I1, I3); friction = viscous(mu)";

#[test]
fn the_spheroid_derives_and_has_a_vector_form() {
    let d = Description::parse(SPHEROID).unwrap();
    let model = d.check().unwrap();
    assert_eq!(model.aux.len(), 2, "{:?}", model.aux);
    let derivation = Derivation::new(model).unwrap();
    // -L . a is not conserved for a spheroid
    assert!(derivation.jellett.is_none());
    let vector = VectorForm::new(&derivation.model).unwrap();
    assert!(vector.is_some());
}

#[test]
fn a_sign_error_in_the_spheroid_is_refused() {
    // the highest point's velocity is horizontal too, but it is refused elsewhere;
    // a wrong coefficient breaks the first-order condition
    let text = SPHEROID.replace("-a^2*sin(theta)*e1", "-a^2*cos(theta)*e1");
    let d = Description::parse(&text).unwrap();
    assert!(Derivation::new(d.check().unwrap()).is_err());
}
