//! The defaults of `tt simulate`: each body's parameters and initial state,
//! and the merging of the `--param` / `--init` values with them.

use tt_model::analysis::{PAPER_I1_FRACTION, PAPER_I3_FRACTION, TippeTopAnalysis};

use crate::bodies::BodyName;
use crate::simulate::SimulateError;

/// The default parameters of `body`, as a function of the parameters given
/// so far (the moments of inertia default to the paper's fractions of
/// `m R^2` with the `m` and `R` in force).
pub(crate) fn default_parameter(
    body: BodyName,
    name: &str,
    given: &dyn Fn(&str) -> f64,
) -> Option<f64> {
    let m = || given("m");
    // the paper's top (tt_model's one copy of its values)
    let paper = TippeTopAnalysis::paper_top();
    Some(match (body, name) {
        // a uniform prolate spheroid, 2 by 3 cm, of 50 g
        (BodyName::SpinningEgg, "m") => 0.05,
        (BodyName::SpinningEgg, "a") => 0.02,
        (BodyName::SpinningEgg, "b") => 0.03,
        (BodyName::SpinningEgg, "h") => 0.0,
        (BodyName::SpinningEgg, "I1") => m() * (given("a").powi(2) + given("b").powi(2)) / 5.0,
        (BodyName::SpinningEgg, "I3") => 0.4 * m() * given("a").powi(2),
        // a uniform thin disk of 4 cm radius and 100 g
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "m") => 0.1,
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "R") => 0.04,
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "I1") => 0.25 * m() * given("R").powi(2),
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "I3") => 0.5 * m() * given("R").powi(2),
        (_, "m") => paper.m,
        (_, "g") => paper.g,
        (_, "mu") => paper.mu,
        (BodyName::TippeTop | BodyName::RollingTippeTop | BodyName::EccentricCylinder, "R") => {
            paper.R
        }
        (BodyName::TippeTop | BodyName::RollingTippeTop | BodyName::EccentricCylinder, "alpha") => {
            paper.alpha
        }
        (BodyName::TippeTop | BodyName::RollingTippeTop, "I1") => {
            PAPER_I1_FRACTION * m() * given("R") * given("R")
        }
        (BodyName::TippeTop | BodyName::RollingTippeTop, "I3") => {
            PAPER_I3_FRACTION * m() * given("R") * given("R")
        }
        (BodyName::GlidingHst, "l") => paper.R,
        (BodyName::GlidingHst, "I1") => PAPER_I1_FRACTION * m() * given("l") * given("l"),
        (BodyName::GlidingHst, "I3") => PAPER_I3_FRACTION * m() * given("l") * given("l"),
        (BodyName::EccentricCylinder, "I") => PAPER_I3_FRACTION * m() * given("R") * given("R"),
        _ => return None,
    })
}

/// The default initial value of a state coordinate (given the others): the
/// paper's tippe top at theta = 0.1 spinning at 155 rad/s; the egg lying
/// near its side (theta = 1.4) spun about the vertical at 80 rad/s, fast
/// enough to rise; the disks tilted by 1 rad, rolling at 20 rad/s about their axis.
pub(crate) fn default_initial(body: BodyName, name: &str, given: &dyn Fn(&str) -> f64) -> f64 {
    match (body, name) {
        (BodyName::SpinningEgg, "theta") => 1.4,
        (BodyName::SpinningEgg, "phi_dot") => 80.0,
        (BodyName::SpinningEgg, "omega3") => given("phi_dot") * given("theta").cos(),
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "theta") => 1.0,
        (BodyName::EulerDisk | BodyName::EulerDiskGliding, "omega3") => 20.0,
        _ => generic_initial(name),
    }
}

/// The default initial value of a state coordinate of a body without
/// defaults of its own (a body file's): the paper's tippe top's, theta = 0.1
/// and omega3 = 155 rad/s, everything else 0.
pub(crate) fn generic_initial(name: &str) -> f64 {
    match name {
        "theta" => 0.1,
        "omega3" => 155.0,
        _ => 0.0,
    }
}

