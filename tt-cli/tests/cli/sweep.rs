//! End-to-end tests of `tt sweep` and `tt sweep merge` through the binary:
//! the classes against the paper's conditions, shards merged byte for byte,
//! determinism, and bad input.

use crate::support;

use std::path::Path;

use support::{assert_usage_error, stderr, temp_path, tt};

/// A small, quick sweep (debug builds): the tippe top over (alpha, gamma).
const SMALL: [&str; 8] = [
    "--grid",
    "alpha=0.2:0.4:4",
    "--grid",
    "gamma=0.5:1.5:7",
    "--rtol",
    "1e-6",
    "--t-end",
    "12",
];

/// Runs `tt sweep` with `args` and `--output path`, expecting success.
fn sweep(args: &[&str], path: &Path) -> String {
    let mut argv = vec!["sweep"];
    argv.extend(args);
    argv.extend(["--output", path.to_str().unwrap()]);
    let output = tt(&argv);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    std::fs::read_to_string(path).expect("read the sweep's CSV")
}

/// The rows of a sweep's CSV as fields (after its two header lines).
fn rows(csv: &str) -> Vec<Vec<String>> {
    csv.lines()
        .skip(2)
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

/// Where the paper puts a top (alpha, gamma) spun as tt simulate's default
/// (theta = 0.1, omega3 = 155, the paper's m, g, R, I3): the region by the
/// conditions 1 - alpha < gamma < 1 + alpha and |lambda| > lambda_thres,
/// computed here by hand from the paper's formulas.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Region {
    /// gamma < 1 - alpha: the upright spin is the only stable state (no inversion).
    Below,
    /// Inside the interval and above the threshold: must invert.
    Inverts,
    /// Inside the interval, below the threshold: not forced.
    BelowThreshold,
    /// gamma > 1 + alpha: cannot turn all the way over.
    Above,
}

fn region(alpha: f64, gamma: f64) -> Region {
    let (m, g, r) = (0.02, 9.81, 0.02);
    let i3 = 0.4 * m * r * r;
    let (theta, omega3): (f64, f64) = (0.1, 155.0);
    if gamma <= 1.0 - alpha {
        return Region::Below;
    }
    if gamma >= 1.0 + alpha {
        return Region::Above;
    }
    // lambda = -L . a with L = I3 omega3 e3 (no other rotation), a = R (alpha e3 - ez)
    let lambda = (i3 * omega3 * r * (theta.cos() - alpha)).abs();
    let threshold = (m * g * r.powi(3) * i3 * alpha).sqrt() * (1.0 + alpha).powi(2)
        / (1.0 + alpha - gamma).sqrt();
    if lambda > threshold {
        Region::Inverts
    } else {
        Region::BelowThreshold
    }
}

#[test]
fn classes_agree_with_the_papers_conditions_away_from_the_boundaries() {
    let path = temp_path("sweep-classes", "classes.csv");
    let csv = sweep(&SMALL, &path);
    let rows = rows(&csv);
    let (na, ng) = (4, 7);
    assert_eq!(rows.len(), na * ng);
    let alphas: Vec<f64> = (0..na).map(|i| 0.2 + 0.2 * i as f64 / 3.0).collect();
    let gammas: Vec<f64> = (0..ng).map(|j| 0.5 + j as f64 / 6.0).collect();
    let mut checked = 0;
    for (i, &alpha) in alphas.iter().enumerate() {
        for (j, &gamma) in gammas.iter().enumerate() {
            let row = &rows[i * ng + j];
            assert_eq!(row[0], (i * ng + j).to_string());
            let here = region(alpha, gamma);
            // more than one grid step from every boundary: the neighbours
            // one step away along each axis are in the same region
            let far = [(-1, 0), (1, 0), (0, -1), (0, 1)].iter().all(|(di, dj)| {
                let (a, b) = (i as i32 + di, j as i32 + dj);
                !(0..na as i32).contains(&a)
                    || !(0..ng as i32).contains(&b)
                    || region(alphas[a as usize], gammas[b as usize]) == here
            });
            if !far {
                continue;
            }
            let class = row[3].as_str();
            match here {
                // a top that must invert may leave the plane on its way
                // over, once past pi/2 (outside the paper's model, which
                // keeps the contact): lift_off with the crossing time
                Region::Inverts => assert!(
                    class == "inverted" || (class == "lift_off" && !row[4].is_empty()),
                    "{row:?}"
                ),
                Region::Below => assert_eq!(class, "not_inverted", "{row:?}"),
                Region::Above => assert!(class == "tumbling" || class == "not_inverted", "{row:?}"),
                Region::BelowThreshold => assert_ne!(class, "inverted", "{row:?}"),
            }
            checked += 1;
            eprintln!("checked alpha = {alpha}, gamma = {gamma}: {here:?}, {class}");
        }
    }
    assert!(
        checked >= 8,
        "only {checked} points away from the boundaries"
    );
}

