//! End-to-end tests of `tt surface` and `tt potential`: the real binary, the
//! SVG's text read back (axis labels, tick labels, legend values), not its pixels.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use tt_model::analysis::TippeTopAnalysis;

/// Runs `tt` with `args` in `dir`.
fn tt_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tt"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("start tt")
}

/// A fresh per-test temporary directory.
fn temp_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tt-figures-cli-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create the temporary directory");
    dir
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// A text element of the SVG: its text-anchor and its content.
struct Text {
    anchor: String,
    content: String,
}

/// The text elements of an SVG written by plotters.
fn texts(svg: &str) -> Vec<Text> {
    svg.split("<text")
        .skip(1)
        .filter_map(|chunk| {
            let (attributes, rest) = chunk.split_once('>')?;
            let (content, _) = rest.split_once("</text>")?;
            let anchor = attributes
                .split("text-anchor=\"")
                .nth(1)
                .and_then(|a| a.split('"').next())
                .unwrap_or("")
                .to_string();
            Some(Text {
                anchor,
                content: content.trim().to_string(),
            })
        })
        .collect()
}

/// A tick label as a number: "−0.5", "3π/4", "1.5".
fn tick_value(label: &str) -> Option<f64> {
    let label = label.replace('−', "-");
    if let Some((numerator, denominator)) = label.split_once('π') {
        let numerator = match numerator {
            "" => 1.0,
            "-" => -1.0,
            n => n.parse().ok()?,
        };
        let denominator: f64 = match denominator.strip_prefix('/') {
            Some(d) => d.parse().ok()?,
            None if denominator.is_empty() => 1.0,
            None => return None,
        };
        return Some(numerator * std::f64::consts::PI / denominator);
    }
    label.parse().ok()
}

/// The power of ten of an axis label "D [×10⁻³ kg m²/s]" (1 without one).
fn factor(texts: &[Text], prefix: &str) -> f64 {
    let Some(text) = texts.iter().find(|t| t.content.starts_with(prefix)) else {
        return 1.0;
    };
    let Some((_, rest)) = text.content.split_once("×10") else {
        return 1.0;
    };
    let digits: String = rest
        .chars()
        .take_while(|c| "⁻⁰¹²³⁴⁵⁶⁷⁸⁹".contains(*c))
        .map(|c| match c {
            '⁻' => '-',
            c => char::from_digit(
                "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|d| d == c).unwrap() as u32,
                10,
            )
            .unwrap(),
        })
        .collect();
    10f64.powi(digits.parse().unwrap_or(0))
}

/// The numeric labels with the given anchor: "middle" for the x axis' ticks,
/// "end" for the y axes', times the power of ten of the axis whose label
/// starts with `axis`.
fn ticks(texts: &[Text], anchor: &str, axis: &str) -> Vec<f64> {
    let factor = factor(texts, axis);
    texts
        .iter()
        .filter(|t| t.anchor == anchor)
        .filter_map(|t| tick_value(&t.content))
        .map(|v| v * factor)
        .collect()
}

fn min_max(values: &[f64]) -> (f64, f64) {
    values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        })
}

/// The paper's top and its inversion at lambda = 10 lambda_thres.
fn paper() -> (TippeTopAnalysis, f64) {
    let analysis = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    let lambda = 10.0 * analysis.lambda_threshold().unwrap();
    (analysis, lambda)
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-4 * a.abs().max(b.abs())
}