/// A default value: `default(name, given)` with `given` giving the values
/// of the other keys, explicit or default.
type Default<'a> = &'a dyn Fn(&str, &dyn Fn(&str) -> f64) -> Option<f64>;

/// The values for `names`: the `given` ones, the defaults for the others.
/// `what` names the flag in messages.
pub(crate) fn values(
    names: &'static [&'static str],
    given: &[(String, f64)],
    what: &str,
    body: &str,
    default: Default<'_>,
) -> Result<Vec<(&'static str, f64)>, SimulateError> {
    if let Some((key, _)) = given.iter().find(|(key, _)| !names.contains(&key.as_str())) {
        return Err(SimulateError::Usage(format!(
            "unknown {what} key {key:?} for {body}; expected one of {}",
            names.join(", ")
        )));
    }
    let explicit = |name: &str| {
        given
            .iter()
            .rev()
            .find(|(key, _)| key == name)
            .map(|(_, v)| *v)
    };
    // Defaults may depend on other parameters (given or default, one level).
    let lookup = |name: &str| {
        explicit(name)
            .or_else(|| default(name, &|_| f64::NAN))
            .unwrap_or(f64::NAN)
    };
    names
        .iter()
        .map(|name| {
            let value = explicit(name)
                .or_else(|| default(name, &lookup))
                .ok_or_else(|| {
                    SimulateError::Usage(format!(
                        "{what} {name} has no default for {body}; pass --{what} {name}=VALUE"
                    ))
                })?;
            Ok((*name, value))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use tt_model::{ContactBody, TippeTop};

    #[test]
    fn tippe_top_defaults_are_the_papers() {
        let parameters = values(
            TippeTop::PARAMETERS,
            &[],
            "param",
            BodyName::TippeTop.name(),
            &|n, g| default_parameter(BodyName::TippeTop, n, g),
        )
        .unwrap();
        let get = |name: &str| parameters.iter().find(|(n, _)| *n == name).unwrap().1;
        assert_eq!(get("m"), 0.02);
        assert_eq!(get("R"), 0.02);
        assert_eq!(get("alpha"), 0.3);
        assert_eq!(get("mu"), 0.3);
        assert_eq!(get("g"), 9.81);
        assert!((get("I1") - 235.0 / 625.0 * 0.02 * 0.0004).abs() < 1e-20);
        assert!((get("I3") - 0.4 * 0.02 * 0.0004).abs() < 1e-20);
    }

    #[test]
    fn inertia_follows_the_given_mass_and_radius() {
        let given = [("m".to_string(), 0.1), ("R".to_string(), 0.03)];
        let parameters = values(
            TippeTop::PARAMETERS,
            &given,
            "param",
            BodyName::TippeTop.name(),
            &|n, g| default_parameter(BodyName::TippeTop, n, g),
        )
        .unwrap();
        let get = |name: &str| parameters.iter().find(|(n, _)| *n == name).unwrap().1;
        assert!((get("I3") - 0.4 * 0.1 * 0.0009).abs() < 1e-18);
    }

    #[test]
    fn unknown_keys_are_named() {
        let given = [("mass".to_string(), 1.0)];
        let error = values(
            TippeTop::PARAMETERS,
            &given,
            "param",
            BodyName::TippeTop.name(),
            &|n, g| default_parameter(BodyName::TippeTop, n, g),
        )
        .unwrap_err();
        assert_eq!(
            error,
            SimulateError::Usage(
                "unknown param key \"mass\" for tippe-top; expected one of m, g, R, alpha, I1, I3, mu"
                    .into()
            )
        );
        assert_eq!(error.exit_code(), 2);
    }

    #[test]
    fn every_body_has_defaults() {
        for body in BodyName::ALL {
            let names = body.parameter_names();
            let parameters = values(names, &[], "param", body.name(), &|n, g| {
                default_parameter(body, n, g)
            })
            .unwrap();
            assert!(
                parameters.iter().all(|(_, v)| v.is_finite() && *v >= 0.0),
                "{parameters:?}"
            );
        }
    }
}
