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

fn model(body: &str) -> Result<tt_symbolic::Model, Vec<tt_symbolic::Error>> {
    let text = format!(
        "name = B; params = m, g, R, r, a, b, h, alpha, l, I1, I3, mu; {body}; \
         inertia = axisymmetric(I1, I3); friction = viscous(mu)"
    );
    Description::parse(&text).unwrap().check()
}

fn message(body: &str) -> String {
    match model(body) {
        Ok(_) => panic!("`{body}` was accepted"),
        Err(e) => e
            .iter()
            .map(|e| e.message.clone())
            .collect::<Vec<_>>()
            .join("\n"),
    }
}

#[test]
fn the_tippe_top_as_a_sphere_with_an_offset_centre_of_mass_is_the_same_body() {
    let from_contact = model("contact = R*(alpha*e3 - ez)").unwrap();
    let from_shape = model("shape = sphere(R); centre_of_mass = -alpha*R*e3").unwrap();
    assert_eq!(from_contact.contact, from_shape.contact);
    let (d1, d2) = (
        Derivation::new(from_contact).unwrap(),
        Derivation::new(from_shape).unwrap(),
    );
    for (x, y) in d1
        .solution
        .rational()
        .iter()
        .zip(d2.solution.rational().iter())
    {
        assert!(x.equals(y));
    }
}

#[test]
fn shapes_give_the_contact_vectors_written_by_hand() {
    let cases = [
        ("shape = disk(R)", "contact = R*e1"),
        ("shape = torus(R, r)", "contact = R*e1 - r*ez"),
        ("shape = sphere(R)", "contact = -R*ez"),
        (
            "shape = spheroid(a, b); centre_of_mass = h*e3",
            "contact = -(-a^2*sin(theta)*e1 + b^2*cos(theta)*e3) / sqrt(a^2*sin(theta)^2 + b^2*cos(theta)^2) - h*e3",
        ),
    ];
    for (shape, contact) in cases {
        let (s, c) = (model(shape).unwrap(), model(contact).unwrap());
        for i in 0..3 {
            let diff = &s.contact.0[i] - &c.contact.0[i];
            assert!(
                tt_symbolic::is_zero(&diff, &s.aux),
                "{shape} vs {contact}: component {i} differs by {diff}"
            );
        }
    }
}

#[test]
fn a_highest_point_or_an_upper_side_is_refused_and_says_which_way_is_down() {
    assert!(message("contact = R*ez").contains("highest point"));
    assert!(message("contact = -R*e1").contains("upper side"));
    // a ring whose tube is thinner than its centre circle
    assert!(message("contact = -R*e1 - r*ez; requires = (r < R)").contains("upper side"));
    assert!(model("contact = R*e1 - r*ez; requires = (r < R)").is_ok());
    assert!(message("shape = support(-R)").contains("highest point"));
}

#[test]
fn a_disk_lands_flat_and_the_gliding_top_stops_when_its_centre_of_mass_reaches_the_plane() {
    let disk = model("shape = disk(R)").unwrap();
    assert!(disk.domain.iter().any(|c| c.failure.contains("lands flat")));
    let top = model("contact = -l*e3").unwrap();
    assert!(
        top.domain
            .iter()
            .any(|c| c.failure.contains("centre of mass"))
    );
    assert!(!top.domain.iter().any(|c| c.failure.contains("lands flat")));
    let tt = model("contact = R*(alpha*e3 - ez)").unwrap();
    assert!(!tt.domain.iter().any(|c| c.failure.contains("lands flat")));
}

#[test]
fn divisors_and_square_roots_that_cannot_be_are_refused() {
    assert!(
        message("contact = R*e1 / (sin(theta)^2 + cos(theta)^2 - 1)")
            .contains("vanishes identically")
    );
    assert!(message("contact = -sqrt(-R^2 - 1)*ez").contains("nowhere real"));
    assert!(message("shape = torus(R, r*cos(theta))").contains("parameters only"));
}

#[test]
fn every_shape_has_a_vector_form() {
    for shape in [
        "shape = disk(R)",
        "shape = torus(R, r)",
        "shape = spheroid(a, b); centre_of_mass = h*e3",
    ] {
        let d = Derivation::new(model(shape).unwrap()).unwrap();
        let v = VectorForm::new(&d.model).unwrap();
        assert!(v.is_some(), "{shape}");
        assert_eq!(v.unwrap().domain.len(), d.model.domain.len());
    }
}

/// The thin disk as the limit b -> 0 of an oblate spheroid: every solved
/// unknown of spheroid(a, b) tends, exactly, to the disk(a)'s. With
/// w = sqrt(a^2 sin^2 + b^2 cos^2) -> a sin(theta) (0 < theta < pi) the
/// equations are continuous at b = 0, so the limit is the value there: the
/// disk's solution satisfies each of them exactly. (The error, of second
/// order in b, is measured on the generated code in the workspace's tests/crosscheck/shapes.rs.)
#[test]
fn the_disk_is_the_limit_of_an_oblate_spheroid_as_b_tends_to_0() {
    use tt_symbolic::{Poly, Var};
    let derive = |shape: &str| {
        let text = format!(
            "name = B; params = m, g, a, b, I1, I3, mu; shape = {shape}; \
             inertia = axisymmetric(I1, I3); friction = viscous(mu)"
        );
        Derivation::new(Description::parse(&text).unwrap().check().unwrap()).unwrap()
    };
    let spheroid = derive("spheroid(a, b)");
    let disk = derive("disk(a)");
    assert_eq!(spheroid.solution.unknowns, disk.solution.unknowns);
    // w = Aux(0), its reciprocal u = Aux(1): clear u from a numerator and a
    // denominator alike (multiply both by w^K), then b -> 0 and w -> a sin(theta)
    let (w, u) = (Var::Aux(0), Var::Aux(1));
    let a_sin = &Poly::param("a") * &Poly::var(Var::Sin);
    let at_the_limit = |p: &Poly, k: u32| {
        let mut cleared = Poly::zero();
        for (j, coeff) in p.collect_in(&u) {
            cleared = &cleared + &(&coeff * &Poly::var(w.clone()).pow(k - j));
        }
        cleared
            .substitute(&Var::param("b"), &Poly::zero())
            .substitute(&w, &a_sin)
    };
    // the disk's solution satisfies every equation of the spheroid in the limit
    let (nums, den) = disk.solution.over_common_denominator();
    for eq in &spheroid.equations {
        let k = eq.poly.degree_in(&u);
        let limit = at_the_limit(&eq.poly, k);
        assert!(!limit.is_zero(), "{}: vanishes in the limit", eq.name);
        let residue = disk
            .solution
            .linear_numerator(&limit, &nums, &den)
            .expect("linear in the unknowns");
        assert!(
            residue.is_zero(),
            "{}: the disk's solution does not satisfy its limit",
            eq.name
        );
    }
    assert_eq!(spheroid.equations.len(), disk.solution.unknowns.len());
}
