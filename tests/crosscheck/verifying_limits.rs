//! The limits and reductions between the bodies, as a user states them:
//! through `tt_model::limit` only, with bodies defined here as a user would.
//! Each fact is proven exactly where the engine's exact comparison reaches,
//! and checked numerically at seeded random states.

#![allow(non_snake_case)]

use tt_model::limit::{self, NumericOptions, ReductionError};
use tt_model::{
    ContactBody, EccentricCylinder, EulerDiskGliding, GlidingHst, SpinningEgg, TippeTop,
};

/// A sphere whose centre of mass is its centre.
#[derive(ContactBody, Debug, Clone, Copy)]
#[body(
    shape = sphere(R),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu)
)]
struct CentredSphere {
    m: f64,
    g: f64,
    R: f64,
    I1: f64,
    I3: f64,
    mu: f64,
}

/// A spheroid with its centre of mass on the axis, alpha a below the centre.
#[derive(ContactBody, Debug, Clone, Copy)]
#[body(
    shape = spheroid(a, b),
    centre_of_mass = -alpha * a * e3,
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu)
)]
struct OffsetSpheroid {
    m: f64,
    g: f64,
    a: f64,
    b: f64,
    alpha: f64,
    I1: f64,
    I3: f64,
    mu: f64,
}

/// The paper's gliding top, l = 6 mm.
fn gliding_top() -> GlidingHst {
    GlidingHst {
        m: 0.02,
        g: 9.81,
        l: 0.006,
        I1: 3.0e-6,
        I3: 3.2e-6,
        mu: 0.3,
    }
}

#[test]
fn the_tippe_top_tends_to_the_gliding_top_with_first_order_error() {
    let report = limit::verify::<TippeTop, GlidingHst>("alpha = -l / R, R -> 0").unwrap();
    assert!(report.holds(), "{report}");
    assert_eq!(report.order(), Some(1), "{report}");
    // every unknown, the energy and the Jellett integral were compared
    for name in [
        "theta_ddot",
        "phi_ddot",
        "omega3_dot",
        "nu_x_dot",
        "nu_y_dot",
        "g_n",
        "energy",
        "jellett",
    ] {
        let c = report
            .get(name)
            .unwrap_or_else(|| panic!("{name}: {report}"));
        assert!(c.holds && c.shared, "{name}: {report}");
    }
    let numeric = limit::verify_numerically::<TippeTop, GlidingHst>(
        "alpha = -l / R, R -> 0",
        &gliding_top(),
        &NumericOptions::default(),
    )
    .unwrap();
    assert!(numeric.holds(), "{numeric}");
    let order = numeric.order().unwrap();
    assert!((order - 1.0).abs() < 0.05, "{numeric}");
}

#[test]
fn the_planar_tippe_top_is_the_eccentric_cylinder() {
    // I3 does not enter where omega3 = 0; the cylinder's I is the top's I1
    let statement = "phi_dot = omega3 = nu_y = 0, I1 = I, I3 = I";
    let report = limit::verify::<TippeTop, EccentricCylinder>(statement).unwrap();
    assert!(report.holds(), "{report}");
    assert_eq!(report.order(), None);
    // the dropped rates vanish: the reduced set is invariant
    for name in ["phi_ddot", "omega3_dot", "nu_y_dot"] {
        let c = report.get(name).unwrap();
        assert!(!c.shared && c.holds, "{name}: {report}");
    }
    let cylinder = EccentricCylinder {
        m: 0.02,
        g: 9.81,
        R: 0.02,
        alpha: 0.3,
        I: 3.2e-6,
        mu: 0.3,
    };
    let numeric = limit::verify_numerically::<TippeTop, EccentricCylinder>(
        statement,
        &cylinder,
        &NumericOptions::default(),
    )
    .unwrap();
    assert!(numeric.holds(), "{numeric}");
    assert!(
        numeric
            .comparisons
            .iter()
            .all(|c| c.errors.iter().all(|e| *e < 1e-12)),
        "{numeric}"
    );
}

#[test]
fn a_spheroid_with_equal_axes_is_a_sphere_and_with_an_offset_the_tippe_top() {
    // the spinning egg (centre of mass at the centre for h = 0) with a = b
    let sphere = limit::verify::<SpinningEgg, CentredSphere>("a = R, b = R, h = 0").unwrap();
    assert!(sphere.holds(), "{sphere}");
    assert_eq!(sphere.order(), None);
    // the offset spheroid with a = b = R is the tippe top
    let top = limit::verify::<OffsetSpheroid, TippeTop>("a = R, b = R").unwrap();
    assert!(top.holds(), "{top}");
    let paper = TippeTop {
        m: 0.02,
        g: 9.81,
        R: 0.02,
        alpha: 0.3,
        I1: 3.008e-6,
        I3: 3.2e-6,
        mu: 0.3,
    };
    let numeric = limit::verify_numerically::<OffsetSpheroid, TippeTop>(
        "a = R, b = R",
        &paper,
        &NumericOptions::default(),
    )
    .unwrap();
    assert!(numeric.holds(), "{numeric}");
}

