//! Helpers of the end-to-end tests of `tt simulate`: running the binary,
//! temporary paths, reading its output.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs `tt` with `args`.
pub fn tt(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_tt"))
        .args(args)
        .output()
        .expect("start tt")
}

/// A fresh path in a per-test temporary directory.
pub fn temp_path(test: &str, file: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tt-cli-test-{}-{test}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("create the temporary directory");
    let path = dir.join(file);
    let _ = std::fs::remove_file(&path);
    path
}

pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

pub fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

/// Asserts a usage error: exit status 2, a message, no panic.
pub fn assert_usage_error(output: &Output, expected: &str) {
    let message = stderr(output);
    assert_eq!(output.status.code(), Some(2), "{message}");
    assert!(message.contains(expected), "{message}");
    assert!(!message.contains("panicked"), "{message}");
}
