//! End-to-end tests of what makes a `tt simulate` result trustworthy: a run
//! the monitors reject does not exit 0, inputs double precision cannot serve
//! are refused, no false stop, no NaN written as data, the first and last
//! rows are the given and the final state, outputs are created before the
//! run, and an interrupted run keeps what it computed.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

use crate::support;

use support::{assert_usage_error, stderr, stdout, temp_path, tt};

/// Every field of the CSV at `path` is empty or a finite number, every row
/// as wide as the header; the rows.
fn finite_rows(path: &Path) -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(path).expect("the CSV was written");
    let mut lines = text.lines();
    let header = lines.next().expect("a header");
    let width = header.split(',').count();
    lines
        .map(|line| {
            let fields: Vec<String> = line.split(',').map(String::from).collect();
            assert_eq!(fields.len(), width, "{line}");
            for field in fields.iter().filter(|f| !f.is_empty()) {
                let value: f64 = field
                    .parse()
                    .unwrap_or_else(|_| panic!("{field:?} in {line}"));
                assert!(value.is_finite(), "{line}");
            }
            fields
        })
        .collect()
}

/// The index of column `name` in the CSV at `path`.
fn column(path: &Path, name: &str) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    let header = text.lines().next().unwrap();
    header.split(',').position(|c| c == name).expect(name)
}

