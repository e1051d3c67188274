//! `tt eval`: a body's outputs at states read as JSON lines.
//!
//! Every input line is one JSON object
//!
//! ```text
//! {"params": {"m": 0.02, ...}, "state": {"theta": 0.1, ...}, "body": "tippe-top"}
//! ```
//!
//! with the keys of `params` exactly [`ContactBody::PARAMETERS`], those of
//! `state` exactly [`ContactBody::STATE`], and `body` optional (it overrides
//! the command's `--body` for that line). Every non-blank input line gets one
//! output line, in input order: an object with [`ContactBody::OUTPUTS`] as keys,
//! in that order, or `{"error": "line N: ..."}` (N counts every input line,
//! blank ones included, from 1). Blank lines get no answer.
//!
//! Nothing here knows the concrete bodies: they come in through [`BodySet`],
//! which [`crate::bodies::BodyName`] implements for the real ones.

use std::collections::BTreeMap;
use std::io::{self, BufRead, Write};

use serde_json::value::RawValue;
use serde_json::Value;
use tt_model::ContactBody;

/// The keys an input line may have.
const LINE_KEYS: &[&str] = &["params", "state", "body"];

/// How many characters of an offending JSON value an error message quotes.
const SHOWN_CHARS: usize = 40;

/// A closed set of bodies that an input line can be evaluated for, chosen by
/// name (`--body` or the line's `"body"`).
pub trait BodySet: Copy {
    /// The accepted names, in the order that error messages list them.
    fn names() -> &'static [&'static str];

    /// The body called `name`, if there is one.
    fn from_name(name: &str) -> Option<Self>;

    /// Answers `request` for this body: the JSON object of the output line
    /// (no newline), or an error message without the `line N: ` prefix.
    /// Implementations dispatch to [`answer`] with the concrete body type.
    fn answer(self, request: &Request) -> Result<String, String>;
}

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

/// The members of a JSON object, each value kept as its JSON text.
type Fields = BTreeMap<String, Box<RawValue>>;

/// What [`eval_stream`] did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EvalSummary {
    /// Lines answered (written to the output), good and bad.
    pub answered: usize,
    /// Lines answered with an error.
    pub bad: usize,
    /// Whether the output was closed by its reader (a broken pipe) before the
    /// input was used up; reading stopped there.
    pub output_closed: bool,
}

impl EvalSummary {
    /// The process exit status for this run: 2 if any line was bad, else 0.
    pub fn exit_code(&self) -> u8 {
        if self.bad > 0 {
            2
        } else {
            0
        }
    }
}

/// Reads JSON lines from `input` and writes one answer line per non-blank
/// input line to `output` (see the module documentation).
///
/// `default_body` is the body for lines without a `"body"` key; with `None`
/// such lines are answered with an error. Bad lines do not stop the stream.
/// A broken pipe on `output` ends the run quietly (`Ok`, with
/// [`EvalSummary::output_closed`] set); other I/O errors are returned.
pub fn eval_stream<S: BodySet>(
    default_body: Option<S>,
    mut input: impl BufRead,
    mut output: impl Write,
) -> io::Result<EvalSummary> {
    let mut summary = EvalSummary::default();
    let mut bytes = Vec::new();
    let mut number = 0usize;
    loop {
        bytes.clear();
        if input.read_until(b'\n', &mut bytes)? == 0 {
            break;
        }
        number += 1;
        let reply = match std::str::from_utf8(&bytes) {
            Ok(text) if text.trim().is_empty() => continue,
            Ok(text) => evaluate_line(default_body, text),
            Err(_) => Err("not UTF-8 text".to_string()),
        };
        let mut line = reply.unwrap_or_else(|message| {
            summary.bad += 1;
            error_line(number, &message)
        });
        line.push('\n');
        if !write_quietly(&mut output, line.as_bytes())? {
            summary.output_closed = true;
            return Ok(summary);
        }
        summary.answered += 1;
    }
    match output.flush() {
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => summary.output_closed = true,
        other => other?,
    }
    Ok(summary)
}

