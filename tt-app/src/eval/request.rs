//! The shape of an input line: `{"params": {...}, "state": {...}, "body": NAME?}`,
//! each key at most once, and the numbers a body takes from it.

use serde_json::value::RawValue;
use tt_model::ContactBody;

use super::fields::Fields;
use super::text::{shown, shown_name};

/// The keys an input line may have.
const LINE_KEYS: &[&str] = &["params", "state", "body"];

/// One input line, checked for its shape but not yet against a body.
#[derive(Debug, Clone)]
pub struct Request {
    /// The line's `"body"`, if it has one.
    pub body: Option<String>,
    /// The members of `"params"`, each as its JSON text.
    params: Fields,
    /// The members of `"state"`, each as its JSON text.
    state: Fields,
}

/// Checks the shape of a line: a JSON object with `"params"` and `"state"`
/// objects, optionally a string `"body"`, no other keys, and no key twice
/// (in the line or in its `"params"` or `"state"`).
pub fn parse_request(line: &str) -> Result<Request, String> {
    let raw: Box<RawValue> = serde_json::from_str(line).map_err(|e| format!("not JSON: {e}"))?;
    let top = object(raw.get())
        .ok_or_else(|| format!("not a JSON object (got {})", kind(raw.get())))??;
    if let Some(key) = top.duplicate() {
        return Err(format!("duplicate key {}", shown_name(key)));
    }
    if let Some(key) = top.keys().find(|key| !LINE_KEYS.contains(&key.as_str())) {
        return Err(format!(
            "unknown key {}; expected one of {}",
            shown_name(key),
            LINE_KEYS.join(", ")
        ));
    }
    let params = section(&top, "params")?;
    let state = section(&top, "state")?;
    let body = match top.get("body") {
        None => None,
        Some(raw) => Some(
            serde_json::from_str::<String>(raw.get())
                .map_err(|_| format!("\"body\" is not a string (got {})", shown(raw.get())))?,
        ),
    };
    Ok(Request {
        body,
        params,
        state,
    })
}

/// Parses one line for the body `B`: the body made from `"params"` and the
/// state vector from `"state"`, in the order of [`ContactBody::STATE`].
/// A `"body"` key in the line is checked to be a string but otherwise ignored.
pub fn parse_line<B: ContactBody>(line: &str) -> Result<(B, Vec<f64>), String> {
    parse_request(line).and_then(|request| parse_fields::<B>(&request))
}

/// The body and the state vector that `request` gives for the body `B`.
pub fn parse_fields<B: ContactBody>(request: &Request) -> Result<(B, Vec<f64>), String> {
    let parameters = values("params", &request.params, B::PARAMETERS)?;
    let body = B::from_parameters(&parameters).map_err(|e| format!("bad parameters: {e}"))?;
    let state = values("state", &request.state, B::STATE)?;
    Ok((body, state))
}

/// The parameter values and the state vector that `request` gives for a body
/// with the parameters `params` and the state `state` (a body known only at
/// run time: a body file).
pub fn parse_values(
    request: &Request,
    params: &[&str],
    state: &[&str],
) -> Result<(Vec<f64>, Vec<f64>), String> {
    let parameters = values("params", &request.params, params)?;
    let state = values("state", &request.state, state)?;
    Ok((parameters, state))
}

/// The members of the JSON object `text`; `None` if `text` is another kind of
/// JSON value.
fn object(text: &str) -> Option<Result<Fields, String>> {
    text.trim_start()
        .starts_with('{')
        .then(|| serde_json::from_str(text).map_err(|e| format!("not JSON: {e}")))
}

/// The object `top[name]`, which must be there, with no key twice.
fn section(top: &Fields, name: &str) -> Result<Fields, String> {
    let raw = top.get(name).ok_or_else(|| format!("missing \"{name}\""))?;
    let fields = object(raw.get())
        .ok_or_else(|| format!("\"{name}\" is not an object (got {})", kind(raw.get())))??;
    match fields.duplicate() {
        Some(key) => Err(format!("duplicate {name} key {}", shown_name(key))),
        None => Ok(fields),
    }
}

/// The numbers `fields` gives for exactly the keys `names`, in that order;
/// `section` names the object in error messages.
fn values(section: &str, fields: &Fields, names: &[&str]) -> Result<Vec<f64>, String> {
    if let Some(key) = fields.keys().find(|key| !names.contains(&key.as_str())) {
        return Err(format!(
            "unknown {section} key {}; expected one of {}",
            shown_name(key),
            names.join(", ")
        ));
    }
    names
        .iter()
        .map(|name| {
            let raw = fields
                .get(name)
                .ok_or_else(|| format!("missing {section} key \"{name}\""))?;
            number(raw.get()).map_err(|why| format!("{section} key \"{name}\" {why}"))
        })
        .collect()
}

/// The finite number that the JSON value `text` is. The number is read from
/// its text (correctly rounded), so that one beyond the range of `f64` is
/// reported as not finite.
fn number(text: &str) -> Result<f64, String> {
    let text = text.trim();
    let looks_numeric = text.starts_with(|c: char| c == '-' || c.is_ascii_digit());
    let value: f64 = match text.parse() {
        Ok(value) if looks_numeric => value,
        _ => return Err(format!("is not a number (got {})", shown(text))),
    };
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("is not finite (got {})", shown(text)))
    }
}

/// What kind of JSON value `text` is, for error messages.
fn kind(text: &str) -> &'static str {
    match text.trim_start().chars().next() {
        Some('{') => "an object",
        Some('[') => "an array",
        Some('"') => "a string",
        Some('t' | 'f') => "a boolean",
        Some('n') => "null",
        _ => "a number",
    }
}
