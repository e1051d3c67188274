//! Inputs that must not crash or exhaust the machine: deep or long body files, expressions that grow, files of any size or kind.
//!
//! Every reproduction runs the built `tt` as a process (its main thread has
//! the stack a user's has) and asserts exit status 2, a located sentence and
//! no death by a signal; none depends on the machine's speed: the budget of
//! the derivation counts work, not time.

use crate::support;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};
use support::{stderr, temp_path};
use tt_symbolic::{DerivedBody, Description, budget};

/// The egg's body file with its `shape` entry replaced by `shape`.
fn with_shape(shape: &str) -> String {
    format!(
        "parameters = (m = 0.05, g = 9.81, R = 0.02, c = 0.001, I1 = 1.3e-5, I3 = 8e-6, mu = 0.3)\n\
         shape = {shape}\n\
         inertia = axisymmetric(I1, I3)\n\
         friction = viscous(mu)\n"
    )
}

fn write(test: &str, name: &str, text: &str) -> PathBuf {
    let path = temp_path(test, name);
    std::fs::write(&path, text).expect("write the body file");
    path
}

/// Runs `tt args`, killed after 120 s (a hang is a failure, not a wait).
fn tt_bounded(args: &[&str]) -> Output {
    use std::io::Read;
    let mut child = Command::new(env!("CARGO_BIN_EXE_tt"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start tt");
    // read both pipes while waiting: a long message must not block the child
    let drain = |mut pipe: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            let _ = pipe.read_to_end(&mut bytes);
            bytes
        })
    };
    let out = drain(Box::new(child.stdout.take().expect("stdout")));
    let err = drain(Box::new(child.stderr.take().expect("stderr")));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("wait for tt") {
            break status;
        }
        if start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            let _ = child.wait();
            panic!("tt {args:?} did not finish in 120 s");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Output {
        status,
        stdout: out.join().expect("stdout read"),
        stderr: err.join().expect("stderr read"),
    }
}

/// Exit status 2 (not a signal), `expected` in the message, and the
/// message located at `path:line:column`.
fn refused_at_a_token(out: &Output, path: &Path, expected: &str) {
    let message = stderr(out);
    assert_eq!(out.status.code(), Some(2), "{:?}: {message}", out.status);
    assert!(message.contains(expected), "{message}");
    assert!(!message.contains("panicked"), "{message}");
    let at = format!("--> {}:", path.display());
    assert!(message.contains(&at), "not located: {message}");
}

#[test]
fn deep_or_long_body_files_are_refused_at_a_token_without_overflowing_the_stack() {
    let test = "deep_or_long";
    let cases = [
        // 3000 nested parentheses (6 KB): was a stack overflow (SIGABRT)
        (
            "parens",
            format!("sphere({}R{})", "(".repeat(3000), ")".repeat(3000)),
            "nested too deeply: more than 64 parentheses",
        ),
        // a sum of 10,000 terms (110 KB): a stack overflow after 209 s and 11 GB
        (
            "sum",
            format!("support(R{})", " + c*cos(theta)".repeat(10_000)),
            "more than 16384 tokens",
        ),
        // 10,000 signs: syn's parser recursed per sign
        (
            "signs",
            format!("sphere({}R)", "-".repeat(10_000)),
            "operators in a row",
        ),
        // 10,000 method calls: a stack overflow after 70 s and 9.8 GB
        (
            "methods",
            format!("sphere(R{})", ".sqrt()".repeat(10_000)),
            "more than 16384 tokens",
        ),
        // within the token limit, deeper than the engine's 256 levels
        (
            "sum300",
            format!("support(R{})", " + c*cos(theta)".repeat(300)),
            "nested too deeply: more than 256 operations",
        ),
        (
            "sqrt2000",
            format!("sphere(R{})", ".sqrt()".repeat(2000)),
            "nested too deeply: more than 256 operations",
        ),
    ];
    for (name, shape, expected) in cases {
        let path = write(test, &format!("{name}.body"), &with_shape(&shape));
        let path_text = path.to_str().expect("a UTF-8 path");
        for command in ["describe", "simulate"] {
            let out = tt_bounded(&[command, "--body-file", path_text]);
            refused_at_a_token(&out, &path, expected);
        }
    }
}

#[test]
fn expressions_that_grow_stop_within_the_budget_with_a_sentence() {
    let test = "grow";
    let nested_sqrt = |depth: usize| {
        let mut e = "cos(theta).powi(2)".to_string();
        for _ in 0..depth {
            e = format!("sqrt(1 + {e})");
        }
        format!("support(R + c*{e})")
    };
    let product = format!(
        "support(R + c*{})",
        (1..=16)
            .map(|k| format!("(1 + cos(theta)/{k})"))
            .collect::<Vec<_>>()
            .join("*")
    );
    let cases = [
        // depth 8: 3.7 GB at 120 s before
        nested_sqrt(8),
        // over 120 s before
        "support((R + c*cos(theta) + c*sin(theta)).powi(32) / R.powi(31))".to_string(),
        // 16 factors: 36.8 s before
        product,
    ];
    for (i, shape) in cases.iter().enumerate() {
        let path = write(test, &format!("grow{i}.body"), &with_shape(shape));
        let path_text = path.to_str().expect("a UTF-8 path");
        let first = tt_bounded(&["describe", "--body-file", path_text]);
        refused_at_a_token(&first, &path, "outgrew its budget of 100000000 units");
        assert!(
            stderr(&first).contains("budget = 1000000000"),
            "{}",
            stderr(&first)
        );
        // deterministic: the same sentence, at the same token, every time
        let again = tt_bounded(&["describe", "--body-file", path_text]);
        assert_eq!(stderr(&first), stderr(&again));
    }
}