/// Writes `bytes`; `Ok(false)` if the reader has gone (broken pipe).
fn write_quietly(output: &mut impl Write, bytes: &[u8]) -> io::Result<bool> {
    match output.write_all(bytes) {
        Ok(()) => Ok(true),
        Err(e) if e.kind() == io::ErrorKind::BrokenPipe => Ok(false),
        Err(e) => Err(e),
    }
}

/// The answer to one non-blank line: the output object or an error message.
fn evaluate_line<S: BodySet>(default_body: Option<S>, text: &str) -> Result<String, String> {
    let request = parse_request(text)?;
    let body = match &request.body {
        Some(name) => S::from_name(name).ok_or_else(|| {
            format!(
                "unknown body {}; expected one of {}",
                quoted(name),
                S::names().join(", ")
            )
        })?,
        None => default_body
            .ok_or_else(|| "no body given: pass --body or add a \"body\" key".to_string())?,
    };
    body.answer(&request)
}

/// The error line `{"error":"line N: message"}` (no newline).
pub fn error_line(number: usize, message: &str) -> String {
    format!(
        "{{\"error\":{}}}",
        quoted(&format!("line {number}: {message}"))
    )
}

/// Checks the shape of a line: a JSON object with `"params"` and `"state"`
/// objects, optionally a string `"body"`, and no other keys.
pub fn parse_request(line: &str) -> Result<Request, String> {
    let raw: Box<RawValue> = serde_json::from_str(line).map_err(|e| format!("not JSON: {e}"))?;
    let top = object(raw.get())
        .ok_or_else(|| format!("not a JSON object (got {})", kind(raw.get())))??;
    if let Some(key) = top.keys().find(|key| !LINE_KEYS.contains(&key.as_str())) {
        return Err(format!(
            "unknown key {}; expected one of {}",
            quoted(key),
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

/// The members of the JSON object `text`; `None` if `text` is another kind of
/// JSON value.
fn object(text: &str) -> Option<Result<Fields, String>> {
    text.trim_start()
        .starts_with('{')
        .then(|| serde_json::from_str(text).map_err(|e| format!("not JSON: {e}")))
}

/// The object `top[name]`, which must be there.
fn section(top: &Fields, name: &str) -> Result<Fields, String> {
    let raw = top.get(name).ok_or_else(|| format!("missing \"{name}\""))?;
    object(raw.get())
        .ok_or_else(|| format!("\"{name}\" is not an object (got {})", kind(raw.get())))?
}

/// The numbers `fields` gives for exactly the keys `names`, in that order;
/// `section` names the object in error messages.
fn values(section: &str, fields: &Fields, names: &[&str]) -> Result<Vec<f64>, String> {
    if let Some(key) = fields.keys().find(|key| !names.contains(&key.as_str())) {
        return Err(format!(
            "unknown {section} key {}; expected one of {}",
            quoted(key),
            names.join(", ")
        ));
    }
    names
        .iter()
        .map(|name| {
            let raw = fields
                .get(*name)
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

/// `s` as a JSON string literal, quotes and escapes included.
fn quoted(s: &str) -> String {
    Value::from(s).to_string()
}

/// The JSON text `text`, shortened for an error message.
fn shown(text: &str) -> String {
    match text.char_indices().nth(SHOWN_CHARS) {
        Some((end, _)) => format!("{}...", &text[..end]),
        None => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tt_model::ParameterError;

    /// A toy body: parameters `a, b`, state `x, v`; outputs `z_sum = a x + b v`
    /// and `a_ratio = a / x` (not finite at x = 0). The output names are not
    /// in alphabetical order, to check that the order is kept.
    #[derive(Debug, Clone, PartialEq)]
    struct Toy {
        a: f64,
        b: f64,
    }

    impl tt_model::PreparedBody for Toy {
        fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
            ContactBody::rhs(self, y, dydt)
        }
    }

    impl ContactBody for Toy {
        type Prepared = Toy;
        const PARAMETERS: &'static [&'static str] = &["a", "b"];
        const STATE: &'static [&'static str] = &["x", "v"];
        const RATES: &'static [&'static str] = &["x_dot", "v_dot"];
        const OUTPUTS: &'static [&'static str] = &["z_sum", "a_ratio"];

        fn from_parameters(values: &[f64]) -> Result<Self, ParameterError> {
            match values {
                [a, b] => Ok(Toy { a: *a, b: *b }),
                _ => Err(ParameterError::WrongCount {
                    expected: 2,
                    got: values.len(),
                }),
            }
        }
        fn parameters(&self) -> Vec<f64> {
            vec![self.a, self.b]
        }
        fn prepare(&self) -> Toy {
            self.clone()
        }
        fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
            dydt[0] = y[1];
            dydt[1] = -self.a * y[0];
        }
        fn outputs(&self, y: &[f64], out: &mut [f64]) {
            out[0] = self.a * y[0] + self.b * y[1];
            out[1] = self.a / y[0];
        }
        fn normal_force(&self, _y: &[f64]) -> f64 {
            self.b
        }
        fn normal_force_denominator(&self, _y: &[f64]) -> f64 {
            1.0
        }
        fn total_energy(&self, y: &[f64]) -> f64 {
            0.5 * (y[1] * y[1] + self.a * y[0] * y[0])
        }
        fn description() -> &'static str {
            "toy"
        }
    }

    /// A second toy: parameter `k`, state `q`, output `kq = k q`.
    #[derive(Debug, Clone, PartialEq)]
    struct Other {
        k: f64,
    }

    impl tt_model::PreparedBody for Other {
        fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
            ContactBody::rhs(self, y, dydt)
        }
    }

    impl ContactBody for Other {
        type Prepared = Other;
        const PARAMETERS: &'static [&'static str] = &["k"];
        const STATE: &'static [&'static str] = &["q"];
        const RATES: &'static [&'static str] = &["q_dot"];
        const OUTPUTS: &'static [&'static str] = &["kq"];

        fn from_parameters(values: &[f64]) -> Result<Self, ParameterError> {
            match values {
                [k] => Ok(Other { k: *k }),
                _ => Err(ParameterError::WrongCount {
                    expected: 1,
                    got: values.len(),
                }),
            }
        }
        fn parameters(&self) -> Vec<f64> {
            vec![self.k]
        }
        fn prepare(&self) -> Other {
            self.clone()
        }
        fn rhs(&self, _y: &[f64], dydt: &mut [f64]) {
            dydt[0] = self.k;
        }
        fn outputs(&self, y: &[f64], out: &mut [f64]) {
            out[0] = self.k * y[0];
        }
        fn normal_force(&self, _y: &[f64]) -> f64 {
            0.0
        }
        fn normal_force_denominator(&self, _y: &[f64]) -> f64 {
            1.0
        }
        fn total_energy(&self, _y: &[f64]) -> f64 {
            0.0
        }
        fn description() -> &'static str {
            "other"
        }
    }

    /// The bodies of the tests.
    #[derive(Debug, Clone, Copy, PartialEq)]
    enum Mock {
        Toy,
        Other,
    }

    impl BodySet for Mock {
        fn names() -> &'static [&'static str] {
            &["toy", "other"]
        }
        fn from_name(name: &str) -> Option<Self> {
            match name {
                "toy" => Some(Mock::Toy),
                "other" => Some(Mock::Other),
                _ => None,
            }
        }
        fn answer(self, request: &Request) -> Result<String, String> {
            match self {
                Mock::Toy => answer::<Toy>(request),
                Mock::Other => answer::<Other>(request),
            }
        }
    }

    const GOOD: &str = r#"{"params": {"a": 2, "b": 3}, "state": {"x": 0.5, "v": -1}}"#;

    /// Runs the evaluator on `input`: the output lines and the summary.
    fn run(default: Option<Mock>, input: &str) -> (Vec<String>, EvalSummary) {
        let mut out = Vec::new();
        let summary = eval_stream(default, input.as_bytes(), &mut out).expect("in-memory I/O");
        let text = String::from_utf8(out).expect("output is UTF-8");
        (text.lines().map(str::to_string).collect(), summary)
    }

    /// The error message of the single line `input` with the toy body.
    fn error_of(input: &str) -> String {
        let (lines, summary) = run(Some(Mock::Toy), input);
        assert_eq!(lines.len(), 1, "{lines:?}");
        assert_eq!(summary.bad, 1, "{lines:?}");
        let value: Value = serde_json::from_str(&lines[0]).expect("output is JSON");
        let object = value.as_object().expect("an object");
        assert_eq!(object.len(), 1, "{lines:?}");
        object["error"].as_str().expect("a string").to_string()
    }

    #[test]
    fn good_line_gives_outputs_in_order() {
        let (lines, summary) = run(Some(Mock::Toy), GOOD);
        assert_eq!(lines, [r#"{"z_sum":-2.0,"a_ratio":4.0}"#]);
        assert_eq!(
            summary,
            EvalSummary {
                answered: 1,
                bad: 0,
                output_closed: false
            }
        );
        assert_eq!(summary.exit_code(), 0);
    }

    #[test]
    fn numbers_round_trip() {
        let line = r#"{"params": {"a": 0.1, "b": 0}, "state": {"x": 3, "v": 0}}"#;
        let (lines, _) = run(Some(Mock::Toy), line);
        let value: Value = serde_json::from_str(&lines[0]).unwrap();
        assert_eq!(value["z_sum"].as_f64(), Some(0.1 * 3.0));
        assert_eq!(value["a_ratio"].as_f64(), Some(0.1 / 3.0));
    }

    #[test]
    fn parse_line_orders_state_and_ignores_key_order() {
        let line =
            r#"{"state": {"v": 7, "x": -0}, "body": "other", "params": {"b": 1E3, "a": 2.5e-3}}"#;
        let (toy, state) = parse_line::<Toy>(line).unwrap();
        assert_eq!(
            toy,
            Toy {
                a: 2.5e-3,
                b: 1000.0
            }
        );
        assert_eq!(state, [0.0, 7.0]);
        assert!(state[0].is_sign_negative());
    }

    #[test]
    fn not_json() {
        let message = error_of("{\"params\": ");
        assert!(message.starts_with("line 1: not JSON: "), "{message}");
        let message = error_of(&format!("{GOOD} trailing"));
        assert!(message.starts_with("line 1: not JSON: "), "{message}");
    }

    #[test]
    fn not_utf8() {
        let mut out = Vec::new();
        let summary = eval_stream(Some(Mock::Toy), &b"\xff\xfe\n"[..], &mut out).unwrap();
        assert_eq!(summary.bad, 1);
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "{\"error\":\"line 1: not UTF-8 text\"}\n"
        );
    }

    #[test]
    fn not_an_object() {
        assert_eq!(
            error_of("[1, 2]"),
            "line 1: not a JSON object (got an array)"
        );
        assert_eq!(error_of("3"), "line 1: not a JSON object (got a number)");
        assert_eq!(
            error_of("\"x\""),
            "line 1: not a JSON object (got a string)"
        );
        assert_eq!(error_of("null"), "line 1: not a JSON object (got null)");
    }

    #[test]
    fn missing_sections() {
        assert_eq!(
            error_of(r#"{"state": {"x": 1, "v": 1}}"#),
            "line 1: missing \"params\""
        );
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1}}"#),
            "line 1: missing \"state\""
        );
    }

    #[test]
    fn sections_not_objects() {
        assert_eq!(
            error_of(r#"{"params": [1, 2], "state": {"x": 1, "v": 1}}"#),
            "line 1: \"params\" is not an object (got an array)"
        );
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1}, "state": 5}"#),
            "line 1: \"state\" is not an object (got a number)"
        );
    }

    #[test]
    fn unknown_line_key() {
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1}, "state": {"x": 1, "v": 1}, "t": 0}"#),
            "line 1: unknown key \"t\"; expected one of params, state, body"
        );
    }

    #[test]
    fn missing_key() {
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1}, "state": {"x": 1}}"#),
            "line 1: missing state key \"v\""
        );
        assert_eq!(
            error_of(r#"{"params": {"b": 1}, "state": {"x": 1, "v": 1}}"#),
            "line 1: missing params key \"a\""
        );
    }

    #[test]
    fn unknown_key() {
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1, "mass": 1}, "state": {"x": 1, "v": 1}}"#),
            "line 1: unknown params key \"mass\"; expected one of a, b"
        );
        // A misspelt key is reported as unknown rather than as a missing one.
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1}, "state": {"X": 1, "v": 1}}"#),
            "line 1: unknown state key \"X\"; expected one of x, v"
        );
        // Odd characters in a key are escaped, not passed through.
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1, "q\"\n": 1}, "state": {"x": 1, "v": 1}}"#),
            "line 1: unknown params key \"q\\\"\\n\"; expected one of a, b"
        );
    }

    #[test]
    fn not_a_number() {
        assert_eq!(
            error_of(r#"{"params": {"a": "2", "b": 1}, "state": {"x": 1, "v": 1}}"#),
            "line 1: params key \"a\" is not a number (got \"2\")"
        );
        assert_eq!(
            error_of(r#"{"params": {"a": 2, "b": 1}, "state": {"x": null, "v": 1}}"#),
            "line 1: state key \"x\" is not a number (got null)"
        );
        assert_eq!(
            error_of(r#"{"params": {"a": 2, "b": [1]}, "state": {"x": 1, "v": 1}}"#),
            "line 1: params key \"b\" is not a number (got [1])"
        );
        assert_eq!(
            error_of(r#"{"params": {"a": 2, "b": 1}, "state": {"x": 1, "v": true}}"#),
            "line 1: state key \"v\" is not a number (got true)"
        );
        let long = format!(
            r#"{{"params": {{"a": "{}", "b": 1}}, "state": {{"x": 1, "v": 1}}}}"#,
            "é".repeat(100)
        );
        assert_eq!(
            error_of(&long),
            format!(
                "line 1: params key \"a\" is not a number (got \"{}...)",
                "é".repeat(39)
            )
        );
    }

    #[test]
    fn not_finite() {
        assert_eq!(
            error_of(r#"{"params": {"a": 1e400, "b": 1}, "state": {"x": 1, "v": 1}}"#),
            "line 1: params key \"a\" is not finite (got 1e400)"
        );
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1}, "state": {"x": 1, "v": -2E+999}}"#),
            "line 1: state key \"v\" is not finite (got -2E+999)"
        );
        // Underflow is fine: it is a (zero) number.
        let (lines, summary) = run(
            Some(Mock::Toy),
            r#"{"params": {"a": 1, "b": 1e-400}, "state": {"x": 1, "v": 1}}"#,
        );
        assert_eq!(summary.bad, 0, "{lines:?}");
    }

    #[test]
    fn output_not_finite() {
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1}, "state": {"x": 0, "v": 1}}"#),
            "line 1: the model is not defined at this state: a_ratio is not finite"
        );
        // 0/0 (NaN) as well as 1/0 (infinity).
        assert_eq!(
            error_of(r#"{"params": {"a": 0, "b": 1}, "state": {"x": 0, "v": 1}}"#),
            "line 1: the model is not defined at this state: a_ratio is not finite"
        );
    }

    #[test]
    fn body_from_the_line() {
        let other = r#"{"params": {"k": 2}, "state": {"q": 4}, "body": "other"}"#;
        let toy = r#"{"params": {"a": 2, "b": 3}, "state": {"x": 0.5, "v": -1}, "body": "toy"}"#;
        let input = format!("{other}\n{toy}\n");
        for default in [None, Some(Mock::Toy), Some(Mock::Other)] {
            let (lines, summary) = run(default, &input);
            assert_eq!(lines, [r#"{"kq":8.0}"#, r#"{"z_sum":-2.0,"a_ratio":4.0}"#]);
            assert_eq!(summary.bad, 0);
        }
    }

    #[test]
    fn the_line_body_is_checked_against_the_line() {
        // The line names "other" but gives the toy's keys.
        let line = r#"{"params": {"a": 2, "b": 3}, "state": {"x": 0.5, "v": -1}, "body": "other"}"#;
        assert_eq!(
            error_of(line),
            "line 1: unknown params key \"a\"; expected one of k"
        );
    }

    #[test]
    fn unknown_body_in_the_line() {
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1}, "state": {"x": 1, "v": 1}, "body": "top"}"#),
            "line 1: unknown body \"top\"; expected one of toy, other"
        );
        assert_eq!(
            error_of(r#"{"params": {"a": 1, "b": 1}, "state": {"x": 1, "v": 1}, "body": 3}"#),
            "line 1: \"body\" is not a string (got 3)"
        );
    }

    #[test]
    fn no_body_at_all() {
        let (lines, summary) = run(None, GOOD);
        assert_eq!(
            lines,
            [r#"{"error":"line 1: no body given: pass --body or add a \"body\" key"}"#]
        );
        assert_eq!(summary.exit_code(), 2);
    }

    #[test]
    fn mixed_lines_answered_in_place() {
        let input = [
            GOOD,
            "",
            "   \t",
            "not json",
            GOOD,
            r#"{"params": {"a": 1, "b": 1}, "state": {"x": 0, "v": 1}}"#,
            GOOD,
        ]
        .join("\n");
        let (lines, summary) = run(Some(Mock::Toy), &input);
        assert_eq!(lines.len(), 5, "{lines:?}");
        let good = r#"{"z_sum":-2.0,"a_ratio":4.0}"#;
        assert_eq!(lines[0], good);
        assert!(
            lines[1].starts_with(r#"{"error":"line 4: not JSON"#),
            "{}",
            lines[1]
        );
        assert_eq!(lines[2], good);
        assert!(
            lines[3].starts_with(r#"{"error":"line 6: the model"#),
            "{}",
            lines[3]
        );
        assert_eq!(lines[4], good);
        assert_eq!(
            summary,
            EvalSummary {
                answered: 5,
                bad: 2,
                output_closed: false
            }
        );
        assert_eq!(summary.exit_code(), 2);
    }

    #[test]
    fn line_endings() {
        // CRLF, and a last line without a newline.
        let (lines, summary) = run(Some(Mock::Toy), &format!("{GOOD}\r\n\r\n{GOOD}"));
        assert_eq!(lines.len(), 2);
        assert_eq!(summary.bad, 0);
    }

    #[test]
    fn empty_input() {
        let (lines, summary) = run(Some(Mock::Toy), "");
        assert!(lines.is_empty());
        assert_eq!(summary, EvalSummary::default());
        assert_eq!(summary.exit_code(), 0);
        let (lines, summary) = run(None, "\n\n  \n");
        assert!(lines.is_empty());
        assert_eq!(summary.exit_code(), 0);
    }

    #[test]
    fn exit_code() {
        let mut summary = EvalSummary {
            answered: 10,
            bad: 0,
            output_closed: false,
        };
        assert_eq!(summary.exit_code(), 0);
        summary.bad = 1;
        assert_eq!(summary.exit_code(), 2);
        summary.bad = 10;
        assert_eq!(summary.exit_code(), 2);
    }

    /// A writer that takes `room` writes, then fails with `kind`.
    struct Failing {
        room: usize,
        kind: io::ErrorKind,
    }

    impl Write for Failing {
        fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
            if self.room == 0 {
                return Err(io::Error::from(self.kind));
            }
            self.room -= 1;
            Ok(buf.len())
        }
        fn flush(&mut self) -> io::Result<()> {
            Ok(())
        }
    }

    #[test]
    fn broken_pipe_ends_quietly() {
        let input = format!("{GOOD}\n{GOOD}\n{GOOD}\n");
        let output = Failing {
            room: 1,
            kind: io::ErrorKind::BrokenPipe,
        };
        let summary = eval_stream(Some(Mock::Toy), input.as_bytes(), output).unwrap();
        assert_eq!(
            summary,
            EvalSummary {
                answered: 1,
                bad: 0,
                output_closed: true
            }
        );
    }

    #[test]
    fn other_write_errors_are_returned() {
        let output = Failing {
            room: 0,
            kind: io::ErrorKind::PermissionDenied,
        };
        let error = eval_stream(Some(Mock::Toy), GOOD.as_bytes(), output).unwrap_err();
        assert_eq!(error.kind(), io::ErrorKind::PermissionDenied);
    }

    #[test]
    fn output_object_escapes_and_keeps_order() {
        assert_eq!(
            output_object(&["b", "a\""], &[1.5, -0.0]),
            r#"{"b":1.5,"a\"":-0.0}"#
        );
        assert_eq!(output_object(&[], &[]), "{}");
    }

    #[test]
    fn error_line_is_json() {
        let line = error_line(7, "a \"quoted\"\nthing");
        let value: Value = serde_json::from_str(&line).unwrap();
        assert_eq!(value["error"], "line 7: a \"quoted\"\nthing");
    }
}
