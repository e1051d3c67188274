//! The reference right-hand sides shipped in `tests/data/rhs-cases.json`: an
//! independent derivation of the vector equations `m s̈ = F - m g ẑ`,
//! `dL/dt = a × F`, `F = g_n ẑ - μ g_n v_A` evaluated at random states, for the
//! tippe top (parameters `m, g, R, alpha, I1, I3, mu`) and for the gliding HST
//! (parameters `m, g, l, I1, I3, mu`). Not an equation of the paper: the data
//! the transcriptions of (ddth)–(nu_y) and (EOM_gHST_Euler_1)–(EOM_gHST_Euler_5)
//! are checked against.

use std::collections::BTreeMap;

use serde_json::Value;

use crate::{EulerRates, EulerState};

/// The shipped file, embedded at compile time.
const RHS_CASES: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/rhs-cases.json"
));

/// One reference case: parameters by the paper's names, a state, and the
/// right-hand side (with `g_n`) of the independent derivation at that state.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceCase {
    /// Parameter values keyed by name (`"m"`, `"g"`, `"R"`, `"alpha"`, `"I1"`,
    /// `"I3"`, `"mu"` for the TT; `"l"` in place of `"R"`, `"alpha"` for the HST).
    pub params: BTreeMap<String, f64>,
    /// The state the right-hand side was evaluated at.
    pub state: EulerState,
    /// The reference highest derivatives and normal force.
    pub rates: EulerRates,
}

/// The tippe-top cases (key `"tippe_top"`), reference values for (ddth)–(nu_y)
/// and (g_n_TT_euler).
pub fn tippe_top_cases() -> Vec<ReferenceCase> {
    cases("tippe_top")
}

/// The gliding-HST cases (key `"gliding_hst"`), reference values for
/// (EOM_gHST_Euler_1)–(EOM_gHST_Euler_5) and the gliding HST's `g_n`.
pub fn gliding_hst_cases() -> Vec<ReferenceCase> {
    cases("gliding_hst")
}

/// Parses the cases under `key`; panics with a message naming the defect if
/// the shipped file is malformed.
fn cases(key: &str) -> Vec<ReferenceCase> {
    let root: Value =
        serde_json::from_str(RHS_CASES).expect("tests/data/rhs-cases.json is not valid JSON");
    let list = root
        .get(key)
        .and_then(Value::as_array)
        .unwrap_or_else(|| panic!("tests/data/rhs-cases.json: no array \"{key}\""));
    list.iter()
        .enumerate()
        .map(|(i, case)| {
            let what = format!("tests/data/rhs-cases.json: {key}[{i}]");
            let params = object(case, "params", &what)
                .iter()
                .map(|(name, value)| {
                    let value = value
                        .as_f64()
                        .unwrap_or_else(|| panic!("{what}.params.{name} is not a number"));
                    (name.clone(), value)
                })
                .collect();
            let state = object(case, "state", &what);
            let state_what = format!("{what}.state");
            let rates = object(case, "rates", &what);
            let rates_what = format!("{what}.rates");
            ReferenceCase {
                params,
                state: EulerState {
                    theta: number(state, "theta", &state_what),
                    theta_dot: number(state, "theta_dot", &state_what),
                    phi_dot: number(state, "phi_dot", &state_what),
                    omega3: number(state, "omega3", &state_what),
                    nu_x: number(state, "nu_x", &state_what),
                    nu_y: number(state, "nu_y", &state_what),
                },
                rates: EulerRates {
                    theta_ddot: number(rates, "theta_ddot", &rates_what),
                    phi_ddot: number(rates, "phi_ddot", &rates_what),
                    omega3_dot: number(rates, "omega3_dot", &rates_what),
                    nu_x_dot: number(rates, "nu_x_dot", &rates_what),
                    nu_y_dot: number(rates, "nu_y_dot", &rates_what),
                    g_n: number(rates, "g_n", &rates_what),
                },
            }
        })
        .collect()
}

/// The object `case[key]`.
fn object<'a>(case: &'a Value, key: &str, what: &str) -> &'a serde_json::Map<String, Value> {
    case.get(key)
        .and_then(Value::as_object)
        .unwrap_or_else(|| panic!("{what}: no object \"{key}\""))
}

/// The number `obj[key]`.
fn number(obj: &serde_json::Map<String, Value>, key: &str, what: &str) -> f64 {
    obj.get(key)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{what}: no number \"{key}\""))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The file parses and every case has the parameters of its body.
    #[test]
    fn cases_parse() {
        let tt = tippe_top_cases();
        let hst = gliding_hst_cases();
        assert!(!tt.is_empty() && !hst.is_empty());
        for case in &tt {
            let names: Vec<&str> = case.params.keys().map(String::as_str).collect();
            assert_eq!(names, ["I1", "I3", "R", "alpha", "g", "m", "mu"]);
        }
        for case in &hst {
            let names: Vec<&str> = case.params.keys().map(String::as_str).collect();
            assert_eq!(names, ["I1", "I3", "g", "l", "m", "mu"]);
        }
    }
}
