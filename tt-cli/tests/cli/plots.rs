//! End-to-end tests of the figures' new looks: `tt simulate --plot` (SVG and
//! PNG, the panels, the caption), `tt surface` and `tt potential` with and
//! without `--trajectory`, and every bad input of these flags (exit status 2
//! and a message naming the problem).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn tt_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tt"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("start tt")
}

fn temp_dir(test: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tt-plots-cli-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create the temporary directory");
    dir
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// The contents of the SVG's text elements.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|chunk| {
            let (_, rest) = chunk.split_once('>')?;
            let (content, _) = rest.split_once("</text>")?;
            let content = content
                .trim()
                .replace("&apos;", "'")
                .replace("&quot;", "\"")
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&");
            Some(content)
        })
        .collect()
}

/// The width and height of a PNG, from its IHDR chunk.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "not a PNG");
    assert_eq!(&bytes[12..16], b"IHDR");
    let word = |at: usize| u32::from_be_bytes(bytes[at..at + 4].try_into().unwrap());
    (word(16), word(20))
}

/// The width and height of the SVG's root element.
fn svg_size(svg: &str) -> (u32, u32) {
    let attribute = |name: &str| -> u32 {
        svg.split(&format!(" {name}=\""))
            .nth(1)
            .and_then(|rest| rest.split('"').next())
            .and_then(|v| v.parse().ok())
            .unwrap_or_else(|| panic!("no {name}"))
    };
    (attribute("width"), attribute("height"))
}

fn ok(output: &Output) {
    assert_eq!(output.status.code(), Some(0), "{}", stderr(output));
}

fn usage_error(dir: &Path, args: &[&str], expected: &str) {
    let output = tt_in(dir, args);
    let message = stderr(&output);
    assert_eq!(output.status.code(), Some(2), "{args:?}: {message}");
    assert!(message.contains(expected), "{args:?}: {message}");
    assert!(!message.contains("panicked"), "{args:?}: {message}");
}

#[test]
fn the_run_plot_in_svg_and_png() {
    let dir = temp_dir("run");
    ok(&tt_in(
        &dir,
        &["simulate", "--t-end", "0.5", "--plot", "run.svg"],
    ));
    let svg = std::fs::read_to_string(dir.join("run.svg")).unwrap();
    // five panels of 215 px under a caption of three lines
    assert_eq!(svg_size(&svg), (900, 16 + 60 + 5 * 215 + 45));
    // drawn at 4x under the nominal size: no staircase
    assert!(svg.contains("viewBox=\"0 0 3600 "), "{}", &svg[..200]);
    let texts = texts(&svg);
    for label in ["θ [rad]", "E [J]", "gₙ [N]", "ω₃ [rad/s]", "t [s]"] {
        assert!(
            texts.iter().any(|t| t == label),
            "no {label:?} in {texts:?}"
        );
    }
    // the conserved Jellett integral: its deviation, its value in full
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("λ − λ(0) [×10⁻") && t.ends_with(" kg m³/s]")),
        "{texts:?}"
    );
    assert!(
        texts
            .iter()
            .any(|t| t == "λ(0) = 6.89444131955802×10⁻⁶ kg m³/s"),
        "{texts:?}"
    );
    // the caption: body, parameters, initial state
    assert!(
        texts
            .iter()
            .any(|t| t.starts_with("Tippe top (tippe-top): DOP853"))
    );
    assert!(
        texts
            .iter()
            .any(|t| t.contains("α = 0.3") && t.contains("I₁ = 3.008×10⁻⁶ kg m²"))
    );
    assert!(texts.iter().any(|t| t.contains("ω₃ = 155 rad/s")));
    // no tick label in e-notation
    let e_notation = |t: &String| {
        let c: Vec<char> = t.chars().collect();
        c.windows(3)
            .any(|w| w[0].is_ascii_digit() && w[1] == 'e' && (w[2] == '-' || w[2].is_ascii_digit()))
    };
    assert!(!texts.iter().any(e_notation), "{texts:?}");
    ok(&tt_in(
        &dir,
        &["simulate", "--t-end", "0.5", "--plot", "run.PNG"],
    ));
    let png = std::fs::read(dir.join("run.PNG")).unwrap();
    assert_eq!(png_size(&png), (1800, 2 * (16 + 60 + 5 * 215 + 45)));
}

