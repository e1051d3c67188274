//! The evaluator on toy bodies ([`mock`]): the answers, line by line.

mod mock;

use std::io;

use serde_json::Value;

use super::*;
use mock::{Mock, Toy};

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
        "{\"error\":\"line 1: not UTF-8 text from byte 1 (0xFF) on\"}\n"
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
    // Flushed after each line: the second line's write fails, and the
    // third line is not read.
    let input = format!("{GOOD}\n{GOOD}\n{GOOD}\n");
    let output = Failing {
        room: 1,
        kind: io::ErrorKind::BrokenPipe,
    };
    let summary =
        eval_stream_with(Some(Mock::Toy), input.as_bytes(), output, Flush::EachLine).unwrap();
    assert_eq!(
        summary,
        EvalSummary {
            answered: 1,
            bad: 0,
            output_closed: true
        }
    );
    // Flushed before reads: all the input is one buffer, answered, and the
    // one write fails at the end.
    let output = Failing {
        room: 0,
        kind: io::ErrorKind::BrokenPipe,
    };
    let summary = eval_stream(Some(Mock::Toy), input.as_bytes(), output).unwrap();
    assert_eq!(
        summary,
        EvalSummary {
            answered: 3,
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
/// A writer that counts its write calls.
#[derive(Default)]
struct Counting {
    writes: usize,
    bytes: Vec<u8>,
}

impl Write for &mut Counting {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.writes += 1;
        self.bytes.extend_from_slice(buf);
        Ok(buf.len())
    }
    fn flush(&mut self) -> io::Result<()> {
        Ok(())
    }
}

#[test]
fn answers_are_flushed_before_reads() {
    let input = format!("{GOOD}\n").repeat(100);
    // One buffer of input: one write at the end.
    let mut out = Counting::default();
    let summary = eval_stream(Some(Mock::Toy), input.as_bytes(), &mut out).unwrap();
    assert_eq!((summary.answered, out.writes), (100, 1));
    // Input in buffers of two lines: a write for each buffer used up.
    let reader = io::BufReader::with_capacity(2 * (GOOD.len() + 1), input.as_bytes());
    let mut out = Counting::default();
    eval_stream(Some(Mock::Toy), reader, &mut out).unwrap();
    assert_eq!(out.writes, 50);
    // A terminal: a write per line.
    let mut out = Counting::default();
    eval_stream_with(Some(Mock::Toy), input.as_bytes(), &mut out, Flush::EachLine).unwrap();
    assert_eq!(out.writes, 100);
    assert_eq!(out.bytes.iter().filter(|&&b| b == b'\n').count(), 100);
}

/// A reader that gives `text`, then fails.
struct FailingReader {
    text: io::Cursor<Vec<u8>>,
}

impl io::Read for FailingReader {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        match io::Read::read(&mut self.text, buf)? {
            0 => Err(io::Error::other("the disk is on fire")),
            n => Ok(n),
        }
    }
}

#[test]
fn a_read_error_comes_after_the_answers_so_far() {
    let input = io::BufReader::new(FailingReader {
        text: io::Cursor::new(format!("{GOOD}\n{GOOD}\n").into_bytes()),
    });
    let mut out = Counting::default();
    let error = eval_stream(Some(Mock::Toy), input, &mut out).unwrap_err();
    assert_eq!(error.to_string(), "the disk is on fire");
    assert_eq!(out.bytes.iter().filter(|&&b| b == b'\n').count(), 2);
}

