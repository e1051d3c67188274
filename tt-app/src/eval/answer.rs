//! The answer to a good line: a body's outputs as a JSON object.

use serde_json::Value;
use tt_model::{ContactBody, DomainCondition};

use super::request::{Request, parse_fields};
use super::text::quoted;

/// Answers `request` for the body `B`: the output object with the names of
/// [`ContactBody::OUTPUTS`] as keys, in that order, or an error message if the
/// request does not fit `B`, the state is outside the body's domain (the
/// condition named, as `tt simulate` names it) or an output is not finite
/// at that state.
pub fn answer<B: ContactBody>(request: &Request) -> Result<String, String> {
    let (body, state) = parse_fields::<B>(request)?;
    if let Some(message) = outside_domain(&body, &state) {
        return Err(message);
    }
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

/// The sentence for `state` outside the domain of `body`, if it is.
pub fn outside_domain<B: ContactBody>(body: &B, state: &[f64]) -> Option<String> {
    if B::DOMAIN.is_empty() {
        return None;
    }
    let mut values = vec![0.0; B::DOMAIN.len()];
    body.domain(state, &mut values);
    DomainCondition::first_violated(B::DOMAIN, &values).map(DomainCondition::outside)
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
