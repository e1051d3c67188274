//! Outputs and sweeps that must not lose or overwrite data: an output that is an input, a link, a signal during a sweep or a final write, a damaged merge part, sweeps in constant memory.

use crate::support;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use support::{assert_usage_error, stderr, stdout, temp_path, tt};

/// A quick sweep (debug builds) of `n` x 4 runs.
fn quick(n: usize) -> Vec<String> {
    [
        "sweep",
        "--grid",
        &format!("alpha=0.2:0.4:{n}"),
        "--grid",
        "gamma=0.5:1.5:4",
        "--rtol",
        "1e-6",
        "--t-end",
        "0.3",
    ]
    .map(str::to_string)
    .to_vec()
}

/// `args` and then `more`, as `tt` takes them.
fn with<'a>(args: &'a [String], more: &[&'a str]) -> Vec<&'a str> {
    args.iter()
        .map(String::as_str)
        .chain(more.iter().copied())
        .collect()
}

/// The names in `dir`, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// A fresh, empty folder for a test.
fn folder(test: &str) -> PathBuf {
    let dir = temp_path(test, "x").parent().unwrap().to_path_buf();
    let _ = fs::remove_dir_all(&dir);
    fs::create_dir_all(&dir).unwrap();
    dir
}

/// The example egg's description, copied to `path`.
fn egg_at(path: &Path) -> String {
    let egg = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples/bodies/egg.body");
    let text = fs::read_to_string(egg).unwrap();
    fs::write(path, &text).unwrap();
    text
}

fn s(path: &Path) -> &str {
    path.to_str().unwrap()
}

#[test]
fn a_sweep_output_that_is_not_csv_is_refused_before_any_work() {
    let dir = folder("data-ext");
    let svg = dir.join("s.svg");
    let args = quick(2);
    let output = tt(&with(&args, &["--output", s(&svg), "--plot", s(&svg)]));
    assert_usage_error(&output, "--output");
    assert_usage_error(&output, "give a path ending in .csv");
    assert!(!stdout(&output).contains("wrote"), "{}", stdout(&output));
    assert!(names(&dir).is_empty(), "{:?}", names(&dir));
    let merged = tt(&[
        "sweep",
        "merge",
        "p1.csv",
        "--output",
        s(&dir.join("m.json")),
    ]);
    assert_usage_error(&merged, "give a path ending in .csv");
}

#[cfg(unix)]
#[test]
fn a_sweep_output_and_plot_that_are_one_file_are_refused() {
    let dir = folder("data-two-outputs");
    let csv = dir.join("a.csv");
    let svg = dir.join("a.svg");
    fs::write(&csv, "kept").unwrap();
    fs::hard_link(&csv, &svg).unwrap();
    let args = quick(2);
    let output = tt(&with(&args, &["--output", s(&csv), "--plot", s(&svg)]));
    assert_usage_error(&output, "are the same file");
    assert_eq!(fs::read_to_string(&csv).unwrap(), "kept");
    assert_eq!(names(&dir), ["a.csv", "a.svg"]);
}

#[test]
fn simulate_refuses_an_output_that_is_its_body_file() {
    let dir = folder("data-simulate-input");
    let body = dir.join("e2.csv");
    let text = egg_at(&body);
    let output = tt(&["simulate", "--body-file", s(&body), "--output", s(&body)]);
    assert_usage_error(&output, "is the --body-file");
    assert!(
        stderr(&output).matches("e2.csv").count() >= 2,
        "{}",
        stderr(&output)
    );
    assert_eq!(fs::read_to_string(&body).unwrap(), text);
    // spelled another way, and as the plot
    let again = dir.join(".").join("e2.csv");
    let output = tt(&["simulate", "--body-file", s(&body), "--plot", s(&again)]);
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    assert_eq!(fs::read_to_string(&body).unwrap(), text);
    assert_eq!(names(&dir), ["e2.csv"]);
}

#[cfg(unix)]
#[test]
fn simulate_refuses_an_output_hard_linked_to_its_body_file() {
    let dir = folder("data-simulate-hard");
    let body = dir.join("egg.body");
    let text = egg_at(&body);
    let hard = dir.join("run.csv");
    fs::hard_link(&body, &hard).unwrap();
    let output = tt(&["simulate", "--body-file", s(&body), "--output", s(&hard)]);
    assert_usage_error(&output, "is the --body-file");
    assert_eq!(fs::read_to_string(&body).unwrap(), text);
}

#[test]
fn sweep_refuses_an_output_that_is_its_body_file() {
    let dir = folder("data-sweep-input");
    let body = dir.join("egg.csv");
    let text = egg_at(&body);
    let output = tt(&[
        "sweep",
        "--body-file",
        s(&body),
        "--list",
        "omega3=10,20",
        "--output",
        s(&body),
    ]);
    assert_usage_error(&output, "is the --body-file");
    assert_eq!(fs::read_to_string(&body).unwrap(), text);
    assert_eq!(names(&dir), ["egg.csv"]);
}

#[test]
fn surface_refuses_an_output_that_is_its_trajectory() {
    let dir = folder("data-surface-input");
    let trajectory = dir.join("tr.svg");
    fs::write(&trajectory, "t,theta\n").unwrap();
    let output = tt(&[
        "surface",
        "--trajectory",
        s(&trajectory),
        "--output",
        s(&trajectory),
    ]);
    assert_usage_error(&output, "is the --trajectory");
    assert_eq!(fs::read_to_string(&trajectory).unwrap(), "t,theta\n");
}

/// The parts 1/2 and 2/2 of `quick(n)` in `dir`.
fn two_parts(dir: &Path, n: usize) -> (PathBuf, PathBuf) {
    let args = quick(n);
    let paths = (dir.join("p1.csv"), dir.join("p2.csv"));
    for (shard, path) in [("1/2", &paths.0), ("2/2", &paths.1)] {
        let output = tt(&with(&args, &["--shard", shard, "--output", s(path)]));
        assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    }
    paths
}

#[test]
fn merge_refuses_an_output_that_is_one_of_its_parts() {
    let dir = folder("data-merge-input");
    let (p1, p2) = two_parts(&dir, 2);
    let before = fs::read_to_string(&p1).unwrap();
    let spelled = dir.join(".").join("p1.csv");
    let output = tt(&["sweep", "merge", s(&p1), s(&p2), "--output", s(&spelled)]);
    assert_usage_error(&output, "is the part");
    assert_eq!(fs::read_to_string(&p1).unwrap(), before);
}

#[cfg(unix)]
#[test]
fn an_output_that_is_a_symbolic_link_is_refused_and_its_target_kept() {
    let dir = folder("data-link");
    let body = dir.join("egg.body");
    let text = egg_at(&body);
    let link = dir.join("out.csv");
    std::os::unix::fs::symlink("egg.body", &link).unwrap();
    let output = tt(&["simulate", "--t-end", "0.01", "--output", s(&link)]);
    assert_usage_error(&output, "is a symbolic link");
    let args = quick(2);
    let output = tt(&with(&args, &["--output", s(&link)]));
    assert_usage_error(&output, "is a symbolic link");
    assert_eq!(fs::read_to_string(&body).unwrap(), text);
    assert!(
        fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(names(&dir), ["egg.body", "out.csv"]);
}

/// Sends `signal` (`INT`, `TERM`) to the process `pid`.
fn kill(signal: &str, pid: u32) {
    let status = Command::new("kill")
        .args([&format!("-{signal}"), &pid.to_string()])
        .status()
        .expect("run kill");
    assert!(status.success());
}

/// The lines of the temporary files in `dir` (the sweep's file being written).
fn temporary_lines(dir: &Path) -> usize {
    names(dir)
        .iter()
        .filter(|n| n.ends_with(".tmp"))
        .map(|n| {
            fs::read_to_string(dir.join(n))
                .map(|t| t.lines().count())
                .unwrap_or(0)
        })
        .sum()
}

/// Starts `tt args`, waits until its CSV being written has a row (however
/// long that takes: nothing here depends on the machine's speed), sends it
/// `signal` (SIGTERM twice) and gives its exit status and stderr.
fn interrupt(args: &[&str], dir: &Path, signal: &str) -> (Option<i32>, String) {
    let child = Command::new(env!("CARGO_BIN_EXE_tt"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start tt");
    let started = Instant::now();
    while temporary_lines(dir) < 3 {
        assert!(
            started.elapsed() < Duration::from_secs(600),
            "no row written in 10 minutes"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    kill(signal, child.id());
    if signal == "TERM" {
        // twice, as `timeout` sends it (to the process and to its group)
        kill(signal, child.id());
    }
    let output = child.wait_with_output().expect("wait for tt");
    (output.status.code(), stderr(&output))
}

#[test]
fn sigint_during_a_sweep_writes_the_finished_rows_and_resume_completes_them() {
    let dir = folder("data-sigint");
    // 2000 runs: seconds of work after the first row, so the signal comes
    // long before the end
    let args = quick(500);
    let part = dir.join("s.csv");
    let (code, message) = interrupt(&with(&args, &["--output", s(&part)]), &dir, "INT");
    assert_eq!(code, Some(130), "{message}");
    assert!(message.contains("interrupted by SIGINT"), "{message}");
    assert!(message.contains("--resume"), "{message}");
    // no temporary left, and the part holds a prefix of the rows
    assert_eq!(names(&dir), ["s.csv"]);
    let text = fs::read_to_string(&part).unwrap();
    let rows = text.lines().count() - 2;
    assert!((1..2000).contains(&rows), "{rows} rows");
    assert!(text.ends_with('\n'));
    // merge reads every row as valid and asks for the rest
    let merged = tt(&["sweep", "merge", s(&part)]);
    assert_usage_error(&merged, &format!("no row for run {rows}"));
    // the command the message gives completes it
    let resume = tt(&with(&args, &["--resume", s(&part), "--output", s(&part)]));
    assert_eq!(resume.status.code(), Some(0), "{}", stderr(&resume));
    assert!(
        stdout(&resume).contains(&format!("{rows} runs taken from --resume")),
        "{}",
        stdout(&resume)
    );
    let whole = dir.join("whole.csv");
    let output = tt(&with(&args, &["--output", s(&whole)]));
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let resumed = fs::read_to_string(&part).unwrap();
    assert_eq!(resumed, fs::read_to_string(&whole).unwrap());
    let merged = tt(&["sweep", "merge", s(&part)]);
    assert_eq!(merged.status.code(), Some(0), "{}", stderr(&merged));
    assert_eq!(names(&dir), ["s.csv", "whole.csv"]);
}

#[test]
fn sigterm_during_a_sweep_part_writes_a_valid_part() {
    let dir = folder("data-sigterm");
    let args = quick(500);
    let part = dir.join("p.csv");
    let (code, message) = interrupt(
        &with(&args, &["--shard", "2/3", "--output", s(&part)]),
        &dir,
        "TERM",
    );
    assert_eq!(code, Some(143), "{message}");
    assert!(message.contains("interrupted by SIGTERM"), "{message}");
    assert_eq!(names(&dir), ["p.csv"]);
    let text = fs::read_to_string(&part).unwrap();
    assert!(text.lines().next().unwrap().ends_with("--shard 2/3"));
    let rows = text.lines().count() - 2;
    assert!(rows >= 1, "{text}");
    // the rows are part 2/3's: runs 1, 4, 7, ...
    for (k, line) in text.lines().skip(2).enumerate() {
        assert!(line.starts_with(&format!("{},", 1 + 3 * k)), "{line}");
    }
}

#[test]
fn resume_refuses_a_part_of_another_sweep_or_a_damaged_one() {
    let dir = folder("data-resume-refused");
    let (p1, _) = two_parts(&dir, 2);
    let args = quick(3);
    let out = dir.join("out.csv");
    let output = tt(&with(
        &args,
        &["--shard", "1/2", "--resume", s(&p1), "--output", s(&out)],
    ));
    assert_usage_error(&output, "not a part of this sweep");
    let args = quick(2);
    let text = fs::read_to_string(&p1).unwrap();
    fs::write(&p1, &text[..text.len() - 20]).unwrap();
    let output = tt(&with(
        &args,
        &["--shard", "1/2", "--resume", s(&p1), "--output", s(&out)],
    ));
    assert_usage_error(&output, "p1.csv:");
    assert!(!out.exists());
}

/// `text` with line `n` (1-based) changed by `edit`.
fn edit_line(text: &str, n: usize, edit: impl Fn(&str) -> String) -> String {
    text.lines()
        .enumerate()
        .map(|(i, l)| if i + 1 == n { edit(l) } else { l.to_string() } + "\n")
        .collect()
}

#[test]
fn merge_refuses_a_truncated_part_extra_fields_and_changed_keys() {
    let dir = folder("data-merge-damaged");
    let (p1, p2) = two_parts(&dir, 2);
    let good = fs::read_to_string(&p2).unwrap();
    let merge = || tt(&["sweep", "merge", s(&p1), s(&p2)]);
    assert_eq!(merge().status.code(), Some(0), "{}", stderr(&merge()));
    let last = good.lines().count();
    // cut short, as `truncate -s -20` does
    fs::write(&p2, &good[..good.len() - 20]).unwrap();
    assert_usage_error(&merge(), &format!("p2.csv:{last}"));
    // a field too many
    fs::write(&p2, edit_line(&good, 3, |l| format!("{l},1"))).unwrap();
    assert_usage_error(&merge(), "p2.csv:3 (part 2/2): the row of run 1");
    assert_usage_error(&merge(), "fields where the header has");
    // a key changed: gamma of run 1 is 0.8333333333333333
    fs::write(
        &p2,
        edit_line(&good, 3, |l| l.replacen(",0.8333333333333333,", ",0.9,", 1)),
    )
    .unwrap();
    assert_ne!(fs::read_to_string(&p2).unwrap(), good);
    assert_usage_error(
        &merge(),
        "gamma is \"0.9\" where run 1 of the sweep has 0.8333333333333333",
    );
    // a number that is not one
    let numbers = edit_line(&good, 4, |l| {
        let mut fields: Vec<&str> = l.split(',').collect();
        fields[9] = "3.96e";
        fields.join(",")
    });
    fs::write(&p2, numbers).unwrap();
    assert_usage_error(&merge(), "p2.csv:4");
    assert_usage_error(&merge(), "not a number as the sweep writes it");
}

#[test]
fn a_signal_during_the_json_write_is_reported() {
    let dir = folder("data-json-signal");
    let json = dir.join("run.json");
    for (signal, code) in [("SIGINT", 130), ("SIGTERM", 143)] {
        let output = Command::new(env!("CARGO_BIN_EXE_tt"))
            .args(["simulate", "--t-end", "0.05", "--output", s(&json)])
            .env("TT_TEST_SIGNAL_DURING_WRITE", signal)
            .output()
            .expect("start tt");
        assert_eq!(output.status.code(), Some(code), "{}", stderr(&output));
        assert!(
            stderr(&output).contains(&format!("{signal} arrived while the outputs were written")),
            "{}",
            stderr(&output)
        );
        assert!(stdout(&output).contains(&format!("signal: {signal} arrived")));
        // the file written whole: a JSON document that parses to its end
        let text = fs::read_to_string(&json).unwrap();
        assert!(text.trim_end().ends_with('}'), "{text}");
        assert_eq!(names(&dir), ["run.json"]);
    }
}

#[test]
fn threads_are_capped_at_the_number_of_runs() {
    let dir = folder("data-threads");
    let out = dir.join("s.csv");
    let output = tt(&[
        "sweep",
        "--list",
        "alpha=0.3,0.35",
        "--t-end",
        "0.1",
        "--rtol",
        "1e-6",
        "--threads",
        "10000",
        "--output",
        s(&out),
    ]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let summary = stdout(&output);
    assert!(summary.contains("on 2 threads"), "{summary}");
    assert!(
        summary.contains("--threads 10000 lowered to 2, one thread a run"),
        "{summary}"
    );
}

#[test]
fn a_latin_hypercube_above_its_cap_is_refused_with_a_sentence() {
    let dir = folder("data-lhs");
    let output = tt(&[
        "sweep",
        "--lhs",
        "100000000",
        "--range",
        "alpha=0.1:0.5",
        "--output",
        s(&dir.join("l.csv")),
    ]);
    assert_usage_error(&output, "at most 10000000 samples");
    assert!(names(&dir).is_empty());
}

#[cfg(unix)]
#[test]
fn a_sweep_reads_only_a_regular_body_file_of_bounded_size() {
    let dir = folder("data-body-size");
    let out = dir.join("s.csv");
    let output = tt(&[
        "sweep",
        "--body-file",
        "/dev/zero",
        "--list",
        "omega3=1,2",
        "--output",
        s(&out),
    ]);
    assert_usage_error(&output, "not a regular file");
    let big = dir.join("big.body");
    fs::write(&big, vec![b' '; 2 << 20]).unwrap();
    let output = tt(&[
        "sweep",
        "--body-file",
        s(&big),
        "--list",
        "omega3=1,2",
        "--output",
        s(&out),
    ]);
    assert_usage_error(&output, "more than the limit of 1048576");
    assert!(!out.exists());
}
