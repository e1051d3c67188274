//! End-to-end tests of `tt simulate`: the real binary, short runs.

use serde_json::Value;

use crate::support;

use support::{assert_usage_error, stderr, stdout, temp_path, tt};

const HEADER: &str = "t,theta,theta_dot,phi_dot,omega3,nu_x,nu_y,g_n,energy,jellett";

#[test]
fn csv_has_the_header_and_one_row_per_sample() {
    let path = temp_path("csv", "run.csv");
    let output = tt(&[
        "simulate",
        "--t-end",
        "0.05",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = std::fs::read_to_string(&path).expect("the CSV was written");
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with(HEADER), "{}", lines[0]);
    // t_end / dt + 1 rows.
    assert_eq!(lines.len() - 1, 6, "{text}");
    let columns = lines[0].split(',').count();
    for (k, line) in lines[1..].iter().enumerate() {
        let fields: Vec<f64> = line.split(',').map(|f| f.parse().unwrap()).collect();
        assert_eq!(fields.len(), columns);
        assert!((fields[0] - 0.01 * k as f64).abs() < 1e-12, "{line}");
    }
    // The first row is the initial state (integrated in the vector form and
    // mapped back to Euler coordinates: equal up to rounding).
    let first: Vec<f64> = lines[1].split(',').map(|f| f.parse().unwrap()).collect();
    for (k, expected) in [0.0, 0.1, 0.0, 0.0, 155.0, 0.0, 0.0]
        .into_iter()
        .enumerate()
    {
        assert!(
            (first[k] - expected).abs() <= 1e-12 * (1.0 + expected),
            "column {k}: {}",
            lines[1]
        );
    }
    // The summary is printed too.
    assert!(stdout(&output).contains("stop: the run reached its end time"));
}

#[test]
fn summary_without_output() {
    let output = tt(&["simulate", "--t-end", "0.05", "--dt", "0.025"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = stdout(&output);
    for expected in [
        "theta does not cross pi/2",
        "final (t = 0.050000 s): theta = ",
        "energy lost: ",
        "largest relative drift of the Jellett integral: ",
        "steps: ",
        "rhs evaluations: ",
        "wall time: ",
        "stop: the run reached its end time",
    ] {
        assert!(text.contains(expected), "{expected:?} not in\n{text}");
    }
}

#[test]
fn json_has_the_columns_and_the_outcome() {
    let path = temp_path("json", "run.json");
    let output = tt(&[
        "simulate",
        "--t-end",
        "0.05",
        "--param",
        "mu=0.5",
        "--init",
        "theta=0.2",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let value: Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).expect("JSON");
    assert_eq!(value["body"], "tippe-top");
    assert_eq!(value["parameters"]["mu"], 0.5);
    assert_eq!(value["initial_state"]["theta"], 0.2);
    assert_eq!(value["options"]["dt"], 0.01);
    for column in HEADER.split(',') {
        let values = value["samples"][column].as_array().expect(column);
        assert_eq!(values.len(), 6, "{column}");
    }
    assert_eq!(value["outcome"]["stop"], "completed");
    assert!(value["summary"]["rhs_evaluations"].as_u64().unwrap() > 0);
    assert!(value["summary"]["jellett_drift"].as_f64().unwrap() < 1e-9);
}

#[test]
fn json_keeps_its_key_order_and_writes_shortest_numbers() {
    let path = temp_path("json-order", "run.json");
    let output = tt(&[
        "simulate",
        "--t-end",
        "0.05",
        "--init",
        "theta=0",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(
        text.starts_with(r#"{"body":"tippe-top","parameters":{"m":0.02,"g":9.81,"#),
        "{text:.80}"
    );
    let at = |key: &str| {
        text.find(&format!("\"{key}\":"))
            .unwrap_or_else(|| panic!("{key}"))
    };
    let keys = [
        "body",
        "parameters",
        "initial_state",
        "options",
        "samples",
        "outcome",
        "summary",
    ];
    assert!(
        keys.windows(2).all(|w| at(w[0]) < at(w[1])),
        "{keys:?} in order"
    );
    assert!(text.contains(
        r#""initial_state":{"theta":0,"theta_dot":0,"phi_dot":0,"omega3":155,"nu_x":0,"nu_y":0}"#
    ));
    assert!(text.contains(
        r#""options":{"t_end":0.05,"rtol":1e-10,"atol":1e-12,"dt":0.01,"method":"dop853","max_steps":10000000}"#
    ));
    assert!(text.contains(r#""samples":{"t":[0,0.01,0.02,0.03,0.04,0.05],"theta":[0,0,0,0,0,0],"#));
    // upright, phi_dot is not defined after the first sample: null, never NaN
    assert!(
        text.contains(r#""phi_dot":[0,null,null,null,null,null]"#),
        "{text:.400}"
    );
    assert!(!text.contains("NaN") && text.ends_with("}}\n"));
    assert!(text.contains(r#""outcome":{"stop":"completed","completed":true,"#));
}

#[test]
fn plot_writes_an_svg() {
    let path = temp_path("plot", "run.svg");
    let output = tt(&[
        "simulate",
        "--t-end",
        "0.05",
        "--plot",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let svg = std::fs::read_to_string(&path).expect("the SVG was written");
    assert!(svg.contains("<svg"));
    for label in ["θ [rad]", "E [J]", "gₙ [N]", "ω₃ [rad/s]", "t [s]"] {
        assert!(svg.contains(label), "{label}");
    }
}

#[test]
fn other_bodies_and_radau5() {
    for args in [
        &["simulate", "--body", "gliding-hst", "--t-end", "0.02"][..],
        &[
            "simulate",
            "--body",
            "eccentric-cylinder",
            "--t-end",
            "0.02",
        ],
        &["simulate", "--method", "radau5", "--t-end", "0.02"],
    ] {
        let output = tt(args);
        assert_eq!(
            output.status.code(),
            Some(0),
            "{args:?}: {}",
            stderr(&output)
        );
    }
}

#[test]
fn an_initial_state_where_the_equations_are_undefined_is_refused() {
    // Large friction and gliding: the denominator of g_n has the wrong sign.
    let path = temp_path("stop", "run.csv");
    let output = tt(&[
        "simulate",
        "--param",
        "mu=50",
        "--init",
        "nu_x=0.1",
        "--init",
        "theta=0.5",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("the equations are not defined at the initial state"),
        "{}",
        stderr(&output)
    );
    // nothing is left under the output's name (nor a temporary beside it)
    assert!(!path.exists());
    let folder = path.parent().unwrap();
    assert_eq!(std::fs::read_dir(folder).unwrap().count(), 0);
}

#[test]
fn bad_flags_and_values_are_usage_errors() {
    assert_usage_error(&tt(&["simulate", "--no-such-flag"]), "--no-such-flag");
    assert_usage_error(
        &tt(&["simulate", "--param", "mass=1"]),
        "unknown param key \"mass\"",
    );
    assert_usage_error(
        &tt(&["simulate", "--init", "psi=1"]),
        "unknown init key \"psi\"",
    );
    assert_usage_error(&tt(&["simulate", "--param", "mu=abc"]), "not a number");
    assert_usage_error(&tt(&["simulate", "--param", "mu"]), "KEY=VALUE");
    assert_usage_error(&tt(&["simulate", "--t-end", "ten"]), "not a number");
    assert_usage_error(&tt(&["simulate", "--dt", "0"]), "> 0");
    assert_usage_error(&tt(&["simulate", "--method", "euler"]), "euler");
    assert_usage_error(&tt(&["simulate", "--body", "egg"]), "egg");
    assert_usage_error(
        &tt(&["simulate", "--output", "run.txt"]),
        "use .csv or .json",
    );
    assert_usage_error(
        &tt(&["simulate", "--plot", "run.gif"]),
        "--plot run.gif: unknown extension \"gif\"",
    );
}

#[test]
fn the_rolling_top_simulates_and_keeps_its_energy() {
    let output = tt(&[
        "simulate",
        "--body",
        "rolling-tippe-top",
        "--init",
        "theta=1.0",
        "--init",
        "phi_dot=10",
        "--init",
        "omega3=20",
        "--t-end",
        "0.2",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(
        text.contains("stop: the run reached its end time"),
        "{text}"
    );
    // rolling conserves the energy: the loss is rounding, far below a joule's millionth
    let lost: f64 = text
        .lines()
        .find_map(|l| l.strip_prefix("energy lost: "))
        .and_then(|l| l.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .expect("the summary gives the energy lost");
    assert!(lost.abs() < 1e-12, "energy lost {lost}");
    // the same in the Euler form; the planar cylinder has no vector form
    let output = tt(&[
        "simulate",
        "--body",
        "rolling-tippe-top",
        "--form",
        "euler",
        "--t-end",
        "0.2",
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let output = tt(&[
        "simulate",
        "--body",
        "eccentric-cylinder",
        "--form",
        "vector",
    ]);
    assert_usage_error(&output, "only the Euler form");
}

#[test]
fn an_impossible_parameter_is_refused_with_its_rule() {
    let output = tt(&["simulate", "--param", "m=-1"]);
    assert_eq!(output.status.code(), Some(2));
    let message = stderr(&output);
    assert!(
        message.contains("the parameter m = -1 breaks the rule m > 0"),
        "{message}"
    );
    let output = tt(&["simulate", "--param", "alpha=1.2"]);
    assert_eq!(output.status.code(), Some(2));
    assert!(stderr(&output).contains("alpha < 1"), "{}", stderr(&output));
}

#[test]
fn the_summary_says_when_a_top_cannot_invert() {
    // the paper's top at its default spin: nothing to say
    let output = tt(&["simulate", "--t-end", "0.01"]);
    assert!(!stdout(&output).contains("cannot"), "{}", stdout(&output));
    // spun too slowly: lambda below the threshold
    let output = tt(&["simulate", "--t-end", "0.01", "--init", "omega3=10"]);
    assert_eq!(output.status.code(), Some(0));
    assert!(
        stdout(&output).contains("this spin cannot force inversion"),
        "{}",
        stdout(&output)
    );
    // gamma = I1/I3 outside (1 - alpha, 1 + alpha)
    let output = tt(&["simulate", "--t-end", "0.01", "--param", "I1=4.5e-6"]);
    assert_eq!(output.status.code(), Some(0));
    assert!(
        stdout(&output).contains("this top cannot invert: gamma"),
        "{}",
        stdout(&output)
    );
}

#[test]
fn the_new_bodies_run_on_their_defaults() {
    for body in ["spinning-egg", "euler-disk", "euler-disk-gliding"] {
        let output = tt(&["simulate", "--body", body, "--t-end", "0.5"]);
        assert_eq!(output.status.code(), Some(0), "{body}: {}", stderr(&output));
        assert!(stdout(&output).contains(body), "{}", stdout(&output));
    }
    // the egg's default spin makes it rise from its side
    let output = tt(&["simulate", "--body", "spinning-egg", "--t-end", "6"]);
    let summary = stdout(&output);
    let theta: f64 = summary
        .split("theta = ")
        .nth(1)
        .and_then(|s| s.split(' ').next())
        .and_then(|s| s.parse().ok())
        .expect("the summary gives the final theta");
    assert!(theta < 0.5, "{summary}");
}

#[test]
fn a_disk_landing_flat_stops_with_the_reason_and_exit_status_3() {
    let path = temp_path("flat", "run.csv");
    let output = tt(&[
        "simulate",
        "--body",
        "euler-disk-gliding",
        "--param",
        "mu=0",
        "--init",
        "theta=0.6",
        "--init",
        "omega3=0",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(3), "{}", stderr(&output));
    assert!(
        stderr(&output).contains("the disk lands flat at t = "),
        "{}",
        stderr(&output)
    );
    // what was computed before is kept, and no row is below the plane
    let text = std::fs::read_to_string(&path).expect("the CSV was written");
    let rows: Vec<&str> = text.lines().skip(1).collect();
    // landing after 0.08 s: samples at 0, 0.01, ..., 0.07, then the landing
    assert_eq!(rows.len(), 9, "{text}");
    let landing: f64 = rows[8].split(',').next().unwrap().parse().unwrap();
    assert!(landing > 0.07 && landing < 0.08, "{landing}");
    for row in rows {
        let theta: f64 = row.split(',').nth(1).unwrap().parse().unwrap();
        assert!(theta > 0.0, "{row}");
    }
}