#[test]
fn the_budget_is_overridden_in_the_description() {
    let test = "override";
    let egg = "support(R + c*cos(theta).powi(2))";
    let small = write(
        test,
        "small.body",
        &format!("{}budget = 1000\n", with_shape(egg)),
    );
    let out = tt_bounded(&["describe", "--body-file", small.to_str().unwrap()]);
    refused_at_a_token(&out, &small, "outgrew its budget of 1000 units");
    // the same body within the default budget, and within a larger one
    for budget in ["", "budget = 200_000_000\n"] {
        let path = write(test, "fits.body", &format!("{}{budget}", with_shape(egg)));
        let out = tt_bounded(&["describe", "--body-file", path.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    }
    for bad in ["budget = -1", "budget = 1.5", "budget = R", "budget = 0"] {
        let path = write(test, "bad.body", &format!("{}{bad}\n", with_shape(egg)));
        let out = tt_bounded(&["describe", "--body-file", path.to_str().unwrap()]);
        refused_at_a_token(&out, &path, "the budget is a whole number of units");
    }
}

#[test]
fn every_builtin_and_example_body_derives_well_inside_the_default_budget() {
    use tt_model::{
        ContactBody, EccentricCylinder, EulerDisk, EulerDiskGliding, GlidingHst, RollingTippeTop,
        SpinningEgg, TippeTop,
    };
    let builtin = [
        ("tippe-top", TippeTop::description()),
        ("gliding-hst", GlidingHst::description()),
        ("rolling-tippe-top", RollingTippeTop::description()),
        ("spinning-egg", SpinningEgg::description()),
        ("euler-disk", EulerDisk::description()),
        ("euler-disk-gliding", EulerDiskGliding::description()),
        ("eccentric-cylinder", EccentricCylinder::description()),
    ];
    let mut used = Vec::new();
    for (name, text) in builtin {
        let d = Description::parse(text).expect("the description reads");
        let (_, units) = DerivedBody::derive_within(d, budget::DEFAULT)
            .unwrap_or_else(|e| panic!("{name}: {}", e[0]));
        used.push((name.to_string(), units));
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/bodies");
    for file in ["egg.body", "coulomb-top.body"] {
        let body = tt_description::file::read(&root.join(file)).unwrap_or_else(|d| panic!("{d}"));
        used.push((file.to_string(), body.work));
    }
    for (name, units) in &used {
        println!("{name}: {units} units");
        // a margin of 10 at least (docs/engine.md lists the figures)
        assert!(
            units * 10 <= budget::DEFAULT,
            "{name} uses {units} of {}",
            budget::DEFAULT
        );
    }
}

#[test]
fn body_files_that_are_not_regular_files_or_too_large_are_refused_before_reading() {
    let test = "not_regular";
    let check = |path: &str, expected: &str| {
        for args in [
            vec!["describe", "--body-file", path],
            vec!["simulate", "--body-file", path],
            vec!["sweep", "--body-file", path, "--list", "m=0.05"],
        ] {
            let out = tt_bounded(&args);
            let message = stderr(&out);
            assert_eq!(out.status.code(), Some(2), "{args:?}: {message}");
            assert!(message.contains(expected), "{args:?}: {message}");
        }
    };
    // /dev/zero: 8.8 GB in 21 s before
    check("/dev/zero", "not a regular file");
    // a folder
    let folder = temp_path(test, "folder.body");
    std::fs::create_dir_all(&folder).unwrap();
    check(folder.to_str().unwrap(), "not a regular file but a folder");
    // a FIFO nobody writes to: hung before
    let fifo = temp_path(test, "fifo.body");
    let made = Command::new("mkfifo").arg(&fifo).status().expect("mkfifo");
    assert!(made.success());
    check(fifo.to_str().unwrap(), "not a regular file");
    // a file over 1 MiB, even one of comments
    let large = temp_path(test, "large.body");
    let mut text = with_shape("sphere(R)");
    text.push_str(
        &"# a comment of 63 characters, repeated until the file is large\n".repeat(17_000),
    );
    std::fs::write(&large, &text).unwrap();
    assert!(text.len() > 1 << 20);
    check(large.to_str().unwrap(), "more than the limit of 1048576");
}

#[test]
fn a_merge_part_whose_definition_names_dev_zero_is_refused_before_reading_it() {
    // 7.8 GB before the hash check, before: the body file is read as any body file is
    let test = "merge_dev_zero";
    let egg = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/bodies/egg.body");
    let body = temp_path(test, "egg.body");
    std::fs::copy(&egg, &body).unwrap();
    let part = temp_path(test, "p1.csv");
    let out = tt_bounded(&[
        "sweep",
        "--body-file",
        body.to_str().unwrap(),
        "--list",
        "mu=0.3",
        "--t-end",
        "0.05",
        "--output",
        part.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = std::fs::read_to_string(&part).unwrap();
    let (first, rest) = text.split_once('\n').unwrap();
    assert!(first.contains(body.to_str().unwrap()), "{first}");
    let edited = temp_path(test, "p2.csv");
    let first = first.replace(body.to_str().unwrap(), "/dev/zero");
    std::fs::write(&edited, format!("{first}\n{rest}")).unwrap();
    let merged = temp_path(test, "merged.csv");
    let out = tt_bounded(&[
        "sweep",
        "merge",
        edited.to_str().unwrap(),
        "--output",
        merged.to_str().unwrap(),
    ]);
    let message = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{message}");
    assert!(message.contains("not a regular file"), "{message}");
    assert!(!merged.exists());
}