#[test]
fn surface_is_written_with_its_axes_and_the_inversion() {
    let dir = temp_dir("surface");
    let output = tt_in(&dir, &["surface"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let svg = std::fs::read_to_string(dir.join("surface.svg")).expect("surface.svg by default");
    let texts = texts(&svg);
    for label in [
        "D [×10⁻³ kg m²/s]",
        "λ [×10⁻⁵ kg m³/s]",
        "F [J]",
        "spinning line θ = 0 (upright)",
        "spinning line θ = π (inverted), drawn white",
    ] {
        assert!(
            texts.iter().any(|t| t.content == label),
            "no text {label:?}"
        );
    }
    let (analysis, lambda) = paper();
    let ends = analysis.inversion_at_jellett(lambda).unwrap();
    // the D axis covers the inversion from D_1 to D_0
    let (low, high) = min_max(&ticks(&texts, "middle", "D ["));
    assert!(
        low <= ends.d1 && high >= ends.d0,
        "D ticks [{low}, {high}] do not cover [{}, {}]",
        ends.d1,
        ends.d0
    );
    // the lambda axis reaches the inversion's lambda and the threshold is marked
    let lambda_ticks = ticks(&texts, "end", "λ [");
    assert!(lambda_ticks.iter().any(|&t| t >= lambda));
    assert!(lambda_ticks.contains(&0.0));
    let summary = String::from_utf8_lossy(&output.stdout).to_string();
    let marked = summary
        .split_once("inversion at lambda = ")
        .expect("the inversion in the summary")
        .1;
    let numbers: Vec<f64> = marked
        .split([' ', ':', ',', '\n'])
        .filter_map(|w| w.parse().ok())
        .collect();
    assert_eq!(numbers.len(), 3, "{summary}");
    assert!(close(numbers[0], lambda), "{summary}");
    assert!(close(numbers[1], ends.d0), "{summary}");
    assert!(close(numbers[2], ends.d1), "{summary}");
    assert!(
        texts
            .iter()
            .any(|t| t.content.starts_with("inversion at λ = 3.458×10⁻⁵ kg m³/s"))
    );
    let threshold = analysis.lambda_threshold().unwrap();
    assert!(
        texts
            .iter()
            .any(|t| t.content == "λ_thres = 3.458×10⁻⁶ kg m³/s (dashed)")
    );
    assert!((threshold - 3.458e-6).abs() < 1e-9);
    // the heat map: at least one cell per grid point
    assert!(svg.matches("<rect").count() >= 120 * 80);
    let summary = String::from_utf8_lossy(&output.stdout);
    assert!(
        summary.starts_with("tt surface: wrote surface.svg"),
        "{summary}"
    );
}

#[test]
fn potential_has_curves_from_d0_to_d1_and_the_path_of_the_minimum() {
    let dir = temp_dir("potential");
    let path = dir.join("fig4.svg");
    let output = tt_in(
        &dir,
        &[
            "potential",
            "--output",
            path.to_str().unwrap(),
            "--curves",
            "7",
        ],
    );
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let svg = std::fs::read_to_string(&path).expect("the figure was written");
    let texts = texts(&svg);
    for label in ["θ [rad]", "V [J]", "minimum of V: (θ_min, F(D, λ))"] {
        assert!(
            texts.iter().any(|t| t.content == label),
            "no text {label:?}"
        );
    }
    let (analysis, lambda) = paper();
    let ends = analysis.inversion_at_jellett(lambda).unwrap();
    // one legend entry per curve, D from D_0 down to D_1
    let ds: Vec<f64> = texts
        .iter()
        .filter_map(|t| t.content.strip_prefix("D = "))
        .filter_map(|t| t.strip_suffix(" kg m²/s"))
        .filter_map(|t| {
            let t = t.replace('−', "-");
            match t.split_once("×10") {
                Some((m, e)) => {
                    let e = factor(
                        &[Text {
                            anchor: String::new(),
                            content: format!("×10{e}"),
                        }],
                        "×",
                    );
                    Some(m.parse::<f64>().ok()? * e)
                }
                None => t.parse().ok(),
            }
        })
        .collect();
    assert_eq!(ds.len(), 7, "{ds:?}");
    assert!(close(ds[0], ends.d0) && close(ds[6], ends.d1), "{ds:?}");
    assert!(ds.windows(2).all(|w| w[1] < w[0]), "{ds:?}");
    // theta over (0, pi)
    let (low, high) = min_max(&ticks(&texts, "middle", "θ ["));
    assert!((0.0..0.5).contains(&low) && high > 2.5 && high <= std::f64::consts::PI);
    // V spans the minima from F(D_1) (inverted) to F(D_0) (upright)
    let f0 = analysis.minimal_surface(ends.d0, lambda).unwrap().value;
    let f1 = analysis.minimal_surface(ends.d1, lambda).unwrap().value;
    let span = f0 - f1;
    let (low, high) = min_max(&ticks(&texts, "end", "V ["));
    assert!(
        high >= f0 && high <= f0 + 0.6 * span,
        "V ticks up to {high}, F(D_0) = {f0}"
    );
    assert!(
        low >= f1 - 0.1 * span && low <= f1 + 0.2 * span,
        "V ticks from {low}, F(D_1) = {f1}"
    );
    let summary = String::from_utf8_lossy(&output.stdout);
    assert!(summary.contains("7 curves"), "{summary}");
}

#[test]
fn figures_follow_the_parameters_and_lambda() {
    let dir = temp_dir("params");
    let output = tt_in(
        &dir,
        &["potential", "--param", "alpha=0.2", "--lambda", "2e-5"],
    );
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let svg = std::fs::read_to_string(dir.join("potential.svg")).expect("potential.svg by default");
    let mut top = TippeTopAnalysis::paper_top();
    top.alpha = 0.2;
    let ends = TippeTopAnalysis::new(&top)
        .unwrap()
        .inversion_at_jellett(2e-5)
        .unwrap();
    let summary = String::from_utf8_lossy(&output.stdout);
    assert!(
        summary.contains(&format!("D_0 = {:.4e}", ends.d0)),
        "{summary}"
    );
    assert!(
        summary.contains(&format!("D_1 = {:.4e}", ends.d1)),
        "{summary}"
    );
    assert!(svg.contains("α = 0.2"), "the caption names the parameters");
    // without a threshold, --lambda makes the surface all the same; the top
    // cannot invert (gamma = 1.5625 > 1 + alpha), so no inversion is marked
    let output = tt_in(
        &dir,
        &[
            "surface", "--param", "I1=5e-6", "--lambda", "1e-5", "--output", "flat.svg",
        ],
    );
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(
        stderr(&output).starts_with(
            "tt surface: note: this top cannot invert: gamma = I1/I3 = 1.5625 is outside \
             (1 - alpha, 1 + alpha) = (0.7000, 1.3000); the surface and its spinning lines are drawn"
        ),
        "{}",
        stderr(&output)
    );
    let svg = std::fs::read_to_string(dir.join("flat.svg")).expect("flat.svg");
    assert!(svg.contains("spinning line θ = π (inverted)"));
    assert!(!svg.contains("inversion at λ"));
    assert!(String::from_utf8_lossy(&output.stdout).contains("no inversion marked"));
}

#[test]
fn below_the_threshold_the_figures_are_drawn_with_a_note() {
    let dir = temp_dir("below");
    let (analysis, _) = paper();
    let threshold = analysis.lambda_threshold().unwrap();
    for figure in ["surface", "potential"] {
        let output = tt_in(&dir, &[figure, "--lambda", "1e-6"]);
        assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
        assert_eq!(
            stderr(&output),
            format!(
                "tt {figure}: note: lambda = 1.0000e-6 kg m^3/s is not above lambda_thres = {threshold:.4e} kg m^3/s: \
                 the inverted spinning position is not the only stable one, so this spin does not force \
                 the top to invert; D_0 -> D_1 is drawn where an inversion would go\n"
            )
        );
        assert!(dir.join(format!("{figure}.svg")).exists());
        // above it, no note
        let output = tt_in(&dir, &[figure, "--lambda", "1e-5"]);
        assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
        assert_eq!(stderr(&output), "");
    }
    let svg = std::fs::read_to_string(dir.join("surface.svg")).unwrap();
    assert!(svg.contains("inversion at λ = 1×10⁻⁵ kg m³/s"));
}

/// Asserts a usage error: exit status 2, a message, no panic, no figure.
fn assert_usage_error(dir: &Path, args: &[&str], expected: &str) {
    assert_error(dir, args, 2, expected);
}

/// Asserts a failure with exit status `code` and a message on stderr
/// containing `expected` (one line, a sentence, unless it is clap's), no
/// panic, nothing on stdout.
fn assert_error(dir: &Path, args: &[&str], code: i32, expected: &str) {
    let output = tt_in(dir, args);
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(code), "{args:?}: {message}");
    assert!(message.contains(expected), "{args:?}: {message}");
    assert!(!message.contains("panicked"), "{args:?}: {message}");
    if !message.starts_with("error:") {
        assert_eq!(message.lines().count(), 1, "{args:?}: {message}");
        assert!(
            !message.contains("Error("),
            "{args:?}: Debug output {message}"
        );
    }
    assert!(output.stdout.is_empty(), "{args:?}");
}

/// The names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn bad_input_is_a_usage_error() {
    let dir = temp_dir("bad");
    for figure in ["surface", "potential"] {
        assert_usage_error(
            &dir,
            &[figure, "--param", "mass=1"],
            "unknown param key \"mass\"",
        );
        assert_usage_error(
            &dir,
            &[figure, "--param", "alpha=1.5"],
            "tt {figure}: bad parameters: the parameter alpha = 1.5 breaks the rule alpha < 1"
                .replace("{figure}", figure)
                .as_str(),
        );
        assert_usage_error(
            &dir,
            &[
                figure, "--param", "R=0", "--param", "I1=1e-6", "--param", "I3=1e-6",
            ],
            "the parameter R = 0 breaks the rule R > 0",
        );
        // R = 0 makes the default moments of inertia 0: the message says so
        assert_usage_error(
            &dir,
            &[figure, "--param", "R=0"],
            "the parameter I1 = 0 breaks the rule I1 > 0 (I1 was not given: it defaults to 235/625 m R^2)",
        );
        assert_usage_error(
            &dir,
            &[figure, "--param", "m=x"],
            "the value of m is not a number",
        );
        assert_usage_error(
            &dir,
            &[figure, "--lambda", "-1"],
            "must be a finite number > 0",
        );
        assert_usage_error(
            &dir,
            &[figure, "--output", "figure.pdf"],
            "--output figure.pdf: unknown extension \"pdf\"; the figure is written as SVG (.svg) or PNG (.png)",
        );
        assert_usage_error(&dir, &[figure, "--bogus"], "--bogus");
    }
    // gamma > 1 + alpha: the surface has no default lambda, the potential
    // no inversion to draw
    assert_usage_error(
        &dir,
        &["surface", "--param", "I1=5e-6"],
        "no threshold of lambda: 1 + alpha - gamma",
    );
    assert_usage_error(&dir, &["surface", "--param", "I1=5e-6"], "pass --lambda");
    for lambda in [&[][..], &["--lambda", "1e-5"]] {
        let mut args = vec!["potential", "--param", "I1=5e-6"];
        args.extend(lambda);
        assert_usage_error(
            &dir,
            &args,
            "tt potential: this top cannot invert: gamma = I1/I3 = 1.5625 is outside \
             (1 - alpha, 1 + alpha) = (0.7000, 1.3000): the figure is the potential along an inversion",
        );
    }
    assert_usage_error(&dir, &["potential", "--curves", "1"], "--curves");
    assert_usage_error(&dir, &["potential", "--curves", "100"], "--curves");
    let written: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert!(written.is_empty(), "a bad command wrote {written:?}");
}