#[test]
fn panels_per_body_and_by_name() {
    let dir = temp_dir("panels");
    // the planar cylinder: no omega3 panel
    ok(&tt_in(
        &dir,
        &[
            "simulate",
            "--body",
            "eccentric-cylinder",
            "--t-end",
            "0.2",
            "--plot",
            "c.svg",
        ],
    ));
    let texts_c = texts(&std::fs::read_to_string(dir.join("c.svg")).unwrap());
    assert!(
        !texts_c.iter().any(|t| t.starts_with("ω₃ [")),
        "{texts_c:?}"
    );
    assert!(texts_c.iter().any(|t| t == "gₙ [N]"));
    let args = [
        "simulate",
        "--t-end",
        "0.2",
        "--plot",
        "p.svg",
        "--panels",
        "routh,nu,phi_dot",
        "--degrees",
    ];
    ok(&tt_in(&dir, &args));
    let svg = std::fs::read_to_string(dir.join("p.svg")).unwrap();
    assert_eq!(svg_size(&svg).1, 16 + 60 + 3 * 215 + 45);
    let texts = texts(&svg);
    for label in ["νₓ", "ν_y", "ν [m/s]", "φ̇ [rad/s]"] {
        assert!(
            texts.iter().any(|t| t == label),
            "no {label:?} in {texts:?}"
        );
    }
    assert!(texts.iter().any(|t| t.starts_with("D ")), "{texts:?}");
    ok(&tt_in(
        &dir,
        &[
            "simulate",
            "--t-end",
            "0.2",
            "--plot",
            "d.svg",
            "--panels",
            "theta",
            "--degrees",
        ],
    ));
    let texts = texts_of(&dir.join("d.svg"));
    assert!(texts.iter().any(|t| t == "θ [°]"), "{texts:?}");
}

#[test]
fn constant_and_undefined_quantities() {
    let dir = temp_dir("upright");
    // spinning upright: theta is 0 throughout, phi_dot undefined after the
    // first sample, omega3 constant
    let args = [
        "simulate",
        "--init",
        "theta=0",
        "--t-end",
        "0.2",
        "--plot",
        "u.svg",
        "--panels",
        "theta,phi_dot,omega3",
    ];
    ok(&tt_in(&dir, &args));
    let svg = std::fs::read_to_string(dir.join("u.svg")).unwrap();
    assert!(!svg.contains("NaN"));
    let texts = texts(&svg);
    // a flat line at 0 on an axis from -1 to 1, in plain radians
    assert!(texts.iter().any(|t| t == "θ [rad]"), "{texts:?}");
    assert!(texts.iter().any(|t| t == "−1") && texts.iter().any(|t| t == "1"));
    assert!(
        texts
            .iter()
            .any(|t| t == "φ̇ is not defined at 20 of 21 samples (the Euler angles are singular at θ = 0 and π)"),
        "{texts:?}"
    );
}

fn texts_of(path: &Path) -> Vec<String> {
    texts(&std::fs::read_to_string(path).unwrap())
}

