//! `tt bodies` and `tt describe --body NAME`: what the built-in bodies are,
//! their parameters with units and defaults, their state and outputs, what
//! the engine proves conserved, and the description they were derived from.

use clap::ValueEnum;
use tt_model::ContactBody;

use crate::bodies::BodyName;
use crate::output::number::shortest;
use crate::simulate::defaults::{default_initial, default_parameter, values};

/// The SI unit of a parameter of the built-in bodies, by its name.
fn unit(name: &str) -> &'static str {
    match name {
        "m" => "kg",
        "g" => "m/s^2",
        "R" | "l" | "a" | "b" | "h" => "m",
        "alpha" => "1 (the centre of mass is alpha R from the centre)",
        "I1" | "I3" | "I" => "kg m^2",
        "mu" => "s/m (viscous: the friction force is -mu g_n v_A)",
        _ => "",
    }
}

/// The one-line description of `body` (its `--body` help).
fn summary(body: BodyName) -> String {
    body.to_possible_value()
        .and_then(|v| v.get_help().map(|h| h.to_string()))
        .unwrap_or_default()
}

/// `tt bodies`: one line per built-in body.
pub fn bodies() -> String {
    let mut text = String::new();
    for body in BodyName::ALL {
        text.push_str(&format!("{:20} {}\n", body.name(), summary(body)));
    }
    text.push_str("(tt describe --body NAME for the parameters, state and outputs of one)\n");
    text
}

/// What `tt describe` says of a built-in body, as data.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyInfo {
    /// The body's name (`--body`).
    pub name: &'static str,
    /// The one-line description.
    pub summary: String,
    /// Each parameter: its name, its default (`None` if it has none) and its SI unit.
    pub parameters: Vec<(&'static str, Option<f64>, &'static str)>,
    /// The state coordinates (rad, rad/s, m/s) with their default initial values.
    pub state: Vec<(&'static str, f64)>,
    /// The outputs of `tt eval`, in order.
    pub outputs: &'static [&'static str],
    /// The quantities the engine proves conserved, or why they were not derived.
    pub conserved: Result<Vec<String>, String>,
    /// The description the body was derived from, its entries separated by `; `.
    pub description: &'static str,
}

/// What `tt describe --body NAME` shows, as data.
///
/// ```
/// use tt::bodies::BodyName;
/// let info = tt::describe::body_info(BodyName::TippeTop);
/// assert_eq!(info.parameters[0], ("m", Some(0.02), "kg"));
/// assert_eq!(info.state[0], ("theta", 0.1));
/// ```
pub fn body_info(body: BodyName) -> BodyInfo {
    match body {
        BodyName::TippeTop => info_of::<tt_model::TippeTop>(body),
        BodyName::GlidingHst => info_of::<tt_model::GlidingHst>(body),
        BodyName::EccentricCylinder => info_of::<tt_model::EccentricCylinder>(body),
        BodyName::RollingTippeTop => info_of::<tt_model::RollingTippeTop>(body),
        BodyName::SpinningEgg => info_of::<tt_model::SpinningEgg>(body),
        BodyName::EulerDisk => info_of::<tt_model::EulerDisk>(body),
        BodyName::EulerDiskGliding => info_of::<tt_model::EulerDiskGliding>(body),
    }
}

/// The information of the body `B` named `body`.
fn info_of<B: ContactBody>(body: BodyName) -> BodyInfo {
    let defaults = values(B::PARAMETERS, &[], "param", body.name(), &|name, given| {
        default_parameter(body, name, given)
    })
    .unwrap_or_default();
    let parameters = B::PARAMETERS
        .iter()
        .map(|name| {
            let default = defaults.iter().find(|(n, _)| n == name).map(|(_, v)| *v);
            (*name, default, unit(name))
        })
        .collect();
    let state = values(B::STATE, &[], "init", body.name(), &|name, given| {
        Some(default_initial(body, name, given))
    })
    .unwrap_or_default();
    BodyInfo {
        name: body.name(),
        summary: summary(body),
        parameters,
        state,
        outputs: B::OUTPUTS,
        conserved: tt_model::limit::conserved_quantities::<B>()
            .map(|names| names.into_iter().map(|n| n.to_string()).collect())
            .map_err(|e| e.to_string()),
        description: B::description(),
    }
}

/// `tt describe --body NAME`.
pub fn describe(body: BodyName) -> String {
    let info = body_info(body);
    let mut lines = vec![format!("{}: {}", info.name, info.summary)];
    lines.push(String::new());
    lines.push("parameters (--param KEY=VALUE; the default, the unit):".into());
    let width = info
        .parameters
        .iter()
        .map(|(p, _, _)| p.len())
        .max()
        .unwrap_or(1);
    for (name, default, unit) in &info.parameters {
        let default = default.and_then(shortest).unwrap_or_else(|| "-".into());
        lines.push(format!("  {name:width$}  {default:12}  {unit}"));
    }
    lines.push(String::new());
    let state: Vec<String> = info
        .state
        .iter()
        .map(|(n, v)| format!("{n} = {}", shortest(*v).unwrap_or_default()))
        .collect();
    lines.push(format!(
        "state (--init KEY=VALUE; rad, rad/s, m/s), default: {}",
        state.join(", ")
    ));
    lines.push(format!(
        "outputs (tt eval, the CSV/JSON of tt simulate): {}",
        info.outputs.join(", ")
    ));
    lines.push(match &info.conserved {
        Ok(names) if names.is_empty() => "proven conserved: none".into(),
        Ok(names) => format!(
            "proven conserved (by the engine, exactly): {}",
            names.join(", ")
        ),
        Err(e) => format!("proven conserved: not derived ({e})"),
    });
    lines.push(String::new());
    lines.push("description (#[body(...)], as the engine read it):".into());
    for entry in info.description.split("; ") {
        lines.push(format!("  {entry}"));
    }
    let mut text = lines.join("\n");
    text.push('\n');
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_body_is_listed_and_described() {
        let list = bodies();
        for body in BodyName::ALL {
            assert!(list.contains(body.name()), "{list}");
            let text = describe(body);
            assert!(text.starts_with(body.name()), "{text}");
            assert!(text.contains("parameters"), "{text}");
            assert!(!text.contains("not derived"), "{text}");
        }
    }

    #[test]
    fn the_tippe_top_shows_its_defaults_units_and_invariants() {
        let text = describe(BodyName::TippeTop);
        assert!(text.contains("  mu     0.3 "), "{text}");
        assert!(text.contains("kg m^2"), "{text}");
        assert!(text.contains("theta = 0.1"), "{text}");
        assert!(text.contains("omega3 = 155"), "{text}");
        assert!(
            text.contains("proven conserved (by the engine, exactly): jellett"),
            "{text}"
        );
        assert!(text.contains("\n  contact = R*(alpha*e3 - ez)\n"), "{text}");
    }
}
