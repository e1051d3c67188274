//! The contract between `tt eval`'s input and its output, as a check: one
//! answer per non-blank input line (blank: empty or only ASCII spaces, tabs
//! and carriage returns, and at most [`MAX_LINE_BYTES`] long), in order, each a JSON object of finite
//! numbers or `{"error": "line N: message"}` with the input line's number.
//! The property tests and the fuzz targets hold [`crate::eval::eval_stream`] to
//! it; a user can hold a recorded run to it too.

use serde_json::Value;

use crate::eval::MAX_LINE_BYTES;

/// One answer of a transcript.
#[derive(Debug, Clone, PartialEq)]
pub enum Answer {
    /// The outputs of a good line, by name (serde_json sorts the names).
    Outputs(serde_json::Map<String, Value>),
    /// The message of an error line, after its `line N: ` prefix.
    Error(String),
}

/// Checks that `output` answers `input` as `tt eval` promises (see the module
/// documentation); the answers with the numbers of the input lines they
/// answer, or what is wrong.
///
/// ```
/// use tt_app::transcript::{check, Answer};
/// let answers = check(b"{}\n\n", "{\"error\":\"line 1: no params\"}\n").unwrap();
/// assert_eq!(answers, vec![(1, Answer::Error("no params".into()))]);
/// assert!(check(b"{}\n", "").is_err());
/// assert!(check(b"x\n", "{\"error\":\"line 2: wrong number\"}\n").is_err());
/// ```
pub fn check(input: &[u8], output: &str) -> Result<Vec<(usize, Answer)>, String> {
    let numbers: Vec<usize> = input
        .split_inclusive(|&b| b == b'\n')
        .enumerate()
        .filter(|(_, line)| !is_blank(line))
        .map(|(i, _)| i + 1)
        .collect();
    let lines: Vec<&str> = output.lines().collect();
    if lines.len() != numbers.len() {
        return Err(format!(
            "{} answers to {} non-blank input lines",
            lines.len(),
            numbers.len()
        ));
    }
    numbers
        .into_iter()
        .zip(lines)
        .map(|(number, line)| Ok((number, answer(number, line)?)))
        .collect()
}

/// Whether the input line `line` (with its newline, if it has one) gets no
/// answer.
fn is_blank(line: &[u8]) -> bool {
    let text = line.strip_suffix(b"\n").unwrap_or(line);
    text.len() <= MAX_LINE_BYTES && text.iter().all(|b| matches!(b, b' ' | b'\t' | b'\r'))
}

/// The answer `line` to input line `number`, checked.
fn answer(number: usize, line: &str) -> Result<Answer, String> {
    let value: Value =
        serde_json::from_str(line).map_err(|e| format!("answer {line:?} is not JSON: {e}"))?;
    let Value::Object(object) = value else {
        return Err(format!("answer {line:?} is not a JSON object"));
    };
    match object.get("error") {
        Some(error) => {
            let prefix = format!("line {number}: ");
            let message = error
                .as_str()
                .and_then(|m| m.strip_prefix(&prefix))
                .filter(|m| !m.is_empty() && object.len() == 1)
                .ok_or_else(|| format!("answer {line:?} is not {{\"error\": \"{prefix}...\"}}"))?;
            Ok(Answer::Error(message.to_string()))
        }
        None => {
            if object.is_empty() {
                return Err(format!("answer {line:?} has no outputs"));
            }
            if let Some((name, v)) = object
                .iter()
                .find(|(_, v)| !v.as_f64().is_some_and(f64::is_finite))
            {
                return Err(format!(
                    "answer {line:?}: {name} = {v} is not a finite number"
                ));
            }
            Ok(Answer::Outputs(object))
        }
    }
}