#[test]
fn bad_panels_and_extensions_are_usage_errors() {
    let dir = temp_dir("bad");
    usage_error(
        &dir,
        &["simulate", "--plot", "a.svg", "--panels", "theta,omega"],
        "--panels: unknown panel \"omega\" for tippe-top; the valid panels are: theta, theta_dot, energy, \
         jellett, g_n, omega3, phi_dot, nu, rolling_energy, routh",
    );
    usage_error(
        &dir,
        &[
            "simulate",
            "--body",
            "eccentric-cylinder",
            "--plot",
            "a.svg",
            "--panels",
            "omega3",
        ],
        "unknown panel \"omega3\" for eccentric-cylinder",
    );
    usage_error(&dir, &["simulate", "--panels", "theta"], "--plot");
    usage_error(
        &dir,
        &["simulate", "--plot", "a.jpg"],
        "--plot a.jpg: unknown extension \"jpg\"",
    );
    usage_error(
        &dir,
        &["surface", "--output", "a.eps"],
        "unknown extension \"eps\"",
    );
    usage_error(
        &dir,
        &["potential", "--output", "a"],
        "--output a: no extension",
    );
    let written: Vec<_> = std::fs::read_dir(&dir).unwrap().collect();
    assert!(written.is_empty(), "a bad command wrote {written:?}");
}

#[test]
fn the_papers_figures_with_a_run() {
    let dir = temp_dir("trajectory");
    ok(&tt_in(
        &dir,
        &["simulate", "--t-end", "8", "--output", "run.csv"],
    ));
    for (figure, size) in [("surface", (1000, 820)), ("potential", (1100, 720))] {
        ok(&tt_in(
            &dir,
            &[figure, "--output", &format!("{figure}.png")],
        ));
        let png = std::fs::read(dir.join(format!("{figure}.png"))).unwrap();
        assert_eq!(png_size(&png), (2 * size.0, 2 * size.1));
        let output = tt_in(
            &dir,
            &[figure, "--output", "with.svg", "--trajectory", "run.csv"],
        );
        ok(&output);
        let svg = std::fs::read_to_string(dir.join("with.svg")).unwrap();
        assert_eq!(svg_size(&svg), size);
        let texts = texts(&svg);
        let legend = if figure == "surface" {
            "the run's path (D(t), λ(t))"
        } else {
            "the run: θ(t) at F(D(t), λ)"
        };
        assert!(texts.iter().any(|t| t == legend), "{texts:?}");
        assert!(String::from_utf8_lossy(&output.stdout).contains("801 rows"));
        // the figure's lambda is the run's
        assert!(
            texts.iter().any(|t| t.contains("λ = 6.894×10⁻⁶ kg m³/s")),
            "{texts:?}"
        );
    }
    let texts = texts_of(&dir.join("with.svg"));
    assert!(texts.iter().any(|t| t == "3π/4"), "{texts:?}");
}

#[test]
fn bad_trajectories_are_usage_errors() {
    let dir = temp_dir("bad-trajectory");
    ok(&tt_in(
        &dir,
        &[
            "simulate",
            "--body",
            "eccentric-cylinder",
            "--t-end",
            "0.1",
            "--output",
            "cylinder.csv",
        ],
    ));
    ok(&tt_in(
        &dir,
        &["simulate", "--t-end", "0.1", "--output", "top.csv"],
    ));
    std::fs::write(dir.join("short.csv"), "t,theta\n0,0.1\n").unwrap();
    for figure in ["surface", "potential"] {
        usage_error(
            &dir,
            &[figure, "--trajectory", "cylinder.csv"],
            "--trajectory cylinder.csv: missing column routh (a run of a tippe top is needed",
        );
        usage_error(
            &dir,
            &[figure, "--trajectory", "short.csv"],
            "missing columns theta_dot, phi_dot, omega3, nu_x, nu_y, routh, jellett",
        );
        usage_error(
            &dir,
            &[figure, "--trajectory", "none.csv"],
            "--trajectory none.csv: cannot be read",
        );
        usage_error(
            &dir,
            &[figure, "--trajectory", "top.csv", "--param", "m=0.03"],
            "the run was made with other parameters than the figure's",
        );
    }
    usage_error(
        &dir,
        &["potential", "--trajectory", "top.csv", "--lambda", "1e-5"],
        "is not the figure's --lambda",
    );
    usage_error(
        &dir,
        &["surface", "--trajectory", "top.csv", "--lambda", "1e-6"],
        "outside the figure's lambda axis",
    );
}
