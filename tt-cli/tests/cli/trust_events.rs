//! Events inside one step: lift-off, the denominator of g_n and the domain
//! located on the dense output, in both forms and with both methods.

use std::path::Path;

use crate::support::{stderr, stdout, temp_path, tt};

/// The values of column `name` of the CSV at `path`.
fn column(path: &Path, name: &str) -> Vec<f64> {
    let text = std::fs::read_to_string(path).expect("the CSV was written");
    let mut lines = text.lines();
    let header = lines.next().expect("a header");
    let index = header.split(',').position(|c| c == name).expect(name);
    lines
        .map(|line| line.split(',').nth(index).unwrap().parse().unwrap())
        .collect()
}

/// The time in a summary's `stop:` line, `... at t = T s ...`.
fn stop_time(summary: &str) -> f64 {
    let line = summary
        .lines()
        .find(|l| l.starts_with("stop:"))
        .expect("a stop line");
    let after = &line[line.find("t = ").expect("a time") + 4..];
    after.split_whitespace().next().unwrap().parse().unwrap()
}

/// A top whose g_n grazes 0 near t = 5.8877 s: it dips to -7e-6 N for about
/// 0.5 ms, inside one step of about 4 ms whose ends have g_n > 0.
const GRAZING: [&str; 4] = ["--param", "alpha=0.3855", "--param", "I1=2.72e-6"];

#[test]
fn a_lift_off_inside_one_step_stops_the_run_in_both_forms_with_both_methods() {
    let mut times = Vec::new();
    for (form, method) in [
        ("vector", "dop853"),
        ("euler", "dop853"),
        ("vector", "radau5"),
        ("euler", "radau5"),
    ] {
        let path = temp_path("lift_off_in_a_step", &format!("{form}-{method}.csv"));
        let mut args = vec![
            "simulate", "--dt", "0.0001", "--form", form, "--method", method,
        ];
        args.extend(GRAZING);
        args.extend(["--output", path.to_str().unwrap()]);
        let output = tt(&args);
        assert_eq!(
            output.status.code(),
            Some(3),
            "{form} {method}: {}",
            stderr(&output)
        );
        let summary = stdout(&output);
        assert!(summary.contains("the body leaves the plane"), "{summary}");
        // no sample with g_n < 0 is written as data: g_n > 0 before the
        // event, and 0 at it to 1e-9 of m g = 0.196 N
        let g_n = column(&path, "g_n");
        let (last, before) = g_n.split_last().unwrap();
        assert!(before.iter().all(|&g| g > 0.0), "{form} {method}");
        assert!(last.abs() < 2e-10, "{form} {method}: {last}");
        times.push(stop_time(&summary));
    }
    // the four agree on the time to 1e-6 s (the samples' spacing is 1e-4 s)
    for t in &times {
        assert!((t - times[0]).abs() < 1e-6, "{times:?}");
    }
    assert!((times[0] - 5.8877).abs() < 1e-3, "{times:?}");
}

#[test]
fn a_sweep_calls_the_grazing_tops_lift_off() {
    let path = temp_path("grazing_sweep", "sweep.csv");
    let mut args = vec!["sweep", "--list", "alpha=0.3855,0.38551"];
    args.extend(&GRAZING[2..]);
    args.extend(["--output", path.to_str().unwrap()]);
    let output = tt(&args);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let csv = std::fs::read_to_string(&path).unwrap();
    let classes: Vec<&str> = csv
        .lines()
        .skip(2)
        .map(|l| l.split(',').nth(2).unwrap())
        .collect();
    assert_eq!(classes, ["lift_off", "lift_off"], "{csv}");
}

/// The tippe top with a band around its equator where the profile's radius
/// of curvature H + H'' = R + c sin^18 (380 cos^2 - 19 sin^2) is negative
/// (for c > R / 19): narrow enough for a step to cross it.
const BAND: &str = "\
parameters = (
    m = 0.02 [kg]
    g = 9.81 [m/s^2]
    R = 0.02 [m]
    c = 0.0010535 [m]
    alpha = 0.3
    I1 = 3.008e-6 [kg m^2]
    I3 = 3.2e-6 [kg m^2]
    mu = 0.3 [s/m]
)
shape = support(R + c*sin(theta).powi(20))
centre_of_mass = -alpha * R * e3
inertia = axisymmetric(I1, I3)
friction = viscous(mu)
init = (theta = 0.1, omega3 = 155)
";

/// H + H'' of [`BAND`] at theta.
fn band_curvature(r: f64, c: f64, theta: f64) -> f64 {
    let (s, k) = theta.sin_cos();
    r + c * s.powi(18) * (380.0 * k * k - 19.0 * s * s)
}

