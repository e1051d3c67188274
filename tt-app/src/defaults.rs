//! The merging of the given parameters and initial values (`--param` /
//! `--init`, Python's `params` / `init`) with a body's defaults (a built-in
//! body's come from its [`registry`] entry, a body file's from the file),
//! and the initial state of a body without defaults of its own; shared by
//! runs, sweeps, `tt eval`'s tables and the figures. A message is a usage
//! error's.

use crate::registry::{self, Defaults};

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

/// The default initial value of the coordinate `name` of a body file's
/// body: the file's `init = (...)` where it has one (a coordinate it does
/// not list starts at 0), else [`generic_initial`].
pub(crate) fn file_initial(initial: &[tt_description::file::InitialValue], name: &str) -> f64 {
    if initial.is_empty() {
        generic_initial(name)
    } else {
        initial
            .iter()
            .find(|v| v.name == name)
            .map_or(0.0, |v| v.value)
    }
}

/// The values for `names`: the `given` ones, the defaults for the others.
/// `what` names the flag in messages.
pub(crate) fn values(
    names: &'static [&'static str],
    given: &[(String, f64)],
    what: &str,
    body: &str,
    default: Defaults<'_>,
) -> Result<Vec<(&'static str, f64)>, String> {
    if let Some((key, _)) = given.iter().find(|(key, _)| !names.contains(&key.as_str())) {
        return Err(format!(
            "unknown {what} key {key:?} for {body}; expected one of {}",
            names.join(", ")
        ));
    }
    let explicit = |name: &str| {
        given
            .iter()
            .rev()
            .find(|(key, _)| key == name)
            .map(|(_, v)| *v)
    };
    // Defaults may depend on other parameters (given or default, one level).
    registry::resolve(names, &explicit, default).map_err(|name| {
        format!("{what} {name} has no default for {body}; pass --{what} {name}=VALUE")
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::registry::BodyName;
    use tt_model::{ContactBody, TippeTop};

    #[test]
    fn tippe_top_defaults_are_the_papers() {
        let parameters = values(
            TippeTop::PARAMETERS,
            &[],
            "param",
            BodyName::TippeTop.name(),
            &|n, g| BodyName::TippeTop.entry().default_parameter(n, g),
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
            &|n, g| BodyName::TippeTop.entry().default_parameter(n, g),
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
            &|n, g| BodyName::TippeTop.entry().default_parameter(n, g),
        )
        .unwrap_err();
        assert_eq!(
            error,
            "unknown param key \"mass\" for tippe-top; expected one of m, g, R, alpha, I1, I3, mu"
        );
    }

    #[test]
    fn every_body_has_defaults() {
        for body in BodyName::ALL {
            let names = body.parameter_names();
            let parameters = values(names, &[], "param", body.name(), &|n, g| {
                body.entry().default_parameter(n, g)
            })
            .unwrap();
            assert!(
                parameters.iter().all(|(_, v)| v.is_finite() && *v >= 0.0),
                "{parameters:?}"
            );
        }
    }
}