#[test]
fn a_run_whose_monitors_fail_exits_with_4_unless_ignored() {
    // An atol far above the angular momentum's scale (|L| ~ 5e-4): the solver
    // controls no digit of L, and the Jellett integral drifts.
    let path = temp_path("untrusted", "run.json");
    let output = tt(&[
        "simulate",
        "--atol",
        "1e-4",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(4), "{}", stderr(&output));
    assert!(
        stdout(&output).contains("warning: the Jellett integral drifted"),
        "{}",
        stdout(&output)
    );
    assert!(stderr(&output).contains("warning:"));
    let document: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(document["outcome"]["trusted"], Value::Bool(false));
    assert!(
        !document["outcome"]["warnings"]
            .as_array()
            .unwrap()
            .is_empty()
    );
    let output = tt(&["simulate", "--atol", "1e-4", "--ignore-monitors"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(stdout(&output).contains("warning: the Jellett integral drifted"));
    // the default run is trusted
    let output = tt(&["simulate", "--t-end", "1"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(!stdout(&output).contains("warning"), "{}", stdout(&output));
}

#[test]
fn tolerances_double_precision_cannot_serve_are_refused() {
    assert_usage_error(
        &tt(&["simulate", "--rtol", "1e-16"]),
        "below what double precision can deliver",
    );
    assert_usage_error(&tt(&["simulate", "--rtol", "1"]), "must be below 1");
    assert_usage_error(
        &tt(&["simulate", "--atol", "10"]),
        "not smaller than the initial state's scale",
    );
    assert_usage_error(
        &tt(&["simulate", "--t-end", "-1"]),
        "must be a finite number > 0",
    );
    assert_usage_error(
        &tt(&["simulate", "--dt", "-0.5"]),
        "must be a finite number > 0",
    );
    // the tightest tolerance allowed runs
    let output = tt(&[
        "simulate", "--rtol", "1e-14", "--atol", "1e-16", "--t-end", "0.01",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
}

#[test]
fn a_rejected_trial_step_does_not_stop_a_run() {
    // Trial steps from these states meet non-finite rates; only accepted
    // states may stop a run.
    for flag in [
        ["--init", "omega3=1.05e4"],
        ["--init", "omega3=1.2e4"],
        ["--init", "omega3=1e6"],
        ["--param", "R=1e-10"],
    ] {
        let output = tt(&["simulate", flag[0], flag[1], "--t-end", "0.01"]);
        assert_eq!(
            output.status.code(),
            Some(0),
            "{flag:?}: {}",
            stderr(&output)
        );
        assert!(
            stdout(&output).contains("stop: the run reached its end time"),
            "{flag:?}: {}",
            stdout(&output)
        );
        assert!(stdout(&output).contains("final (t = 0.010000 s)"));
    }
}

#[test]
fn rates_too_large_for_the_solvers_own_first_step_are_refused_up_front() {
    // g = 1e150: the weighted norm of the initial rates would overflow (and
    // differential-equations' estimate of the first step come out as 0); such
    // a gravity is beyond the range double precision carries through the
    // equations, refused before any step
    let output = tt(&[
        "simulate",
        "--param",
        "g=1e150",
        "--t-end",
        "0.01",
        "--max-steps",
        "10000",
    ]);
    let err = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{err}");
    assert!(!err.contains("solver"), "{err}");
    assert!(
        err.contains("the parameter g = 1e150 breaks the rule |g| <= 1e100"),
        "{err}"
    );
}

#[test]
fn no_nan_is_written_where_the_euler_angles_are_singular() {
    for theta in ["0", "3.14159265"] {
        let csv = temp_path(&format!("pole-{theta}"), "run.csv");
        let json = temp_path(&format!("pole-{theta}"), "run.json");
        for path in [&csv, &json] {
            let output = tt(&[
                "simulate",
                "--init",
                &format!("theta={theta}"),
                "--t-end",
                "0.05",
                "--output",
                path.to_str().unwrap(),
            ]);
            assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
        }
        let rows = finite_rows(&csv);
        assert_eq!(rows.len(), 6);
        let phi_dot = column(&csv, "phi_dot");
        let e3_z = column(&csv, "e3_z");
        // phi_dot is missing after the first row (the given value), e3 is there
        for row in &rows[1..] {
            assert_eq!(row[phi_dot], "", "{row:?}");
            let e3z: f64 = row[e3_z].parse().unwrap();
            assert!((e3z.abs() - 1.0).abs() < 1e-12, "{row:?}");
        }
        let text = std::fs::read_to_string(&json).unwrap();
        assert!(!text.contains("NaN") && !text.contains("inf"));
        let document: Value = serde_json::from_str(&text).unwrap();
        let values = document["samples"]["phi_dot"].as_array().unwrap();
        assert!(values[1..].iter().all(Value::is_null), "{values:?}");
    }
}

#[test]
fn the_first_row_is_the_state_given_and_the_last_the_final_state() {
    let path = temp_path("rows", "run.csv");
    let output = tt(&[
        "simulate",
        "--t-end",
        "0.025",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let rows = finite_rows(&path);
    let times: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(times, ["0", "0.01", "0.02", "0.025"]);
    // theta = 0.1 exactly, not its round trip through the vector form
    assert_eq!(rows[0][1], "0.1");
    assert_eq!(rows[0][4], "155");
    assert!(stdout(&output).contains("final (t = 0.025000 s)"));
}

#[test]
fn a_sampling_interval_longer_than_the_run_gives_the_first_and_final_states() {
    let path = temp_path("sparse", "run.csv");
    let output = tt(&[
        "simulate",
        "--t-end",
        "0.002",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let times: Vec<String> = finite_rows(&path)
        .into_iter()
        .map(|r| r[0].clone())
        .collect();
    assert_eq!(times, ["0", "2e-3"]); // the shorter form
}

#[test]
fn initial_states_outside_the_domain_are_refused_and_leaving_it_stops_the_run() {
    // the gliding top's centre of mass is above the plane while cos(theta) > 0
    assert_usage_error(
        &tt(&["simulate", "--body", "gliding-hst", "--init", "theta=2"]),
        "the initial state is outside the body's domain",
    );
    let output = tt(&[
        "simulate",
        "--body",
        "gliding-hst",
        "--init",
        "theta=1.5",
        "--init",
        "omega3=0",
    ]);
    assert_eq!(output.status.code(), Some(3), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("the centre of mass comes down to the plane"),
        "{}",
        stderr(&output)
    );
}

#[test]
fn json_keeps_the_documented_field_order() {
    let path = temp_path("order", "run.json");
    let output = tt(&[
        "simulate",
        "--t-end",
        "0.02",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = std::fs::read_to_string(&path).unwrap();
    let at = |key: &str| {
        text.find(&format!("\"{key}\":"))
            .unwrap_or_else(|| panic!("{key}"))
    };
    let order = [
        "body",
        "parameters",
        "initial_state",
        "options",
        "samples",
        "outcome",
        "summary",
    ];
    for pair in order.windows(2) {
        assert!(at(pair[0]) < at(pair[1]), "{pair:?}");
    }
    // parameters in the body's order, columns in the CSV's
    assert!(at("m") < at("g") && at("g") < at("alpha") && at("alpha") < at("I1"));
    let samples = &text[at("samples")..];
    let within = |key: &str| {
        samples
            .find(&format!("\"{key}\":["))
            .unwrap_or_else(|| panic!("{key}"))
    };
    assert!(within("t") < within("theta") && within("g_n") < within("energy"));
}

#[test]
fn outputs_that_cannot_be_written_are_refused_before_the_run() {
    for (flag, path) in [
        ("--output", "/nonexistent/folder/x.csv"),
        ("--plot", "/nonexistent/folder/x.svg"),
    ] {
        let output = tt(&["simulate", "--t-end", "1e4", flag, path]);
        assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
        assert!(stderr(&output).contains(path), "{}", stderr(&output));
        // refused up front: no run was made, so no summary was printed
        assert!(stdout(&output).is_empty());
    }
    let folder = temp_path("folder", "x.csv");
    std::fs::create_dir_all(&folder).unwrap();
    let output = tt(&["simulate", "--output", folder.to_str().unwrap()]);
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
}

/// A limit against a hang, never a measure of speed: a process or file
/// that has not done what it must within this on the slowest loaded machine
/// is stuck, not slow.
const HANG: Duration = Duration::from_secs(600);

/// The bytes the process `pid` has written so far (`wchar` of
/// `/proc/PID/io`, Linux), if the system says.
fn bytes_written(pid: u32) -> Option<u64> {
    let io = std::fs::read_to_string(format!("/proc/{pid}/io")).ok()?;
    io.lines()
        .find_map(|line| line.strip_prefix("wchar:"))
        .and_then(|n| n.trim().parse().ok())
}

/// Starts a long run writing to `path`, sends `signal` once it has written
/// samples (100 kB to its output or the JSON's spilled columns), and returns
/// the finished process's output.
fn interrupted(signal: &str, path: &Path) -> std::process::Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_tt"))
        .args([
            "simulate",
            "--t-end",
            "1e5",
            "--output",
            path.to_str().unwrap(),
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start tt");
    // wait for the samples: the bytes the process wrote where the system
    // says, else the temporary file beside a CSV output growing
    let folder = path.parent().unwrap();
    let written = |pid| {
        bytes_written(pid).unwrap_or_else(|| {
            std::fs::read_dir(folder)
                .unwrap()
                .filter_map(|e| e.ok()?.metadata().ok())
                .map(|m| m.len())
                .sum()
        })
    };
    let started = Instant::now();
    while written(child.id()) < 100_000 {
        assert!(
            child.try_wait().expect("poll tt").is_none(),
            "tt simulate ended before it was interrupted"
        );
        if started.elapsed() > HANG {
            let _ = child.kill();
            panic!("tt simulate wrote no samples");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(!path.exists(), "the output appears only when complete");
    let status = Command::new("kill")
        .args([signal, &child.id().to_string()])
        .status()
        .expect("run kill");
    assert!(status.success());
    // the run stops at its next step and writes what it has
    let started = Instant::now();
    while child.try_wait().expect("poll tt").is_none() {
        if started.elapsed() > HANG {
            let _ = child.kill();
            panic!("tt simulate did not stop after {signal}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    child.wait_with_output().expect("wait for tt")
}

#[test]
fn an_interrupted_run_writes_what_it_computed() {
    let path = temp_path("sigint", "run.csv");
    let output = interrupted("-INT", &path);
    assert_eq!(output.status.code(), Some(130), "{}", stderr(&output));
    assert!(
        stdout(&output).contains("stop: interrupted at t = "),
        "{}",
        stdout(&output)
    );
    let rows = finite_rows(&path);
    assert!(rows.len() > 10);
    let last: f64 = rows.last().unwrap()[0].parse().unwrap();
    assert!(stdout(&output).contains(&format!("final (t = {last:.6} s)")));

    let path = temp_path("sigterm", "run.json");
    let output = interrupted("-TERM", &path);
    assert_eq!(output.status.code(), Some(143), "{}", stderr(&output));
    let document: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap())
        .expect("the JSON document parses");
    assert_eq!(document["outcome"]["stop"], "interrupted");
    assert!(document["samples"]["t"].as_array().unwrap().len() > 10);
}