#[test]
fn an_oblate_spheroid_flattens_to_the_gliding_disk() {
    // the square root of the spheroid's support function depends on b: the
    // exact comparison says so, the numeric one checks it
    let exact = limit::verify::<SpinningEgg, EulerDiskGliding>("a = R, h = 0, b -> 0");
    assert!(
        matches!(&exact, Err(ReductionError::Unsupported(m)) if m.contains("small parameter b")),
        "{exact:?}"
    );
    let disk = EulerDiskGliding {
        m: 0.1,
        g: 9.81,
        R: 0.04,
        I1: 4e-5,
        I3: 8e-5,
        mu: 0.3,
    };
    let numeric = limit::verify_numerically::<SpinningEgg, EulerDiskGliding>(
        "a = R, h = 0, b -> 0",
        &disk,
        &NumericOptions::default(),
    )
    .unwrap();
    assert!(numeric.holds(), "{numeric}");
    let order = numeric.order().unwrap();
    assert!(order > 1.5, "{numeric}");
}

#[test]
fn the_tippe_top_tends_to_the_centred_sphere_as_alpha_vanishes() {
    let report = limit::verify::<TippeTop, CentredSphere>("alpha -> 0").unwrap();
    assert!(report.holds(), "{report}");
    assert_eq!(report.order(), Some(1), "{report}");
    let exact = limit::verify::<TippeTop, CentredSphere>("alpha = 0").unwrap();
    assert!(exact.holds() && exact.order().is_none(), "{exact}");
}

#[test]
fn a_wrong_statement_is_a_report_that_says_what_fails() {
    // the wrong sign: the contact point above the centre of mass in the limit
    let report = limit::verify::<TippeTop, GlidingHst>("alpha = l / R, R -> 0").unwrap();
    assert!(!report.holds());
    let failing: Vec<&str> = report.failures().map(|c| c.name.as_str()).collect();
    assert!(
        failing.contains(&"g_n") && failing.contains(&"energy"),
        "{report}"
    );
    let energy = report.get("energy").unwrap();
    let difference = energy.difference.as_deref().unwrap();
    // the potential energy m g s . ez has the opposite sign: 2 m g l cos(theta)
    assert!(difference.contains("cos(theta)"), "{difference}");
    assert!(report.to_string().contains("FAIL energy"), "{report}");
    let numeric = limit::verify_numerically::<TippeTop, GlidingHst>(
        "alpha = l / R, R -> 0",
        &gliding_top(),
        &NumericOptions::default(),
    )
    .unwrap();
    assert!(!numeric.holds(), "{numeric}");
}

#[test]
fn statements_that_cannot_be_checked_are_errors_that_say_why() {
    let unknown = limit::verify::<TippeTop, GlidingHst>("beta = -l / R, R -> 0").unwrap_err();
    assert!(
        matches!(&unknown, ReductionError::UnknownName { name, .. } if name == "beta"),
        "{unknown}"
    );
    let symbol = limit::verify::<TippeTop, GlidingHst>("alpha = -k / R, R -> 0").unwrap_err();
    assert!(symbol.to_string().contains('k'), "{symbol}");
    let unmapped = limit::verify::<TippeTop, GlidingHst>("R -> 0").unwrap_err();
    assert!(
        matches!(&unmapped, ReductionError::Unmapped { parameter, .. } if parameter == "alpha"),
        "{unmapped}"
    );
    let coordinates = limit::verify::<TippeTop, EccentricCylinder>("I1 = I, I3 = I").unwrap_err();
    assert!(
        matches!(coordinates, ReductionError::DifferentCoordinates { .. }),
        "{coordinates}"
    );
    // alpha R = -l / R: the contact vector grows like 1/R
    let diverges = limit::verify::<TippeTop, GlidingHst>("alpha = -l / R^2, R -> 0").unwrap_err();
    assert!(
        matches!(diverges, ReductionError::Diverges { order, .. } if order < 0),
        "{diverges}"
    );
    for bad in [
        "alpha = , R -> 0",
        "R -> 1",
        "alpha = -l / R, R -> 0, l -> 0",
    ] {
        let error = limit::verify::<TippeTop, GlidingHst>(bad).unwrap_err();
        assert!(matches!(error, ReductionError::Syntax(_)), "{bad}: {error}");
    }
    let numeric = limit::verify_numerically::<TippeTop, GlidingHst>(
        "beta = 1, R -> 0",
        &gliding_top(),
        &NumericOptions::default(),
    )
    .unwrap_err();
    assert!(
        matches!(numeric, ReductionError::UnknownName { .. }),
        "{numeric}"
    );
}