#[test]
fn leaving_the_domain_inside_one_step_stops_the_run_where_it_happens() {
    let body = temp_path("domain_in_a_step", "band.body");
    std::fs::write(&body, BAND).unwrap();
    let body = body.to_str().unwrap();
    let mut times = Vec::new();
    for (c, extra) in [
        ("0.0010535", &[][..]),
        ("0.0010535", &["--form", "euler"][..]),
        ("0.0010535", &["--method", "radau5"][..]),
        ("0.001053", &["--rtol", "1e-8"][..]),
        ("0.001053", &[][..]),
    ] {
        let path = temp_path("domain_in_a_step", &format!("{c}-{}.csv", extra.join("")));
        let param = format!("c={c}");
        let mut args = vec!["simulate", "--body-file", body, "--param", &param];
        args.extend(extra);
        args.extend(["--output", path.to_str().unwrap()]);
        let output = tt(&args);
        assert_eq!(
            output.status.code(),
            Some(3),
            "{c} {extra:?}: {}",
            stderr(&output)
        );
        let summary = stdout(&output);
        assert!(
            summary.contains("radius of curvature turns negative"),
            "{summary}"
        );
        // no sample outside the domain
        let c: f64 = c.parse().unwrap();
        let theta = column(&path, "theta");
        let t = column(&path, "t");
        let stop = stop_time(&summary);
        for (t, theta) in t.iter().zip(&theta) {
            assert!(
                band_curvature(0.02, c, *theta) >= -1e-12,
                "{c} {extra:?} t = {t}"
            );
        }
        // the last row is the event state (the summary prints 7 decimals)
        assert!((t.last().unwrap() - stop).abs() < 1e-7, "{stop}");
        times.push((c, stop));
    }
    // each c stops at one time, whatever the form, method or tolerance
    for (c, t) in &times {
        let (_, first) = times.iter().find(|(d, _)| d == c).unwrap();
        assert!((t - first).abs() < 1e-5, "{times:?}");
    }
}

