//! `tt bodies` and `tt describe --body NAME`: what the built-in bodies are,
//! their parameters with units and defaults, their state and outputs, what
//! the engine proves conserved, and the description they were derived from.

use std::path::Path;

use tt_model::ContactBody;

use crate::body_file;
use crate::requests::{BodyRef, DescribeRequest};

use crate::output::number::shortest;
use crate::registry::BodyName;
use crate::registry::{self, BodyEntry, BodyVisitor};

/// `tt bodies`: one line per built-in body.
pub fn bodies() -> String {
    let mut text = String::new();
    for body in BodyName::ALL {
        text.push_str(&format!("{:20} {}\n", body.name(), body.entry().summary));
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
/// use tt_app::registry::BodyName;
/// let info = tt_app::describe::body_info(BodyName::TippeTop);
/// assert_eq!(info.parameters[0], ("m", Some(0.02), "kg"));
/// assert_eq!(info.state[0], ("theta", 0.1));
/// ```
pub fn body_info(body: BodyName) -> BodyInfo {
    registry::visit(body, Info)
}

/// [`body_info`] for the body's type.
struct Info;

impl BodyVisitor for Info {
    type Output = BodyInfo;
    fn visit<B: ContactBody>(self, entry: &'static BodyEntry) -> BodyInfo {
        let defaults = entry.default_parameters();
        let parameters = entry
            .parameters
            .iter()
            .map(|p| {
                let default = defaults.iter().find(|(n, _)| *n == p.name).map(|(_, v)| *v);
                (p.name, default, p.unit)
            })
            .collect();
        BodyInfo {
            name: entry.name,
            summary: entry.summary.to_string(),
            parameters,
            state: entry.default_state(B::STATE),
            outputs: B::OUTPUTS,
            conserved: tt_model::limit::conserved_quantities::<B>()
                .map(|names| names.into_iter().map(|n| n.to_string()).collect())
                .map_err(|e| e.to_string()),
            description: B::description(),
        }
    }
}

/// `tt describe`: the text to print, or the diagnostic (rendered) of a
/// body file that cannot be used.
pub fn describe_request(request: &DescribeRequest) -> Result<String, String> {
    match &request.body {
        BodyRef::Builtin(body) => Ok(describe(*body)),
        BodyRef::File(path) => {
            let file = body_file::load(path).map_err(|diagnostic| diagnostic.to_string())?;
            Ok(body_file::describe(&file, path).unwrap_or_default())
        }
        BodyRef::Loaded(loaded) => {
            let name = format!("<{}>", loaded.file.name);
            Ok(body_file::describe(&loaded.file, Path::new(&name)).unwrap_or_default())
        }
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
