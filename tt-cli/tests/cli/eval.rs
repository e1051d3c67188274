//! End-to-end tests of `tt eval`: the real binary on the three real bodies.

use std::io::{BufRead, BufReader, Write};
use std::process::{Child, Command, Output, Stdio};
use std::sync::mpsc;
use std::time::Duration;

use serde_json::Value;
use tt_model::{ContactBody, EccentricCylinder, GlidingHst, TippeTop};

/// A limit against a hang, never a measure of speed: an answer that has not
/// come within this on the slowest loaded machine is never coming.
const HANG: Duration = Duration::from_secs(600);

/// Runs `tt` with `args`, `input` on stdin.
fn tt(args: &[&str], input: &str) -> Output {
    tt_bytes(args, input.as_bytes().to_vec())
}

/// Runs `tt` with `args`, the bytes `input` on stdin.
fn tt_bytes(args: &[&str], input: Vec<u8>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_tt"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start tt");
    let mut stdin = child.stdin.take().expect("stdin is piped");
    // Write from another thread so that a large output cannot deadlock.
    let writer = std::thread::spawn(move || {
        let _ = stdin.write_all(&input);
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

/// The good tippe-top line.
fn good() -> String {
    format!("{{{TIPPE_TOP_PARAMS}, {TIPPE_TOP_STATE}}}")
}

/// The error messages of `output`'s lines, `None` for a good line.
fn errors(output: &Output) -> Vec<Option<String>> {
    lines(output)
        .iter()
        .map(|line| {
            let value: Value = serde_json::from_str(line).expect("output line is JSON");
            value
                .get("error")
                .and_then(Value::as_str)
                .map(str::to_string)
        })
        .collect()
}

#[test]
fn a_key_twice_is_a_bad_line() {
    let good = good();
    let state_with = |extra: &str| {
        format!(
            "{{{TIPPE_TOP_PARAMS}, \"state\": {{{extra}\"theta\": 0.1, \"theta_dot\": 0.5, \"phi_dot\": 2.0, \"omega3\": 150.0, \"nu_x\": 0.01, \"nu_y\": -0.02}}}}"
        )
    };
    let input = [
        format!("{{{TIPPE_TOP_PARAMS}, {TIPPE_TOP_PARAMS}, {TIPPE_TOP_STATE}}}"),
        format!("{{{TIPPE_TOP_PARAMS}, {TIPPE_TOP_STATE}, \"body\": \"tippe-top\", \"body\": \"gliding-hst\"}}"),
        state_with("\"theta\": 0.2, "),
        good.replacen("\"m\": 0.02", "\"m\": 0.02, \"m\": 0.03", 1),
        state_with("\"nu\\u005fx\": 0, "),
        good.clone(),
    ]
    .join("\n");
    let output = tt(&["eval", "--body", "tippe-top"], &input);
    assert_eq!(output.status.code(), Some(2));
    let errors = errors(&output);
    assert_eq!(
        errors[..5],
        [
            Some("line 1: duplicate key \"params\"".to_string()),
            Some("line 2: duplicate key \"body\"".to_string()),
            Some("line 3: duplicate state key \"theta\"".to_string()),
            Some("line 4: duplicate params key \"m\"".to_string()),
            Some("line 5: duplicate state key \"nu_x\"".to_string()),
        ]
    );
    assert_eq!(errors[5], None);
    assert_eq!(errors.len(), 6);
}

#[test]
fn only_ascii_blank_lines_go_unanswered() {
    let good = good();
    // Lines 2 and 6 are blank; 3, 4 and 5 hold other whitespace.
    let input = format!("{good}\n \t\r\n\x0c\n\u{a0}\n\u{2028}\n\n{good}\n");
    let output = tt(&["eval", "--body", "tippe-top"], &input);
    assert_eq!(output.status.code(), Some(2));
    let errors = errors(&output);
    assert_eq!(errors.len(), 5, "{errors:?}");
    assert_eq!((&errors[0], &errors[4]), (&None, &None));
    for (error, number) in errors[1..4].iter().zip(3..) {
        let error = error.as_deref().unwrap_or_default();
        assert!(
            error.starts_with(&format!("line {number}: not JSON: ")),
            "{error}"
        );
    }
}

#[test]
fn a_byte_order_mark_and_bad_utf8_are_named() {
    let good = good();
    let mut input = b"\xEF\xBB\xBF".to_vec();
    input.extend(format!("{good}\n{good}\n").bytes());
    input.extend(b"\xEF\xBB\xBF\n{\"params\": \"\xC3\x28\"}\n");
    input.extend(format!("{good}\n").bytes());
    let output = tt_bytes(&["eval", "--body", "tippe-top"], input);
    assert_eq!(output.status.code(), Some(2));
    let bom = "starts with a UTF-8 byte-order mark (U+FEFF); remove it";
    assert_eq!(
        errors(&output),
        [
            Some(format!("line 1: {bom}")),
            None,
            Some(format!("line 3: {bom}")),
            Some("line 4: not UTF-8 text from byte 13 (0xC3) on".to_string()),
            None,
        ]
    );
}

#[test]
fn a_line_over_1_mib_is_a_bad_line_and_the_next_is_read() {
    let good = good();
    // 5 MiB of one line that would be good JSON, between two good lines.
    let long = format!("{{\"params\": \"{}\"}}", "x".repeat(5 << 20));
    let input = format!("{good}\n{long}\n{good}\n");
    let output = tt(&["eval", "--body", "tippe-top"], &input);
    assert_eq!(output.status.code(), Some(2));
    assert_eq!(
        errors(&output),
        [
            None,
            Some("line 2: longer than 1 MiB (1048576 bytes)".to_string()),
            None,
        ]
    );
}

#[test]
fn long_keys_and_names_are_cut_in_messages() {
    let key = "k".repeat(1_000_000);
    let cut = format!("\"{}...", "k".repeat(39));
    let input = [
        format!("{{\"params\": {{\"{key}\": 1}}, {TIPPE_TOP_STATE}}}"),
        format!("{{{TIPPE_TOP_PARAMS}, {TIPPE_TOP_STATE}, \"body\": \"{key}\"}}"),
        format!("{{{TIPPE_TOP_PARAMS}, {TIPPE_TOP_STATE}, \"{key}\": 1}}"),
    ]
    .join("\n");
    let output = tt(&["eval", "--body", "tippe-top"], &input);
    assert!(output.stdout.len() < 1000, "{} bytes", output.stdout.len());
    let errors = errors(&output);
    assert_eq!(
        errors[0].as_deref(),
        Some(
            format!(
                "line 1: unknown params key {cut}; expected one of {}",
                TippeTop::PARAMETERS.join(", ")
            )
            .as_str()
        )
    );
    let body = errors[1].as_deref().unwrap_or_default();
    assert!(
        body.starts_with(&format!(
            "line 2: unknown body {cut}; expected one of tippe-top, "
        )),
        "{body}"
    );
    assert_eq!(
        errors[2].as_deref(),
        Some(format!("line 3: unknown key {cut}; expected one of params, state, body").as_str())
    );
}

/// Starts `tt eval --body tippe-top` with piped stdin and stdout, and a
/// thread that sends each stdout line down the channel.
fn start_eval() -> (Child, mpsc::Receiver<String>) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_tt"))
        .args(["eval", "--body", "tippe-top"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("start tt");
    let stdout = child.stdout.take().expect("stdout is piped");
    let (send, receive) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines() {
            let Ok(line) = line else { break };
            if send.send(line).is_err() {
                break;
            }
        }
    });
    (child, receive)
}

#[test]
fn a_line_at_a_time_is_answered_at_once() {
    // A program that writes a line and waits for its answer before the next
    // (the input stays open): tt must not sit on its buffered answers.
    let (mut child, answers) = start_eval();
    let mut stdin = child.stdin.take().expect("stdin is piped");
    for n in 1..=3 {
        let line = if n == 2 { "{".to_string() } else { good() };
        writeln!(stdin, "{line}").expect("write a line");
        stdin.flush().expect("flush");
        let answer = answers
            .recv_timeout(HANG)
            .unwrap_or_else(|_| panic!("no answer to line {n} while the input stays open"));
        let value: Value = serde_json::from_str(&answer).expect("answer is JSON");
        assert_eq!(value.get("error").is_some(), n == 2, "{answer}");
    }
    drop(stdin);
    assert_eq!(child.wait().expect("wait for tt").code(), Some(2));
}

/// The number of write system calls the process `pid` has made so far, if
/// the system says (`syscw` of `/proc/PID/io`, Linux).
fn write_calls(pid: u32) -> Option<u64> {
    let io = std::fs::read_to_string(format!("/proc/{pid}/io")).ok()?;
    io.lines()
        .find_map(|line| line.strip_prefix("syscw:"))
        .and_then(|n| n.trim().parse().ok())
}

#[test]
fn answers_to_a_pipe_are_written_in_few_calls() {
    // 2000 lines in one go, the input left open: once all the answers are
    // in, tt waits for more input, and its write calls can be counted.
    const LINES: usize = 2000;
    let (mut child, answers) = start_eval();
    let Some(before) = write_calls(child.id()) else {
        eprintln!("no /proc/PID/io here: the count of write calls is not checked");
        let _ = child.kill();
        let _ = child.wait();
        return;
    };
    let mut stdin = child.stdin.take().expect("stdin is piped");
    let input = format!("{}\n", good()).repeat(LINES);
    let writer = std::thread::spawn(move || {
        stdin.write_all(input.as_bytes()).expect("write the input");
        stdin
    });
    for n in 0..LINES {
        let answer = answers
            .recv_timeout(HANG)
            .unwrap_or_else(|_| panic!("{n} answers of {LINES}"));
        assert_outputs(&answer, TippeTop::OUTPUTS);
    }
    let stdin = writer.join().expect("writer thread");
    let calls = write_calls(child.id()).expect("/proc/PID/io was there before") - before;
    drop(stdin);
    assert_eq!(child.wait().expect("wait for tt").code(), Some(0));
    // One write per line would be 2000; tt writes when its 8 KiB output
    // buffer is full or it has used up what it has read (8 KiB at a time).
    assert!(
        calls <= LINES as u64 / 5,
        "{calls} write calls for {LINES} answers"
    );
    eprintln!("{calls} write calls for {LINES} answers");
}

/// The peak resident memory of the process `pid` so far, in KiB, if the
/// system says (`VmHWM` of `/proc/PID/status`, Linux).
fn peak_memory_kib(pid: u32) -> Option<u64> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    status
        .lines()
        .find_map(|line| line.strip_prefix("VmHWM:"))
        .and_then(|n| n.trim().trim_end_matches("kB").trim().parse().ok())
}