#[test]
fn check_catches_a_loose_tolerance_the_monitors_pass() {
    // rtol 1e-3 over 5 s: theta(5) = 0.2603 (vector) or 0.5363 (Euler)
    // against 0.5416; the monitors pass both
    for form in ["vector", "euler"] {
        let args = ["simulate", "--t-end", "5", "--rtol", "1e-3", "--form", form];
        let unchecked = tt(&args);
        assert_eq!(unchecked.status.code(), Some(0), "{}", stderr(&unchecked));
        let mut checked_args = args.to_vec();
        checked_args.push("--check");
        let output = tt(&checked_args);
        assert_eq!(output.status.code(), Some(4), "{form}: {}", stderr(&output));
        let summary = stdout(&output);
        let line = summary
            .lines()
            .find(|l| l.starts_with("check:"))
            .expect("a check line");
        assert!(
            line.contains("DISAGREES with its rerun at rtol 1e-5"),
            "{line}"
        );
        assert!(stderr(&output).contains("warning: the run disagrees"));
    }
    // the default tolerance agrees with its rerun
    let output = tt(&["simulate", "--t-end", "1", "--check"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(stdout(&output).contains("check: the run agrees with its rerun at rtol 1e-12"));
}

#[test]
fn check_catches_an_inversion_that_is_a_lift_off() {
    // alpha = 0.45, gamma = 0.8: rtol 1e-3 says inverted, every rtol <= 1e-4
    // leaves the plane near 5.55 s
    let output = tt(&[
        "simulate",
        "--param",
        "alpha=0.45",
        "--param",
        "I1=2.56e-6",
        "--rtol",
        "1e-3",
        "--check",
    ]);
    assert_eq!(output.status.code(), Some(4), "{}", stderr(&output));
    let summary = stdout(&output);
    assert!(
        summary.contains("stop: the run reached its end time"),
        "{summary}"
    );
    assert!(
        summary.contains("the rerun stops with lift_off at t = 5.55"),
        "{summary}"
    );
}

#[test]
fn a_check_double_precision_cannot_serve_is_refused() {
    let output = tt(&["simulate", "--rtol", "1e-14", "--check"]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    assert!(stderr(&output).contains("--check reruns at rtol 1.0e-16"));
    let output = tt(&["simulate", "--check-tolerance", "1e-2"]);
    assert_eq!(output.status.code(), Some(2));
    let output = tt(&["simulate", "--check", "--check-tolerance", "-1"]);
    assert_eq!(output.status.code(), Some(2));
}

#[test]
fn a_checked_sweep_marks_the_cells_whose_class_depends_on_the_tolerance() {
    // alpha = 0.45 (gamma = 0.8): inverted at rtol 1e-3, a lift-off at every
    // rtol <= 1e-4; alpha = 0.3 (gamma = 0.8 too) stays upright at both
    let path = temp_path("checked_sweep", "sweep.csv");
    let definition = [
        "sweep",
        "--list",
        "alpha=0.3,0.45",
        "--param",
        "I1=2.56e-6",
        "--rtol",
        "1e-3",
        "--check",
    ];
    let mut args = definition.to_vec();
    args.extend(["--output", path.to_str().unwrap()]);
    let output = tt(&args);
    assert_eq!(output.status.code(), Some(4), "{}", stderr(&output));
    assert!(
        stdout(&output).contains("--check: 1 of the 2 runs made here change class at rtol 1e-5")
    );
    // the phase diagram of a checked grid crosses the cells that change
    let plot = temp_path("checked_sweep", "phase.svg");
    let grid = temp_path("checked_sweep", "grid.csv");
    let output = tt(&[
        "sweep",
        "--list",
        "alpha=0.3,0.45",
        "--list",
        "gamma=0.8",
        "--rtol",
        "1e-3",
        "--check",
        "--output",
        grid.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(4), "{}", stderr(&output));
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(
        svg.contains("another class at rtol = 1×10⁻⁵ (1)"),
        "the legend"
    );
    let csv = std::fs::read_to_string(&path).unwrap();
    let mut lines = csv.lines();
    assert!(lines.next().unwrap().ends_with(" --check"), "{csv}");
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let class = header.iter().position(|c| *c == "class").unwrap();
    let checked = header.iter().position(|c| *c == "class_at_check").unwrap();
    let cells: Vec<(String, String)> = lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (f[class].to_string(), f[checked].to_string())
        })
        .collect();
    assert_eq!(
        cells,
        [
            ("not_inverted".to_string(), "not_inverted".to_string()),
            ("inverted".to_string(), "lift_off".to_string())
        ]
    );
    // its parts merge to the same rows, and a damaged check column is refused
    let parts: Vec<_> = (1..=2)
        .map(|k| {
            let part = temp_path("checked_sweep", &format!("part{k}.csv"));
            let shard = format!("{k}/2");
            let mut args = definition.to_vec();
            args.extend(["--shard", &shard, "--output", part.to_str().unwrap()]);
            tt(&args);
            part
        })
        .collect();
    let merged = temp_path("checked_sweep", "merged.csv");
    let merge = || {
        tt(&[
            "sweep",
            "merge",
            parts[0].to_str().unwrap(),
            parts[1].to_str().unwrap(),
            "--output",
            merged.to_str().unwrap(),
        ])
    };
    let output = merge();
    // the merged sweep has the changed cell too
    assert_eq!(output.status.code(), Some(4), "{}", stderr(&output));
    assert!(stdout(&output).contains("--check: 1 of the 2 runs change class"));
    let rows = |text: &str| text.lines().skip(2).map(String::from).collect::<Vec<_>>();
    assert_eq!(rows(&std::fs::read_to_string(&merged).unwrap()), rows(&csv));
    let damaged = std::fs::read_to_string(&parts[1])
        .unwrap()
        .replace(",lift_off\n", ",lifted\n");
    std::fs::write(&parts[1], damaged).unwrap();
    let output = merge();
    assert_eq!(output.status.code(), Some(2));
    assert!(
        stderr(&output).contains("class_at_check is \"lifted\""),
        "{}",
        stderr(&output)
    );
    // at the default tolerance the class does not change
    let output = tt(&[
        "sweep",
        "--list",
        "alpha=0.3,0.45",
        "--param",
        "I1=2.56e-6",
        "--t-end",
        "6",
        "--check",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(stdout(&output).contains("--check: 0 of the 2 runs"));
}

#[test]
fn a_checked_run_writes_the_check_in_its_json() {
    let path = temp_path("checked_json", "run.json");
    let output = tt(&[
        "simulate",
        "--t-end",
        "2",
        "--rtol",
        "1e-3",
        "--check",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(4), "{}", stderr(&output));
    let document: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    let outcome = &document["outcome"];
    assert_eq!(outcome["trusted"], serde_json::Value::Bool(false));
    assert_eq!(outcome["check"]["agrees"], serde_json::Value::Bool(false));
    assert_eq!(outcome["check"]["rtol"].as_f64(), Some(1e-5));
    assert!(outcome["check"]["trajectory_difference"].as_f64().unwrap() > 1e-3);
    // without --check there is no check
    let output = tt(&[
        "simulate",
        "--t-end",
        "0.1",
        "--output",
        path.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0));
    let document: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert!(document["outcome"].get("check").is_none());
}