#[test]
fn merged_shards_equal_the_whole_sweep_and_runs_are_deterministic() {
    let small = &SMALL[..];
    let whole = temp_path("sweep-shards", "whole.csv");
    let again = temp_path("sweep-shards", "again.csv");
    let one_thread = temp_path("sweep-shards", "one.csv");
    let expected = sweep(small, &whole);
    assert_eq!(sweep(small, &again), expected, "two runs differ");
    let mut single = small.to_vec();
    single.extend(["--threads", "1"]);
    assert_eq!(
        sweep(&single, &one_thread),
        expected,
        "1 and 2 threads differ"
    );
    let mut parts = Vec::new();
    for i in 1..=3 {
        let path = temp_path("sweep-shards", &format!("part{i}.csv"));
        let mut args = small.to_vec();
        let shard = format!("{i}/3");
        args.extend(["--shard", &shard]);
        let part = sweep(&args, &path);
        assert!(
            part.lines()
                .next()
                .unwrap()
                .ends_with(&format!(" --shard {i}/3"))
        );
        parts.push(path);
    }
    let merged = temp_path("sweep-shards", "merged.csv");
    let plot = temp_path("sweep-shards", "merged.svg");
    // in any order
    let output = tt(&[
        "sweep",
        "merge",
        parts[2].to_str().unwrap(),
        parts[0].to_str().unwrap(),
        parts[1].to_str().unwrap(),
        "--output",
        merged.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert_eq!(std::fs::read(&merged).unwrap(), expected.as_bytes());
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(
        svg.contains("<svg") && svg.contains("γ = 1 − α"),
        "{svg:.200}"
    );
    // missing, duplicated, mismatched parts
    let p = |i: usize| parts[i].to_str().unwrap();
    assert_usage_error(&tt(&["sweep", "merge", p(0), p(1)]), "parts missing: 3/3");
    assert_usage_error(
        &tt(&["sweep", "merge", p(0), p(0), p(1), p(2)]),
        "given twice",
    );
    let other = temp_path("sweep-shards", "other.csv");
    let mut args = small.to_vec();
    args.extend(["--shard", "3/3", "--param", "mu=0.2"]);
    sweep(&args, &other);
    assert_usage_error(
        &tt(&["sweep", "merge", p(0), p(1), other.to_str().unwrap()]),
        "another sweep",
    );
    let halves = temp_path("sweep-shards", "half.csv");
    let mut args = small.to_vec();
    args.extend(["--shard", "2/2"]);
    sweep(&args, &halves);
    assert_usage_error(
        &tt(&["sweep", "merge", p(0), halves.to_str().unwrap()]),
        "different shardings",
    );
}

#[test]
fn a_failing_run_is_classified_and_the_sweep_goes_on() {
    let path = temp_path("sweep-invalid", "invalid.csv");
    // alpha = 1.5 makes no tippe top (0 <= alpha < 1)
    let csv = sweep(
        &[
            "--list",
            "alpha=0.3,1.5",
            "--rtol",
            "1e-6",
            "--t-end",
            "0.5",
        ],
        &path,
    );
    let rows = rows(&csv);
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[1][2], "invalid");
    assert_eq!(rows[1][10], "not_started");
    assert!(csv.contains("alpha"), "{csv}");
    assert!(!csv.contains("NaN"), "{csv}");
}

#[test]
fn bad_input_exits_with_2_and_says_why() {
    let path = temp_path("sweep-bad", "bad.csv");
    let out = path.to_str().unwrap();
    for (args, expected) in [
        (vec!["--grid", "alpha=0.1:0.5:0"], "no points"),
        (vec!["--grid", "alpha=0.5:0.1:3"], "reversed"),
        (vec!["--grid", "beta=0.1:0.5:3"], "unknown key \"beta\""),
        (
            vec!["--grid", "alpha=0.1:0.5:3", "--shard", "4/3"],
            "out of range",
        ),
        (
            vec!["--grid", "alpha=0.1:0.5:3", "--shard", "0/3"],
            "out of range",
        ),
        (vec![], "nothing to sweep"),
        (
            vec!["--grid", "alpha=0.1:0.5:3", "--plot", "map.svg"],
            "exactly two axes",
        ),
        (
            vec!["--grid", "gamma=0.8:1:3", "--grid", "I1=1e-6:2e-6:2"],
            "do not sweep I1",
        ),
        (
            vec!["--grid", "alpha=0.1:0.5:3", "--param", "mass=1"],
            "unknown param key",
        ),
    ] {
        let mut argv = vec!["sweep"];
        argv.extend(&args);
        argv.extend(["--output", out]);
        assert_usage_error(&tt(&argv), expected);
        assert!(!path.exists(), "{args:?} wrote the output");
    }
    let not_a_part = temp_path("sweep-bad", "not-a-part.csv");
    std::fs::write(&not_a_part, "t,theta\n0,0.1\n").unwrap();
    assert_usage_error(
        &tt(&["sweep", "merge", not_a_part.to_str().unwrap()]),
        "not a part of a sweep",
    );
}

#[test]
fn an_output_that_cannot_be_written_exits_with_1() {
    let output = tt(&[
        "sweep",
        "--grid",
        "alpha=0.1:0.5:2",
        "--output",
        "/nonexistent-folder/sweep.csv",
    ]);
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
    assert!(stderr(&output).contains("cannot be written"));
}

/// Writes the body file of the built-in `body` (from the compiled body's own
/// description, with `tt simulate`'s defaults, as tests/body_files.rs does)
/// to `path`.
fn write_body_file<B: tt_model::ContactBody>(body: tt_app::registry::BodyName, path: &Path) {
    let description =
        tt_symbolic::Description::parse(B::description()).expect("the description reads");
    let defaults = body.default_parameters();
    let text = tt_description::text::body_file(&description, &|name| {
        defaults.iter().find(|(n, _)| *n == name).map(|(_, v)| *v)
    });
    std::fs::write(path, text).expect("write the body file");
}

/// The tippe top's body file, written for the test `test`.
fn tippe_top_file(test: &str) -> String {
    let path = temp_path(test, "tippe-top.body");
    write_body_file::<tt_model::TippeTop>(tt_app::registry::BodyName::TippeTop, &path);
    path.to_str().unwrap().to_string()
}

/// The lines of a CSV after its definition line.
fn after_definition(csv: &str) -> Vec<&str> {
    csv.lines().skip(1).collect()
}

#[test]
fn a_body_file_sweeps_to_the_rows_of_its_compiled_body() {
    let file = tippe_top_file("sweep-file-same");
    // a 2 x 3 grid, with gamma (I1 from the file's I3) and a run that makes no top
    let grid = [
        "--list",
        "alpha=0.3,1.5",
        "--grid",
        "gamma=0.8:1.2:3",
        "--t-end",
        "2",
    ];
    let compiled = sweep(&grid, &temp_path("sweep-file-same", "compiled.csv"));
    let mut args = vec!["--body-file", file.as_str()];
    args.extend(grid);
    let interpreted = sweep(&args, &temp_path("sweep-file-same", "file.csv"));
    assert_eq!(after_definition(&interpreted), after_definition(&compiled));
    assert_eq!(rows(&compiled).len(), 6);
    // the runs of a top integrated, those of alpha = 1.5 (no top) refused by both
    for row in rows(&compiled) {
        assert_eq!(row[3] == "invalid", row[2] == "1.5", "{compiled}");
    }
    // the definition names the file and the hash of its content
    let bytes = std::fs::read(&file).unwrap();
    let hash = tt_app::sweep::fingerprint::hex(tt_app::sweep::fingerprint::fnv1a(&bytes));
    let first = interpreted.lines().next().unwrap();
    assert!(
        first.starts_with(&format!(
            "# tt sweep --body-file {file} --body-file-hash {hash} --t-end 2 "
        )),
        "{first}"
    );
    assert!(!first.contains("--body tippe-top"), "{first}");
}

#[test]
fn bad_body_files_and_keys_exit_with_2_and_say_why() {
    let path = temp_path("sweep-file-bad", "bad.csv");
    let out = path.to_str().unwrap();
    let file = tippe_top_file("sweep-file-bad");
    let malformed = temp_path("sweep-file-bad", "malformed.body");
    std::fs::write(
        &malformed,
        "parameters = (m = 1, g = 9.81, R = 0.02, I1 = 1, I3 = 1, mu = 0.3)\n\
         shape = sphere(R) inertia = axisymmetric(I1, I3)\nfriction = viscous(mu)\n",
    )
    .unwrap();
    let malformed = malformed.to_str().unwrap();
    let no_default = temp_path("sweep-file-bad", "no-default.body");
    std::fs::write(
        &no_default,
        "parameters = (m = 0.02, g = 9.81, R, I1, I3 = 3.2e-6, mu = 0.3)\n\
         shape = sphere(R)\ninertia = axisymmetric(I1, I3)\nfriction = viscous(mu)\n",
    )
    .unwrap();
    let no_default = no_default.to_str().unwrap();
    let cylinder = temp_path("sweep-file-bad", "cylinder.body");
    write_body_file::<tt_model::EccentricCylinder>(
        tt_app::registry::BodyName::EccentricCylinder,
        &cylinder,
    );
    let cylinder = cylinder.to_str().unwrap();
    let missing = temp_path("sweep-file-bad", "missing.body");
    let missing = missing.to_str().unwrap();
    let spaced = temp_path("sweep-file-bad", "a top.body");
    std::fs::copy(&file, &spaced).unwrap();
    let spaced = spaced.to_str().unwrap();
    let malformed_at = format!("{malformed}:2:19");
    for (args, expected) in [
        (
            vec!["--body-file", malformed, "--grid", "mu=0.1:0.3:2"],
            malformed_at.as_str(),
        ),
        (
            vec!["--body-file", missing, "--grid", "mu=0.1:0.3:2"],
            "cannot read the body file",
        ),
        (
            vec![
                "--body",
                "tippe-top",
                "--body-file",
                &file,
                "--grid",
                "mu=0.1:0.3:2",
            ],
            "cannot be used with",
        ),
        (
            vec!["--body-file", &file, "--grid", "beta=0.1:0.3:2"],
            "unknown key \"beta\" for tippe-top; expected one of m, g, R, alpha, I1, I3, mu, \
             gamma, init.theta, init.theta_dot, init.phi_dot, init.omega3, init.nu_x, init.nu_y",
        ),
        (
            vec![
                "--body-file",
                &file,
                "--grid",
                "mu=0.1:0.3:2",
                "--param",
                "a=1",
            ],
            "unknown param key \"a\"",
        ),
        (
            vec!["--body-file", no_default, "--grid", "mu=0.1:0.3:2"],
            "param R has no default for no-default; pass --param R=VALUE",
        ),
        (
            vec![
                "--body-file",
                cylinder,
                "--grid",
                "mu=0.1:0.3:2",
                "--form",
                "vector",
            ],
            "--form vector: the body cylinder has only the Euler form",
        ),
        (
            vec!["--body-file", spaced, "--grid", "mu=0.1:0.3:2"],
            "cannot hold a path with white space",
        ),
        (
            vec![
                "--body-file",
                &file,
                "--body-file-hash",
                "0123456789abcdef",
                "--grid",
                "mu=0.1:0.3:2",
            ],
            "not the file the sweep was defined with",
        ),
    ] {
        let mut argv = vec!["sweep"];
        argv.extend(&args);
        argv.extend(["--t-end", "0.1", "--output", out]);
        assert_usage_error(&tt(&argv), expected);
        assert!(!path.exists(), "{args:?} wrote the output");
    }
    // a parameter without a default is fine where it is swept or given (I1 by gamma)
    for given in [
        &["--grid", "R=0.02:0.03:2", "--param", "I1=3.2e-6"][..],
        &["--list", "gamma=0.9,1.1", "--param", "R=0.02"],
    ] {
        let mut args = vec!["--body-file", no_default, "--t-end", "0.1"];
        args.extend(given);
        let rows = rows(&sweep(&args, &path));
        assert_eq!(rows.len(), 2);
        assert!(rows.iter().all(|r| r[2] == "not_inverted"), "{rows:?}");
    }
}

#[test]
fn shards_of_a_body_file_sweep_merge_to_the_whole_and_an_edited_file_is_refused() {
    let file = tippe_top_file("sweep-file-shards");
    // the spin varies fastest: a thread builds a body per value of mu, not per run
    let small = [
        "--body-file",
        file.as_str(),
        "--grid",
        "mu=0.1:0.3:2",
        "--list",
        "init.omega3=100,155,200",
        "--t-end",
        "1",
    ];
    let whole = sweep(&small, &temp_path("sweep-file-shards", "whole.csv"));
    let mut single = small.to_vec();
    single.extend(["--threads", "1"]);
    let one = sweep(&single, &temp_path("sweep-file-shards", "one.csv"));
    assert_eq!(one, whole, "1 and 2 threads differ");
    let parts: Vec<String> = (1..=3)
        .map(|i| {
            let path = temp_path("sweep-file-shards", &format!("part{i}.csv"));
            let shard = format!("{i}/3");
            let mut args = small.to_vec();
            args.extend(["--shard", &shard]);
            sweep(&args, &path);
            path.to_str().unwrap().to_string()
        })
        .collect();
    let merged = temp_path("sweep-file-shards", "merged.csv");
    let plot = temp_path("sweep-file-shards", "merged.svg");
    let output = tt(&[
        "sweep",
        "merge",
        &parts[1],
        &parts[2],
        &parts[0],
        "--output",
        merged.to_str().unwrap(),
        "--plot",
        plot.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    assert_eq!(std::fs::read_to_string(&merged).unwrap(), whole);
    // a body from a file has no analytic boundaries on its phase diagram
    let svg = std::fs::read_to_string(&plot).unwrap();
    assert!(
        svg.contains("<svg") && !svg.contains("γ = 1 − α"),
        "{svg:.200}"
    );
    // the file edited: a part run against it is of another sweep, and the
    // parts run before no longer merge against it
    let original = std::fs::read_to_string(&file).unwrap();
    std::fs::write(&file, format!("{original}# edited\n")).unwrap();
    let edited = temp_path("sweep-file-shards", "edited.csv");
    let mut args = small.to_vec();
    args.extend(["--shard", "3/3"]);
    sweep(&args, &edited);
    let edited = edited.to_str().unwrap();
    assert_usage_error(
        &tt(&["sweep", "merge", edited, &parts[0], &parts[1]]),
        "another sweep",
    );
    assert_usage_error(
        &tt(&["sweep", "merge", &parts[0], &parts[1], &parts[2]]),
        "not the file the sweep was defined with",
    );
}
