//! Facts the registry's entries must agree with: the body types' own lists,
//! units, finite defaults, the paper's top, the names.

use std::collections::HashSet;
use std::str::FromStr;

use tt_model::analysis::TippeTopAnalysis;
use tt_model::{ContactBody, VectorForm};

use super::*;

/// What the dispatch says of a body: its type's lists, and whether it went
/// to `visit_vector`.
struct Facts;

impl BodyVisitor for Facts {
    type Output = (Names, bool, &'static BodyEntry);
    fn visit<B: ContactBody>(self, entry: &'static BodyEntry) -> Self::Output {
        (names_of_type::<B>(), false, entry)
    }
    fn visit_vector<B: VectorForm>(self, entry: &'static BodyEntry) -> Self::Output {
        (names_of_type::<B>(), true, entry)
    }
}

fn names_of_type<B: ContactBody>() -> Names {
    Names {
        parameters: B::PARAMETERS,
        state: B::STATE,
        outputs: B::OUTPUTS,
    }
}

#[test]
fn every_parameter_list_is_its_types_in_order() {
    for body in ALL {
        let (names, _, entry) = visit(body, Facts);
        let declared: Vec<&str> = entry.parameters.iter().map(|p| p.name).collect();
        assert_eq!(declared, names.parameters, "{}", entry.name);
        assert_eq!(names_of(body), names, "{}", entry.name);
    }
}

#[test]
fn every_initial_value_is_of_a_state_coordinate_once() {
    for body in ALL {
        let (names, _, entry) = visit(body, Facts);
        let mut seen = HashSet::new();
        for initial in entry.initial {
            assert!(
                names.state.contains(&initial.name),
                "{}: {} is not in {:?}",
                entry.name,
                initial.name,
                names.state
            );
            assert!(
                seen.insert(initial.name),
                "{}: {}",
                entry.name,
                initial.name
            );
        }
    }
}

#[test]
fn every_parameter_has_a_unit() {
    for body in ALL {
        let entry = entry(body);
        for parameter in entry.parameters {
            assert!(
                !parameter.unit.trim().is_empty(),
                "{}: {}",
                entry.name,
                parameter.name
            );
            assert_eq!(entry.unit(parameter.name), Some(parameter.unit));
        }
    }
}

#[test]
fn the_defaults_are_finite_and_make_the_body() {
    struct Build;
    impl BodyVisitor for Build {
        type Output = ();
        fn visit<B: ContactBody>(self, entry: &'static BodyEntry) {
            let parameters = entry.default_parameters();
            assert_eq!(parameters.len(), B::PARAMETERS.len(), "{}", entry.name);
            assert!(
                parameters.iter().all(|(_, v)| v.is_finite() && *v >= 0.0),
                "{}: {parameters:?}",
                entry.name
            );
            let numbers: Vec<f64> = parameters.iter().map(|(_, v)| *v).collect();
            assert!(B::from_parameters(&numbers).is_ok(), "{}", entry.name);
            let state = entry.default_state(B::STATE);
            assert_eq!(state.len(), B::STATE.len(), "{}", entry.name);
            assert!(state.iter().all(|(_, v)| v.is_finite()), "{state:?}");
        }
    }
    for body in ALL {
        visit(body, Build);
    }
}

#[test]
fn the_tippe_tops_defaults_are_the_papers_top() {
    let paper = TippeTopAnalysis::paper_top();
    let defaults = entry(BodyName::TippeTop).default_parameters();
    let numbers: Vec<f64> = defaults.iter().map(|(_, v)| *v).collect();
    let bits = |values: &[f64]| values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&numbers), bits(&paper.parameters()));
    // the inertia follows the m and R in force
    let given = |name: &str| match name {
        "m" => 0.1,
        "R" => 0.03,
        _ => f64::NAN,
    };
    let i3 = entry(BodyName::TippeTop).default_parameter("I3", &given);
    assert!((i3.unwrap() - 0.4 * 0.1 * 0.0009).abs() < 1e-18);
    let state = entry(BodyName::TippeTop).default_state(tt_model::TippeTop::STATE);
    assert_eq!(state[0], ("theta", 0.1));
    assert_eq!(state[3], ("omega3", 155.0));
}

#[test]
fn the_egg_spins_about_the_vertical() {
    let state = entry(BodyName::SpinningEgg).default_state(tt_model::SpinningEgg::STATE);
    let get = |name: &str| state.iter().find(|(n, _)| *n == name).unwrap().1;
    assert_eq!(get("omega3"), 80.0 * 1.4_f64.cos());
}

#[test]
fn the_forms_agree_with_the_dispatch() {
    for body in ALL {
        let (_, vector, entry) = visit(body, Facts);
        assert_eq!(entry.has_vector_form(), vector, "{}", entry.name);
        assert!(entry.euler.text.contains("theta_ddot = "), "{}", entry.name);
        assert!(entry.euler.latex.starts_with("\\begin{align*}"));
    }
    assert!(!entry(BodyName::EccentricCylinder).has_vector_form());
}

#[test]
fn names_are_unique_and_parse_back() {
    let mut seen = HashSet::new();
    assert_eq!(ALL.len(), names().len());
    for (body, name) in ALL.into_iter().zip(names()) {
        assert_eq!(entry(body).name, *name);
        assert_eq!(body.name(), *name);
        assert!(seen.insert(*name), "{name} twice");
        assert!(!entry(body).summary.is_empty());
        assert_eq!(find(name), Some(body));
        assert_eq!(BodyName::from_str(name), Ok(body));
    }
    let distinct: HashSet<BodyName> = ALL.into_iter().collect();
    assert_eq!(distinct.len(), ALL.len());
    assert_eq!(find("tippe_top"), None);
    assert!(BodyName::from_str("top").is_err());
}

#[test]
fn resolve_names_the_key_without_a_default() {
    let default = |name: &str, _: &dyn Fn(&str) -> f64| (name == "a").then_some(1.0);
    assert_eq!(resolve(&["a", "b"], &|_| None, &default), Err("b"));
    let explicit = |name: &str| (name == "b").then_some(2.0);
    assert_eq!(
        resolve(&["a", "b"], &explicit, &default),
        Ok(vec![("a", 1.0), ("b", 2.0)])
    );
}
