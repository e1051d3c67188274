//! Constructing a body checks its parameters: every rule the physics implies
//! or the description requires gives a typed error naming the parameter, its
//! value and the rule.

use tt_model::{ContactBody, EccentricCylinder, GlidingHst, ParameterError, TippeTop};

/// The paper's tippe top's values, in `TippeTop::PARAMETERS` order.
const PAPER: [f64; 7] = [0.02, 9.81, 0.02, 0.3, 3.008e-6, 3.2e-6, 0.3];

fn with(index: usize, value: f64) -> Vec<f64> {
    let mut v = PAPER.to_vec();
    v[index] = value;
    v
}

fn broken_rule(values: &[f64]) -> (&'static str, f64, &'static str) {
    match TippeTop::from_parameters(values) {
        Err(ParameterError::Invalid {
            parameter,
            value,
            rule,
        }) => (parameter, value, rule),
        other => panic!("expected a broken rule for {values:?}, got {other:?}"),
    }
}

#[test]
fn the_papers_top_is_valid() {
    assert!(TippeTop::from_parameters(&PAPER).is_ok());
}

#[test]
fn each_rule_names_its_parameter() {
    assert_eq!(broken_rule(&with(0, -0.02)), ("m", -0.02, "m > 0"));
    assert_eq!(broken_rule(&with(1, 0.0)), ("g", 0.0, "g > 0"));
    assert_eq!(broken_rule(&with(2, -0.01)).0, "R");
    assert_eq!(broken_rule(&with(3, 1.0)), ("alpha", 1.0, "alpha < 1"));
    assert_eq!(broken_rule(&with(3, -0.1)), ("alpha", -0.1, "alpha >= 0"));
    assert_eq!(broken_rule(&with(4, 0.0)).0, "I1");
    assert_eq!(broken_rule(&with(6, -0.3)), ("mu", -0.3, "mu >= 0"));
    // the triangle inequality I3 <= 2 I1
    let (parameter, value, rule) = broken_rule(&with(5, 7.0e-6));
    assert_eq!((parameter, value), ("I3", 7.0e-6));
    assert!(rule.starts_with("I3 <= 2*I1"), "{rule}");
    // a value that is not a number
    assert_eq!(
        TippeTop::from_parameters(&with(2, f64::NAN))
            .map_err(|e| e.to_string())
            .err(),
        Some("the parameter R = NaN is not a finite number".to_string())
    );
}

#[test]
fn the_other_bodies_check_their_own_rules() {
    // gliding top: m, g, l, I1, I3, mu
    let e = GlidingHst::from_parameters(&[0.02, 9.81, -0.01, 1e-6, 1e-6, 0.3]).unwrap_err();
    assert!(
        matches!(e, ParameterError::Invalid { parameter: "l", .. }),
        "{e:?}"
    );
    // cylinder: m, g, R, alpha, I, mu
    let e = EccentricCylinder::from_parameters(&[0.1, 9.81, 0.05, 0.3, -1e-4, 0.3]).unwrap_err();
    assert!(
        matches!(e, ParameterError::Invalid { parameter: "I", .. }),
        "{e:?}"
    );
    assert!(EccentricCylinder::from_parameters(&[0.1, 9.81, 0.05, 0.3, 1e-4, 0.3]).is_ok());
    assert!(e.to_string().contains("I = -0.0001"), "{e}");
}
