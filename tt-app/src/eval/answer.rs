//! The answer to a good line: a body's outputs as a JSON object.

use serde_json::Value;
use tt_model::ContactBody;

use super::request::{Request, parse_fields};
use super::text::quoted;

/// Answers `request` for the body `B`: the output object with the names of
/// [`ContactBody::OUTPUTS`] as keys, in that order, or an error message if the
/// request does not fit `B` or an output is not finite at that state.
pub fn answer<B: ContactBody>(request: &Request) -> Result<String, String> {
    let (body, state) = parse_fields::<B>(request)?;
    let mut outputs = vec![0.0; B::OUTPUTS.len()];
    body.outputs(&state, &mut outputs);
    if let Some((name, _)) = B::OUTPUTS
        .iter()
        .zip(&outputs)
        .find(|(_, value)| !value.is_finite())
    {
        return Err(format!(
            "the model is not defined at this state: {name} is not finite"
        ));
    }
    Ok(output_object(B::OUTPUTS, &outputs))
}

/// The JSON object `{"name": value, ...}` with the keys in the given order.
/// Non-finite values (which JSON cannot hold) come out as `null`.
pub fn output_object(names: &[&str], values: &[f64]) -> String {
    let members: Vec<String> = names
        .iter()
        .zip(values)
        .map(|(name, value)| format!("{}:{}", quoted(name), Value::from(*value)))
        .collect();
    format!("{{{}}}", members.join(","))
}