#[test]
fn parameters_that_make_no_rigid_body_are_refused_as_by_simulate() {
    let dir = temp_dir("rules");
    for figure in ["surface", "potential"] {
        // I3 > 2 I1: no rigid body has these moments of inertia
        assert_usage_error(
            &dir,
            &[figure, "--param", "I3=1"],
            &format!(
                "tt {figure}: bad parameters: the parameter I3 = 1 breaks the rule I3 <= 2*I1 \
                 (the moments of inertia of a rigid body obey the triangle inequality)"
            ),
        );
        // mu plays no part in the figures, but a negative one makes no top
        assert_usage_error(
            &dir,
            &[figure, "--param", "mu=-0.1"],
            &format!(
                "tt {figure}: bad parameters: the parameter mu = -0.1 breaks the rule mu >= 0"
            ),
        );
        // a given I1 that the defaulted I3 breaks
        assert_usage_error(
            &dir,
            &[figure, "--param", "I1=1e-7"],
            "breaks the rule I3 <= 2*I1 (the moments of inertia of a rigid body obey the triangle inequality) \
             (I3 was not given: it defaults to 2/5 m R^2)",
        );
    }
    // the same words as tt simulate's
    let simulate = tt_in(&dir, &["simulate", "--param", "I3=1", "--t-end", "0.001"]);
    assert_eq!(simulate.status.code(), Some(2));
    let surface = tt_in(&dir, &["surface", "--param", "I3=1"]);
    assert_eq!(
        stderr(&simulate).replace("tt simulate:", ""),
        stderr(&surface).replace("tt surface:", "")
    );
    assert_eq!(names(&dir), Vec::<String>::new());
}

