//! End-to-end tests of `tt eval`: the real binary on the three real bodies.

use std::io::Write;
use std::process::{Command, Output, Stdio};

use serde_json::Value;
use tt_model::{ContactBody, EccentricCylinder, GlidingHst, TippeTop};

/// Runs `tt` with `args`, `input` on stdin.
fn tt(args: &[&str], input: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_tt"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start tt");
    let mut stdin = child.stdin.take().expect("stdin is piped");
    // Write from another thread so that a large output cannot deadlock.
    let input = input.to_string();
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(input.as_bytes());
    });
    let output = child.wait_with_output().expect("wait for tt");
    writer.join().expect("writer thread");
    output
}

/// The stdout lines of `output`.
fn lines(output: &Output) -> Vec<String> {
    String::from_utf8(output.stdout.clone())
        .expect("stdout is UTF-8")
        .lines()
        .map(str::to_string)
        .collect()
}

const TIPPE_TOP_PARAMS: &str = r#""params": {"m": 0.02, "g": 9.81, "R": 0.02, "alpha": 0.3, "I1": 0.0000030080, "I3": 0.0000032, "mu": 0.3}"#;
const TIPPE_TOP_STATE: &str = r#""state": {"theta": 0.1, "theta_dot": 0.5, "phi_dot": 2.0, "omega3": 150.0, "nu_x": 0.01, "nu_y": -0.02}"#;
const GLIDING_HST_PARAMS: &str = r#""params": {"m": 0.02, "g": 9.81, "l": 0.02, "I1": 0.0000030080, "I3": 0.0000032, "mu": 0.3}"#;
const GLIDING_HST_STATE: &str = r#""state": {"theta": 0.5, "theta_dot": 0.2, "phi_dot": 3.0, "omega3": 120.0, "nu_x": 0.0, "nu_y": 0.01}"#;
const CYLINDER_PARAMS: &str =
    r#""params": {"m": 0.02, "g": 9.81, "R": 0.02, "alpha": 0.3, "I": 0.000004, "mu": 0.3}"#;
const CYLINDER_STATE: &str = r#""state": {"theta": 0.1, "theta_dot": 1.0, "nu_x": 0.01}"#;

