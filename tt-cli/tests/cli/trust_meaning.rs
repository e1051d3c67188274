//! Inputs whose meaning must not be lost: the contact point across the axis, out-of-domain eval lines, parameters named like the state, values double precision cannot carry.

use crate::support::{stderr, stdout, temp_path, tt};

/// Writes `text` to the body file `file` of the test `test`.
fn body_file(test: &str, file: &str, text: &str) -> String {
    let path = temp_path(test, file);
    std::fs::write(&path, text).expect("write the body file");
    path.display().to_string()
}

/// The body's parameters, `extra` lines added, and the description `rest`.
fn described(parameters: &[(&str, f64)], rest: &str) -> String {
    let mut text = String::from("parameters = (\n");
    for (name, value) in parameters {
        text.push_str(&format!("    {name} = {value}\n"));
    }
    text.push_str(")\n");
    text.push_str(rest);
    text
}

const INERTIA_FRICTION: &str = "inertia = axisymmetric(I1, I3)\nfriction = viscous(mu)\n";

fn common(extra: &[(&'static str, f64)]) -> Vec<(&'static str, f64)> {
    let mut p = vec![("m", 0.02), ("g", 9.81)];
    p.extend_from_slice(extra);
    p.extend_from_slice(&[("I1", 3e-6), ("I3", 3.2e-6), ("mu", 0.3)]);
    p
}

/// Whether `text` holds an internal auxiliary name (`aux` and digits).
fn has_internal_name(text: &str) -> bool {
    text.match_indices("aux").any(|(i, _)| {
        text[i + 3..]
            .chars()
            .next()
            .is_some_and(|c| c.is_ascii_digit())
    })
}

/// Runs `tt simulate` on a body file and returns (exit code, stderr).
fn simulate_file(path: &str, args: &[&str]) -> (Option<i32>, String) {
    let mut all = vec!["simulate", "--body-file", path];
    all.extend_from_slice(args);
    let output = tt(&all);
    let err = stderr(&output);
    assert!(!err.contains("panicked"), "{err}");
    (output.status.code(), err)
}

fn ring(test: &str) -> String {
    body_file(
        test,
        "ring.body",
        &described(
            &common(&[("R", 0.04), ("r", 0.05)]),
            &format!("contact = -R*e1 - r*ez\n{INERTIA_FRICTION}"),
        ),
    )
}

fn bulb(test: &str, r: f64) -> String {
    body_file(
        test,
        "bulb.body",
        &described(
            &common(&[("R", r), ("c", 0.04)]),
            &format!("shape = support(R + c*cos(theta).powi(2))\n{INERTIA_FRICTION}"),
        ),
    )
}

fn paraboloid(test: &str) -> String {
    body_file(
        test,
        "paraboloid.body",
        &described(
            &common(&[("f", 0.02), ("h", 0.01)]),
            &format!(
                "shape = support(f*sin(theta).powi(2)/cos(theta))\ncentre_of_mass = h*e3\n{INERTIA_FRICTION}"
            ),
        ),
    )
}

/// The contact point on the upper side of the body, as the user's words say it.
fn says_across_the_axis(err: &str) {
    assert!(err.contains("a . e1 = "), "{err}");
    assert!(err.contains("crosses the axis to the upper side"), "{err}");
    assert!(!err.contains("centre of mass"), "{err}");
    assert!(!has_internal_name(err), "{err}");
}

#[test]
fn a_ring_whose_contact_point_is_across_the_axis_is_refused_at_its_start() {
    // a . e1 = r sin(0.1) - R = -0.035 at the default start
    let (code, err) = simulate_file(&ring("ring"), &["--t-end", "2"]);
    assert_eq!(code, Some(2), "{err}");
    says_across_the_axis(&err);
}

#[test]
fn a_support_leaning_the_wrong_way_is_refused_at_its_start() {
    // support(R - c sin(theta)): a . e1 = R sin(theta) - c = -0.008 at theta = 0.1
    let path = body_file(
        "lean",
        "lean.body",
        &described(
            &common(&[("R", 0.02), ("c", 0.01)]),
            &format!("shape = support(R - c*sin(theta))\n{INERTIA_FRICTION}"),
        ),
    );
    let (code, err) = simulate_file(&path, &["--t-end", "2"]);
    assert_eq!(code, Some(2), "{err}");
    says_across_the_axis(&err);
}

#[test]
fn the_bulb_with_c_above_r_is_refused_where_its_point_is_across_the_axis() {
    // a . e1 = sin(theta) (R - c cos(theta)^2) = -0.0072 sin(0.6) for R = 0.02, c = 0.04
    let (code, err) = simulate_file(&bulb("bulb-start", 0.02), &["--init", "theta=0.6"]);
    assert_eq!(code, Some(2), "{err}");
    says_across_the_axis(&err);
}

#[test]
fn the_bulb_stops_where_its_contact_point_crosses_the_axis_during_a_run() {
    // R = 0.03, c = 0.04: the point crosses where cos(theta)^2 = R/c = 3/4,
    // theta = pi/6; the old code ran on to a lift-off at t = 1.08 s
    let csv = temp_path("bulb-run", "run.csv");
    let csv_arg = csv.display().to_string();
    let (code, err) = simulate_file(
        &bulb("bulb-run", 0.03),
        &[
            "--init",
            "theta=0.9",
            "--init",
            "omega3=100",
            "--t-end",
            "10",
            "--output",
            &csv_arg,
        ],
    );
    assert_eq!(code, Some(3), "{err}");
    says_across_the_axis(&err);
    let text = std::fs::read_to_string(&csv).expect("the samples are kept");
    let header: Vec<&str> = text.lines().next().expect("a header").split(',').collect();
    let (t_col, theta_col) = (
        header.iter().position(|h| *h == "t").expect("t"),
        header.iter().position(|h| *h == "theta").expect("theta"),
    );
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| {
            let fields: Vec<&str> = l.split(',').collect();
            [t_col, theta_col]
                .iter()
                .map(|&i| fields[i].parse().expect("a number"))
                .collect()
        })
        .collect();
    assert!(rows.len() > 10, "{} samples", rows.len());
    let last = rows.last().expect("a sample");
    // every sample kept has the point on the body's own side (1e-9 of R)
    for row in &rows {
        let theta: f64 = row[1];
        let side = 0.03 - 0.04 * theta.cos().powi(2);
        assert!(
            side >= -1e-9 * 0.03,
            "a . e1 / sin = {side} at t = {}",
            row[0]
        );
    }
    assert!(last[0] < 1.0, "stopped at t = {}", last[0]);
    assert!(
        (last[1] - std::f64::consts::FRAC_PI_6).abs() < 0.02,
        "theta = {} at the stop",
        last[1]
    );
}

#[test]
fn the_paraboloid_past_the_end_of_its_profile_names_the_divisor() {
    // H = f sin^2 / cos + h cos: past theta = pi/2 the point has run off to
    // infinity; the old message blamed the centre of mass and said `aux0`
    let (code, err) = simulate_file(&paraboloid("para"), &["--init", "theta=1.7"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("cos(theta) > 0 does not hold"), "{err}");
    assert!(err.contains("profile ends"), "{err}");
    assert!(!err.contains("centre of mass"), "{err}");
    assert!(!has_internal_name(&err), "{err}");
}

#[test]
fn no_internal_auxiliary_name_reaches_a_domain_message() {
    // the centre of mass below the vertex: H = 0 at theta = 0.46, the true cause
    let (code, err) = simulate_file(
        &paraboloid("para-h"),
        &["--param", "h=-0.005", "--init", "theta=1.3", "--t-end", "1"],
    );
    assert_eq!(code, Some(3), "{err}");
    assert!(
        err.contains("the centre of mass comes down to the plane"),
        "{err}"
    );
    assert!(err.contains("1/(cos(theta))"), "{err}");
    assert!(!has_internal_name(&err), "{err}");
}

/// Runs `tt eval` with `args` on `input`; returns (exit code, answer lines).
fn eval(args: &[&str], input: &str) -> (Option<i32>, Vec<String>) {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let mut child = Command::new(env!("CARGO_BIN_EXE_tt"))
        .arg("eval")
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start tt eval");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(input.as_bytes())
        .expect("write the lines");
    let output = child.wait_with_output().expect("tt eval ends");
    let text = stdout(&output);
    (
        output.status.code(),
        text.lines().map(str::to_string).collect(),
    )
}

fn state_line(theta: f64, params: &str) -> String {
    format!(
        "{{\"state\":{{\"theta\":{theta},\"theta_dot\":0,\"phi_dot\":0,\"omega3\":10,\"nu_x\":0,\"nu_y\":0}},\"params\":{{{params}}}}}\n"
    )
}

#[test]
fn eval_flags_a_gliding_top_below_its_tip_and_answers_the_next_line() {
    let params = "\"m\":0.1,\"g\":9.81,\"l\":0.05,\"I1\":1e-4,\"I3\":5e-5,\"mu\":0.3";
    let input = state_line(2.0, params) + &state_line(0.5, params);
    let (code, lines) = eval(&["--body", "gliding-hst"], &input);
    assert_eq!(code, Some(2), "{lines:?}");
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(
        lines[0]
            .starts_with("{\"error\":\"line 1: the state is outside the body's domain: -a . ez = "),
        "{}",
        lines[0]
    );
    assert!(
        lines[0].contains("the centre of mass comes down to the plane"),
        "{}",
        lines[0]
    );
    assert!(lines[1].starts_with("{\"theta_ddot\":"), "{}", lines[1]);
}

#[test]
fn eval_flags_a_body_file_state_outside_its_domain() {
    let params = "\"m\":0.02,\"g\":9.81,\"R\":0.02,\"c\":0.04,\"I1\":3e-6,\"I3\":3.2e-6,\"mu\":0.3";
    let input = state_line(0.1, params) + &state_line(1.2, params);
    let path = bulb("bulb-eval", 0.02);
    let (code, lines) = eval(&["--body-file", &path], &input);
    assert_eq!(code, Some(2), "{lines:?}");
    assert_eq!(lines.len(), 2, "{lines:?}");
    assert!(
        lines[0].starts_with("{\"error\":\"line 1: the state is outside the body's domain: "),
        "{}",
        lines[0]
    );
    assert!(!has_internal_name(&lines[0]), "{}", lines[0]);
    assert!(lines[1].starts_with("{\"theta_ddot\":"), "{}", lines[1]);
}

#[test]
fn a_parameter_named_like_the_state_is_refused_at_its_name() {
    for name in [
        "omega3",
        "theta_dot",
        "phi_dot",
        "nu_x",
        "nu_y",
        "L",
        "omega",
        "v_A",
        "s",
        "g_n",
    ] {
        let text = format!(
            "parameters = (m = 0.02, g = 9.81, R = 0.02, I1 = 3.2e-6, I3 = 3.2e-6, mu = 0.3,\n    {name} = 7)\n\
             shape = sphere(R)\n{INERTIA_FRICTION}quantities = (q = {name} + 0*R)\n"
        );
        let path = body_file("reserved", &format!("{name}.body"), &text);
        let (code, err) = simulate_file(&path, &["--t-end", "0.01"]);
        assert_eq!(code, Some(2), "{name}: {err}");
        assert!(err.contains(&format!(" --> {path}:2:5\n")), "{name}: {err}");
        assert!(
            err.contains(&format!("a parameter may not be called `{name}`")),
            "{name}: {err}"
        );
    }
}

#[test]
fn a_quantity_reading_a_where_a_parameter_is_called_a_is_refused() {
    let text = "parameters = (m = 0.05, g = 9.81, a = 0.02, b = 0.03, I1 = 1.3e-5, I3 = 8e-6, mu = 0.3)\n\
                shape = spheroid(a, b)\ninertia = axisymmetric(I1, I3)\nfriction = viscous(mu)\n\
                quantities = (q = a * I1)\n";
    let path = body_file("ambiguous-a", "egg.body", text);
    let (code, err) = simulate_file(&path, &["--t-end", "0.01"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains(&format!(" --> {path}:5:19\n")), "{err}");
    assert!(err.contains("`a` is ambiguous here"), "{err}");
}

/// `tt simulate` with `args`: (exit code, stderr).
fn simulate(args: &[&str]) -> (Option<i32>, String) {
    let mut all = vec!["simulate"];
    all.extend_from_slice(args);
    let output = tt(&all);
    let err = stderr(&output);
    assert!(!err.contains("panicked"), "{err}");
    (output.status.code(), err)
}

#[test]
fn values_double_precision_cannot_carry_are_refused_naming_the_parameter() {
    let cases: [(&[&str], &str); 5] = [
        (
            &[
                "--param",
                "m=1e160",
                "--param",
                "I1=1.504e157",
                "--param",
                "I3=1.6e157",
            ],
            "the parameter m = 1e160 breaks the rule |m| <= 1e100",
        ),
        (
            &["--form", "euler", "--param", "m=1e-200"],
            "the parameter m = 1e-200 breaks the rule m >= 1e-100",
        ),
        (
            &["--param", "g=1e200"],
            "the parameter g = 1e200 breaks the rule |g| <= 1e100",
        ),
        (
            &["--param", "g=1e300"],
            "the parameter g = 1e300 breaks the rule |g| <= 1e100",
        ),
        (
            &[
                "--param",
                "m=1e60",
                "--param",
                "g=1e60",
                "--param",
                "I1=1.504e57",
                "--param",
                "I3=1.6e57",
            ],
            "g*m <= 1e100 (the weight",
        ),
    ];
    for (args, expected) in cases {
        let (code, err) = simulate(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(err.contains(expected), "{args:?}: {err}");
        assert!(!err.contains("friction"), "{args:?}: {err}");
        assert!(!err.contains("leaves the plane"), "{args:?}: {err}");
    }
}

#[test]
fn a_body_file_beyond_the_range_is_refused_naming_the_parameter() {
    let path = ring("ring-range");
    let (code, err) = simulate_file(&path, &["--param", "R=1e120", "--t-end", "0.01"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("the parameter R = 1e120 breaks the rule |R| <= 1e100"),
        "{err}"
    );
}

/// The final theta of the default tippe top's run with the mass and the
/// moments of inertia scaled by `scale`.
fn final_theta(test: &str, scale: f64) -> f64 {
    let csv = temp_path(test, &format!("scaled-{scale:e}.csv"));
    let (m, i1, i3) = (
        format!("m={}", 0.02 * scale),
        format!("I1={}", 3.008e-6 * scale),
        format!("I3={}", 3.2e-6 * scale),
    );
    let path = csv.display().to_string();
    let (code, err) = simulate(&[
        "--param", &m, "--param", &i1, "--param", &i3, "--output", &path,
    ]);
    assert_eq!(code, Some(0), "scale {scale:e}: {err}");
    let text = std::fs::read_to_string(&csv).expect("the samples");
    let header: Vec<&str> = text.lines().next().expect("a header").split(',').collect();
    let col = header.iter().position(|h| *h == "theta").expect("theta");
    let last = text.lines().last().expect("a row");
    last.split(',')
        .nth(col)
        .expect("theta")
        .parse()
        .expect("a number")
}

#[test]
fn a_top_scaled_within_the_range_moves_the_same_and_beyond_it_is_refused() {
    // the motion does not depend on the mass when the moments scale with it;
    // the old code drifted from 1e165 (0.087656062 at 1e200)
    let reference = final_theta("scaled", 1.0);
    for scale in [1e-90, 1e95] {
        let theta = final_theta("scaled", scale);
        assert!(
            (theta - reference).abs() < 1e-7,
            "scale {scale:e}: theta {theta} against {reference}"
        );
    }
    let (code, err) = simulate(&[
        "--param",
        "m=2e198",
        "--param",
        "I1=3.008e196",
        "--param",
        "I3=3.2e196",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("the parameter m = 2e198 breaks the rule |m| <= 1e100"),
        "{err}"
    );
}