#[test]
fn a_key_twice_is_an_error() {
    let state = r#""state": {"x": 1, "v": 1}"#;
    let params = r#""params": {"a": 1, "b": 1}"#;
    assert_eq!(
        error_of(&format!("{{{params}, {params}, {state}}}")),
        "line 1: duplicate key \"params\""
    );
    assert_eq!(
        error_of(&format!(
            r#"{{{params}, {state}, "body": "toy", "body": "other"}}"#
        )),
        "line 1: duplicate key \"body\""
    );
    assert_eq!(
        error_of(&format!(
            r#"{{"params": {{"a": 1, "b": 1, "a": 1}}, {state}}}"#
        )),
        "line 1: duplicate params key \"a\""
    );
    assert_eq!(
        error_of(&format!(
            r#"{{{params}, "state": {{"x": 1, "v": 1, "x": 2}}}}"#
        )),
        "line 1: duplicate state key \"x\""
    );
    // The same key written two ways.
    assert_eq!(
        error_of(&format!(
            r#"{{{params}, "state": {{"x": 1, "v": 1, "\u0078": 2}}}}"#
        )),
        "line 1: duplicate state key \"x\""
    );
    // A duplicate is found after the line is known to be JSON.
    let message = error_of(&format!("{{{params}, {params}, {state}"));
    assert!(message.starts_with("line 1: not JSON: "), "{message}");
}

#[test]
fn only_ascii_blank_lines_are_skipped() {
    let input = format!("{GOOD}\n \t\r\n\x0c\n\u{a0}\n\u{2028}\n\n{GOOD}\n");
    let (lines, summary) = run(Some(Mock::Toy), &input);
    assert_eq!(lines.len(), 5, "{lines:?}");
    for (line, number) in lines[1..4].iter().zip(3..) {
        let prefix = format!(r#"{{"error":"line {number}: not JSON: "#);
        assert!(line.starts_with(&prefix), "{line}");
    }
    assert_eq!(summary.bad, 3);
}

#[test]
fn a_byte_order_mark_is_named() {
    let input = format!("\u{feff}{GOOD}\n{GOOD}\n\u{feff}{GOOD}\n");
    let (lines, summary) = run(Some(Mock::Toy), &input);
    let bom = "starts with a UTF-8 byte-order mark (U+FEFF); remove it";
    assert_eq!(lines[0], error_line(1, bom));
    assert_eq!(lines[1], r#"{"z_sum":-2.0,"a_ratio":4.0}"#);
    assert_eq!(lines[2], error_line(3, bom));
    assert_eq!(summary.bad, 2);
}

#[test]
fn a_line_too_long_is_an_error() {
    let long = format!(r#"{{"params": "{}"}}"#, "x".repeat(MAX_LINE_BYTES));
    let (lines, summary) = run(Some(Mock::Toy), &format!("{long}\n{GOOD}"));
    assert_eq!(
        lines[0],
        r#"{"error":"line 1: longer than 1 MiB (1048576 bytes)"}"#
    );
    assert_eq!(lines[1], r#"{"z_sum":-2.0,"a_ratio":4.0}"#);
    assert_eq!(summary.bad, 1);
}

#[test]
fn long_keys_and_names_are_cut() {
    let key = "k".repeat(100_000);
    let cut = format!("\"{}...", "k".repeat(39));
    let state = r#""state": {"x": 1, "v": 1}"#;
    let params = r#""params": {"a": 1, "b": 1}"#;
    assert_eq!(
        error_of(&format!(
            r#"{{"params": {{"a": 1, "b": 1, "{key}": 1}}, {state}}}"#
        )),
        format!("line 1: unknown params key {cut}; expected one of a, b")
    );
    assert_eq!(
        error_of(&format!(r#"{{{params}, {state}, "{key}": 1}}"#)),
        format!("line 1: unknown key {cut}; expected one of params, state, body")
    );
    assert_eq!(
        error_of(&format!(r#"{{{params}, {state}, "body": "{key}"}}"#)),
        format!("line 1: unknown body {cut}; expected one of toy, other")
    );
    assert_eq!(
        error_of(&format!(
            r#"{{{params}, "state": {{"x": 1, "v": 1, "{key}": 1, "{key}": 2}}}}"#
        )),
        format!("line 1: duplicate state key {cut}")
    );
}