/// A good input line for each body, and its output names.
fn good_lines() -> [(&'static str, String, &'static [&'static str]); 3] {
    [
        (
            "tippe-top",
            format!("{{{TIPPE_TOP_PARAMS}, {TIPPE_TOP_STATE}}}"),
            TippeTop::OUTPUTS,
        ),
        (
            "gliding-hst",
            format!("{{{GLIDING_HST_PARAMS}, {GLIDING_HST_STATE}}}"),
            GlidingHst::OUTPUTS,
        ),
        (
            "eccentric-cylinder",
            format!("{{{CYLINDER_PARAMS}, {CYLINDER_STATE}}}"),
            EccentricCylinder::OUTPUTS,
        ),
    ]
}

/// Checks that `line` is an object with exactly the keys `names`, in that
/// order, and finite numbers as values.
fn assert_outputs(line: &str, names: &[&str]) {
    let value: Value = serde_json::from_str(line).expect("output line is JSON");
    let object = value.as_object().expect("output line is an object");
    assert!(!object.contains_key("error"), "{line}");
    assert_eq!(object.len(), names.len(), "{line}");
    let mut from = 0;
    for name in names {
        let x = object
            .get(*name)
            .and_then(Value::as_f64)
            .unwrap_or_else(|| panic!("{name} missing or not a number in {line}"));
        assert!(x.is_finite(), "{name} = {x} in {line}");
        // The keys come in the order of OUTPUTS.
        let key = format!("{}:", Value::from(*name));
        let at = line[from..]
            .find(&key)
            .unwrap_or_else(|| panic!("{name} out of order in {line}"));
        from += at + key.len();
    }
}

/// The error message of the output line `line`.
fn error_of(line: &str) -> String {
    let value: Value = serde_json::from_str(line).expect("output line is JSON");
    value
        .get("error")
        .and_then(Value::as_str)
        .unwrap_or_else(|| panic!("not an error line: {line}"))
        .to_string()
}

#[test]
fn outputs_of_each_body_are_present_and_finite() {
    for (body, line, names) in good_lines() {
        let output = tt(&["eval", "--body", body], &format!("{line}\n"));
        assert_eq!(
            output.status.code(),
            Some(0),
            "{body}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        let lines = lines(&output);
        assert_eq!(lines.len(), 1, "{body}: {lines:?}");
        assert_outputs(&lines[0], names);
    }
}

#[test]
fn body_in_the_line_overrides_and_replaces_the_flag() {
    let input: String = good_lines()
        .iter()
        .map(|(body, line, _)| format!("{}, \"body\": \"{body}\"}}\n", &line[..line.len() - 1]))
        .collect();
    for args in [
        &["eval"][..],
        &["eval", "--body", "tippe-top"][..],
        &["eval", "--body", "eccentric-cylinder"][..],
    ] {
        let output = tt(args, &input);
        assert_eq!(output.status.code(), Some(0), "{args:?}");
        let lines = lines(&output);
        assert_eq!(lines.len(), 3, "{args:?}: {lines:?}");
        for ((_, _, names), line) in good_lines().iter().zip(&lines) {
            assert_outputs(line, names);
        }
    }
}

#[test]
fn mixed_good_and_bad_lines() {
    let good = format!("{{{TIPPE_TOP_PARAMS}, {TIPPE_TOP_STATE}}}");
    let singular = format!(
        "{{{TIPPE_TOP_PARAMS}, \"state\": {{\"theta\": 0, \"theta_dot\": 0, \"phi_dot\": 0, \"omega3\": 150, \"nu_x\": 0, \"nu_y\": 0}}}}"
    );
    let missing = format!(
        "{{{TIPPE_TOP_PARAMS}, \"state\": {{\"theta\": 0.1, \"theta_dot\": 0, \"phi_dot\": 0, \"nu_x\": 0, \"nu_y\": 0}}}}"
    );
    let unknown = format!("{{\"params\": {{\"mass\": 1}}, {TIPPE_TOP_STATE}}}");
    let string = good.replacen("0.3", "\"0.3\"", 1);
    let cylinder =
        format!("{{{CYLINDER_PARAMS}, {CYLINDER_STATE}, \"body\": \"eccentric-cylinder\"}}");
    let unknown_body = format!("{{{TIPPE_TOP_PARAMS}, {TIPPE_TOP_STATE}, \"body\": \"egg\"}}");
    let input = [
        good.as_str(),         // 1
        "",                    // 2: blank, skipped
        "{not json",           // 3
        "[1, 2, 3]",           // 4
        missing.as_str(),      // 5
        unknown.as_str(),      // 6
        string.as_str(),       // 7
        singular.as_str(),     // 8
        cylinder.as_str(),     // 9
        unknown_body.as_str(), // 10
        "{\"state\": {}}",     // 11
        good.as_str(),         // 12
    ]
    .join("\n");
    let output = tt(&["eval", "--body", "tippe-top"], &input);
    assert_eq!(output.status.code(), Some(2));
    let lines = lines(&output);
    assert_eq!(lines.len(), 11, "{lines:?}");
    assert_outputs(&lines[0], TippeTop::OUTPUTS);
    assert!(
        error_of(&lines[1]).starts_with("line 3: not JSON"),
        "{}",
        lines[1]
    );
    assert_eq!(
        error_of(&lines[2]),
        "line 4: not a JSON object (got an array)"
    );
    assert_eq!(error_of(&lines[3]), "line 5: missing state key \"omega3\"");
    assert_eq!(
        error_of(&lines[4]),
        format!(
            "line 6: unknown params key \"mass\"; expected one of {}",
            TippeTop::PARAMETERS.join(", ")
        )
    );
    assert!(
        error_of(&lines[5]).starts_with("line 7: params key \"alpha\" is not a number"),
        "{}",
        lines[5]
    );
    let singular = error_of(&lines[6]);
    assert!(
        singular.starts_with("line 8: the model is not defined at this state: ")
            && singular.ends_with(" is not finite"),
        "{singular}"
    );
    assert_outputs(&lines[7], EccentricCylinder::OUTPUTS);
    assert_eq!(
        error_of(&lines[8]),
        "line 10: unknown body \"egg\"; expected one of tippe-top, gliding-hst, eccentric-cylinder, rolling-tippe-top, spinning-egg, euler-disk, euler-disk-gliding"
    );
    assert_eq!(error_of(&lines[9]), "line 11: missing \"params\"");
    assert_outputs(&lines[10], TippeTop::OUTPUTS);
}

#[test]
fn no_body_anywhere_is_a_bad_line() {
    let (_, line, _) = &good_lines()[0];
    let output = tt(&["eval"], &format!("{line}\n"));
    assert_eq!(output.status.code(), Some(2));
    let lines = lines(&output);
    assert_eq!(lines.len(), 1);
    assert!(
        error_of(&lines[0]).starts_with("line 1: no body given"),
        "{lines:?}"
    );
}

#[test]
fn unknown_body_flag_is_a_usage_error() {
    let output = tt(&["eval", "--body", "wobbly-stone"], "");
    assert_eq!(output.status.code(), Some(2));
    assert!(output.stdout.is_empty());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("wobbly-stone"), "{stderr}");
    assert!(stderr.contains("tippe-top"), "{stderr}");
}

#[test]
fn empty_input_is_fine() {
    let output = tt(&["eval", "--body", "gliding-hst"], "\n\n");
    assert_eq!(output.status.code(), Some(0));
    assert!(output.stdout.is_empty());
}

#[test]
fn closed_stdout_ends_quietly() {
    let (_, line, _) = &good_lines()[0];
    let input = format!("{line}\n").repeat(20_000);
    let mut child = Command::new(env!("CARGO_BIN_EXE_tt"))
        .args(["eval", "--body", "tippe-top"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start tt");
    // Close the reading end at once: tt's writes then fail with a broken pipe.
    drop(child.stdout.take());
    let mut stdin = child.stdin.take().expect("stdin is piped");
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(input.as_bytes());
    });
    let output = child.wait_with_output().expect("wait for tt");
    writer.join().expect("writer thread");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert_eq!(output.status.code(), Some(0), "{stderr}");
}