#[test]
fn alpha_zero_has_no_inversion() {
    let dir = temp_dir("alpha0");
    // no threshold, so no default lambda
    assert_usage_error(
        &dir,
        &["surface", "--param", "alpha=0"],
        "tt surface: no threshold of lambda: alpha = 0 puts the centre of mass at the centre of the sphere, \
         where the upright and the inverted spinning positions are mirror images \
         and no spin makes the inverted one the only stable one; pass --lambda VALUE",
    );
    // the potential has no inversion to follow, with or without --lambda
    for lambda in [&[][..], &["--lambda", "2e-5"]] {
        let mut args = vec!["potential", "--param", "alpha=0"];
        args.extend(lambda);
        assert_usage_error(
            &dir,
            &args,
            "tt potential: this top cannot invert: with alpha = 0 the centre of mass is at the centre of the sphere \
             and the interval (1 - alpha, 1 + alpha) where gamma = I1/I3 must lie is empty",
        );
    }
    assert_eq!(names(&dir), Vec::<String>::new());
    // the surface at a given lambda: drawn, symmetric, without an inversion, and said so
    let output = tt_in(&dir, &["surface", "--param", "alpha=0", "--lambda", "2e-5"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert!(
        stderr(&output).starts_with("tt surface: note: this top cannot invert: with alpha = 0"),
        "{}",
        stderr(&output)
    );
    assert!(stderr(&output).contains("drawn, without an inversion"));
    let svg = std::fs::read_to_string(dir.join("surface.svg")).expect("surface.svg");
    assert!(!svg.contains("inversion at λ"));
    assert!(!svg.contains("λ_thres"));
    assert!(svg.contains("no inversion: γ = I₁/I₃ is outside (1 − α, 1 + α)"));
    let (low, high) = min_max(&ticks(&texts(&svg), "middle", "D ["));
    assert!(
        low < 0.0 && high > 0.0 && close(-low, high),
        "D ticks [{low}, {high}]"
    );
    let summary = String::from_utf8_lossy(&output.stdout);
    assert!(summary.contains("no inversion marked"), "{summary}");
    assert!(summary.contains("lambda in [0, 2.5000e-5]"), "{summary}");
}

#[test]
fn an_unwritable_output_is_an_io_error() {
    let dir = temp_dir("io");
    std::fs::create_dir(dir.join("folder.svg")).unwrap();
    let missing = dir.join("no/such/dir/figure.svg");
    for figure in ["surface", "potential"] {
        assert_error(
            &dir,
            &[figure, "--output", missing.to_str().unwrap()],
            1,
            &format!(
                "tt {figure}: cannot write {}: No such file or directory (os error 2)",
                missing.display()
            ),
        );
        assert_error(
            &dir,
            &[figure, "--output", "folder.svg"],
            1,
            &format!("tt {figure}: cannot write folder.svg: Is a directory (os error 21)"),
        );
        // the output is opened before anything is computed: at a lambda
        // where the figure is not finite, the path is what fails
        for path in [missing.to_str().unwrap(), "folder.svg"] {
            assert_error(
                &dir,
                &[figure, "--lambda", "1e300", "--output", path],
                1,
                &format!("cannot write {path}"),
            );
        }
        // but the arguments are checked first
        assert_usage_error(
            &dir,
            &[figure, "--param", "I3=1", "--output", "folder.svg"],
            "bad parameters",
        );
    }
    // nothing was left in the folders
    assert_eq!(names(&dir), ["folder.svg"]);
    assert!(names(&dir.join("folder.svg")).is_empty());
}

#[test]
fn a_failed_figure_leaves_the_old_file_and_no_temporary_one() {
    let dir = temp_dir("atomic");
    for figure in ["surface", "potential"] {
        let path = dir.join(format!("{figure}.svg"));
        std::fs::write(&path, "old").unwrap();
        // opened, then the computation fails: not finite at this lambda
        assert_usage_error(&dir, &[figure, "--lambda", "1e300"], "is not finite");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old");
        // a run that succeeds replaces it whole, by a rename: a hard link
        // to the old file (as a reader holding it open) keeps the old content
        let link = dir.join(format!("{figure}-old.svg"));
        std::fs::hard_link(&path, &link).unwrap();
        let output = tt_in(&dir, &[figure]);
        assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(std::fs::read_to_string(&link).unwrap(), "old");
    }
    assert_eq!(
        names(&dir),
        [
            "potential-old.svg",
            "potential.svg",
            "surface-old.svg",
            "surface.svg"
        ]
    );
}
