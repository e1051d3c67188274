//! The `--param`/`--init` and positive-number parsers, and the whole
//! `tt simulate` command line, on arbitrary text: a value or a message, and
//! clap's usage errors exit with status 2. Never a panic.
#![no_main]

use clap::Parser;
use libfuzzer_sys::fuzz_target;
use tt::cli::Cli;
use tt_app::inputs::{parse_key_value, parse_positive};

fuzz_target!(|text: &str| {
    match parse_key_value(text) {
        Ok((key, value)) => {
            assert!(value.is_finite());
            assert!(!key.is_empty() && key.trim() == key);
        }
        Err(message) => assert!(!message.is_empty()),
    }
    match parse_positive(text) {
        Ok(value) => assert!(value.is_finite() && value > 0.0),
        Err(message) => assert!(!message.is_empty()),
    }
    // the text split at NUL bytes gives the values of three options
    let mut parts = text.split('\0');
    let mut next = || parts.next().unwrap_or_default().to_string();
    let args = [
        "tt".to_string(),
        "simulate".to_string(),
        format!("--param={}", next()),
        format!("--init={}", next()),
        format!("--dt={}", next()),
    ];
    if let Err(e) = Cli::try_parse_from(args) {
        assert_eq!(e.exit_code(), 2, "{e}");
    }
});