#[test]
fn a_long_line_is_not_held_in_memory() {
    // 64 MiB of one line, the input left open: once the line is answered,
    // tt's peak memory says whether it held the line.
    let (mut child, answers) = start_eval();
    if peak_memory_kib(child.id()).is_none() {
        eprintln!("no /proc/PID/status here: the memory is not checked");
        let _ = child.kill();
        let _ = child.wait();
        return;
    }
    let mut stdin = child.stdin.take().expect("stdin is piped");
    let writer = std::thread::spawn(move || {
        let chunk = vec![b' '; 1 << 20];
        stdin.write_all(b"{\"params\": \"").expect("write");
        for _ in 0..64 {
            stdin.write_all(&chunk).expect("write");
        }
        stdin.write_all(b"\"}\n").expect("write");
        stdin
    });
    let answer = answers
        .recv_timeout(HANG)
        .expect("an answer to the long line");
    assert_eq!(
        error_of(&answer),
        "line 1: longer than 1 MiB (1048576 bytes)"
    );
    let stdin = writer.join().expect("writer thread");
    let peak = peak_memory_kib(child.id()).expect("/proc/PID/status was there before");
    drop(stdin);
    assert_eq!(child.wait().expect("wait for tt").code(), Some(2));
    assert!(peak < 32 << 10, "peak memory {peak} KiB for a 64 MiB line");
    eprintln!("peak memory {peak} KiB for a 64 MiB line");
}
