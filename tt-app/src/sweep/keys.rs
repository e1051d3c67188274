//! The keys a sweep varies: a parameter of the body (`alpha`, `mu`, ...),
//! the derived ratio `gamma = I1/I3` of a body with both moments of inertia,
//! or an initial coordinate, written `init.NAME` (`init.omega3`) or, where
//! no parameter has that name, plain (`omega3`). Columns and the sweep's
//! definition use the canonical spelling: parameters plain, `gamma`, and
//! `init.NAME`.

use crate::sweep::body::SweepBody;

/// What a key varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    /// A parameter of the body.
    Param(&'static str),
    /// `gamma = I1/I3`: I3 keeps its value (given or default), I1 = gamma I3.
    Gamma,
    /// An initial coordinate.
    Init(&'static str),
}

impl Key {
    /// The canonical spelling.
    pub fn name(self) -> String {
        match self {
            Key::Param(name) => name.to_string(),
            Key::Gamma => "gamma".to_string(),
            Key::Init(name) => format!("init.{name}"),
        }
    }
}

/// Resolves `key` for `body`; a message listing the keys otherwise.
///
/// ```
/// use tt_app::registry::BodyName;
/// use tt_app::sweep::body::SweepBody;
/// use tt_app::sweep::keys::{resolve, Key};
/// let top = SweepBody::Builtin(BodyName::TippeTop);
/// assert_eq!(resolve(&top, "alpha"), Ok(Key::Param("alpha")));
/// assert_eq!(resolve(&top, "gamma"), Ok(Key::Gamma));
/// assert_eq!(resolve(&top, "omega3"), Ok(Key::Init("omega3")));
/// assert_eq!(resolve(&top, "init.theta"), Ok(Key::Init("theta")));
/// assert!(resolve(&top, "beta").unwrap_err().contains("unknown key"));
/// ```
pub fn resolve(body: &SweepBody, key: &str) -> Result<Key, String> {
    let (params, state) = (body.parameter_names(), body.state_names());
    if let Some(name) = key.strip_prefix("init.") {
        if let Some(found) = state.iter().find(|s| **s == name) {
            return Ok(Key::Init(found));
        }
    } else if let Some(found) = params.iter().find(|p| **p == key) {
        return Ok(Key::Param(found));
    } else if key == "gamma" && body.has_gamma() {
        return Ok(Key::Gamma);
    } else if let Some(found) = state.iter().find(|s| **s == key) {
        return Ok(Key::Init(found));
    }
    let mut known: Vec<String> = params.iter().map(|p| p.to_string()).collect();
    if body.has_gamma() {
        known.push("gamma".into());
    }
    known.extend(state.iter().map(|s| format!("init.{s}")));
    Err(format!(
        "unknown key {key:?} for {}; expected one of {}",
        body.name(),
        known.join(", ")
    ))
}
