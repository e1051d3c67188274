//! The diagnostics of every case under `tests/ui/`, checked without rustc.
//!
//! Each case `tests/ui/<category>/<name>.rs` is a small program with one item
//! carrying `#[derive(ContactBody)]`, and `<name>.stderr` is what rustc prints
//! when it compiles it. This test reads every case, parses it with
//! `syn::parse_file` (proc-macro2's `span-locations` gives its tokens their
//! line and column), runs on that item the expansion the macro runs
//! ([`crate::expand::derive`]), renders each error the way rustc does and
//! trybuild records it:
//!
//! ```text
//! error: <message>
//!  --> tests/ui/<category>/<name>.rs:<line>:<column>
//!   |
//! 7 | <the source line>
//!   |     ^^^^
//! ```
//!
//! (one block per error, in the order the macro emits them, separated by a
//! blank line), and compares the whole text with the `.stderr` file, byte for
//! byte. So the `.stderr` file is the one record of a case's diagnostics: the
//! few cases `tests/compile_fail.rs` still compiles with rustc (through
//! trybuild) are compared here too, with the same file. The `.stderr` files
//! hold only the macro's errors (rustc adds none of its own: the stub items of
//! `src/stub.rs` prevent follow-on errors, which the trybuild cases check).
//!
//! What is rendered: single-line spans only, carets from the span's first
//! column to its last (one caret for an empty span), lines of ASCII without
//! tabs (rustc's display widths are then the column counts). A case outside
//! that (a multi-line span, a tab, a wide character, an error at no location)
//! is reported as a mismatch saying so: such a case belongs in trybuild.
//!
//! All mismatching cases are reported in one failure. To rewrite the `.stderr`
//! files from the macro's current diagnostics (then read the diff):
//!
//! ```text
//! TT_DIAGNOSTICS=overwrite cargo test -p tt-derive --lib diagnostics
//! ```

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// The case files, `tests/ui/<category>/<name>.rs`, sorted.
fn case_files() -> Vec<PathBuf> {
    let ui = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/ui");
    let mut files = Vec::new();
    for category in std::fs::read_dir(&ui).expect("tests/ui is readable") {
        let category = category.expect("a directory entry").path();
        if !category.is_dir() {
            continue;
        }
        for file in std::fs::read_dir(&category).expect("a category is readable") {
            let file = file.expect("a directory entry").path();
            if file.extension().is_some_and(|e| e == "rs") {
                files.push(file);
            }
        }
    }
    files.sort();
    files
}

/// The item carrying `#[derive(ContactBody)]`, as the derive receives it
/// (rustc strips the `derive` attribute and keeps the others).
fn derive_input(file: &syn::File) -> Result<syn::DeriveInput, String> {
    let derives_contact_body = |attrs: &[syn::Attribute]| {
        attrs.iter().any(|a| {
            a.path().is_ident("derive")
                && a.parse_args_with(
                    syn::punctuated::Punctuated::<syn::Path, syn::Token![,]>::parse_terminated,
                )
                .is_ok_and(|paths| paths.iter().any(|p| p.is_ident("ContactBody")))
        })
    };
    let mut found = file.items.iter().filter_map(|item| {
        let (attrs, tokens) = match item {
            syn::Item::Struct(s) => (&s.attrs, quote::ToTokens::to_token_stream(s)),
            syn::Item::Enum(e) => (&e.attrs, quote::ToTokens::to_token_stream(e)),
            syn::Item::Union(u) => (&u.attrs, quote::ToTokens::to_token_stream(u)),
            _ => return None,
        };
        derives_contact_body(attrs).then_some(tokens)
    });
    let tokens = found
        .next()
        .ok_or("no item carries #[derive(ContactBody)]")?;
    if found.next().is_some() {
        return Err("more than one item carries #[derive(ContactBody)]".into());
    }
    let mut input: syn::DeriveInput = syn::parse2(tokens).map_err(|e| e.to_string())?;
    input.attrs.retain(|a| !a.path().is_ident("derive"));
    Ok(input)
}

/// One error as rustc prints it, `path` being the case's path from the crate.
fn render_error(path: &str, lines: &[&str], error: &syn::Error) -> Result<String, String> {
    let message = error.to_string();
    let span = error.span();
    let (start, end) = (span.start(), span.end());
    if start.line == 0 {
        return Err(format!("the error `{message}` has no location"));
    }
    if start.line != end.line {
        return Err(format!(
            "the error `{message}` spans lines {} to {}: multi-line spans are not rendered here",
            start.line, end.line
        ));
    }
    if message.contains('\n') {
        return Err(format!(
            "the error `{message}` has several lines: not rendered here"
        ));
    }
    let source = lines
        .get(start.line - 1)
        .ok_or_else(|| format!("the error `{message}` is past the end of the file"))?
        .trim_end();
    if !source.is_ascii() || source.contains('\t') {
        return Err(format!(
            "the error `{message}` is on a line with a tab or a non-ASCII character: not rendered here"
        ));
    }
    let number = start.line.to_string();
    let gutter = " ".repeat(number.len());
    let (shown, left) = window(source, start.column, end.column, number.len());
    let carets = "^".repeat(end.column.saturating_sub(start.column).max(1));
    Ok(format!(
        "error: {message}\n{gutter}--> {path}:{}:{}\n{gutter} |\n{number} | {}\n{gutter} | {}{carets}\n",
        start.line,
        start.column + 1,
        shown.trim_end(),
        " ".repeat(start.column - left),
    ))
}

/// The part of a source line rustc shows for a span from column `start` to
/// `end` (0-based, on that line, which is ASCII), and the column where the
/// shown part starts: a long line is cut to the terminal's width (140 columns
/// where rustc knows no terminal, as under trybuild, less the gutter of
/// `number_len + 3`), with `...` over the cut ends. This is rustc_errors'
/// `Margin` (`compute`, then `draw_line`) for one span without label.
fn window(source: &str, start: usize, end: usize, number_len: usize) -> (String, usize) {
    let len = source.len();
    let column_width = 140 - (number_len + 3);
    let leading = if source.trim().is_empty() {
        0
    } else {
        len - source.trim_start().len()
    };
    // the margins of `Margin::new`, with its padding of 6 for the `...`
    let whitespace_left = leading.saturating_sub(6);
    let span_left = start.min(end).saturating_sub(6);
    let span_right = start.max(end) + 6;
    let label_right = end + 6;
    // `Margin::compute`
    let mut left = if whitespace_left > 20 {
        whitespace_left - 16
    } else {
        0
    };
    let mut right = len.max(left);
    if right - left > column_width {
        if label_right.saturating_sub(whitespace_left) <= column_width {
            left = whitespace_left;
            right = left + column_width;
        } else if label_right - span_left <= column_width {
            let padding = (column_width - (label_right - span_left)) / 2;
            left = span_left.saturating_sub(padding);
            right = left + column_width;
        } else if span_right - span_left <= column_width {
            let padding = (column_width - (span_right - span_left)) / 5 * 2;
            left = span_left.saturating_sub(padding);
            right = left + column_width;
        } else {
            left = span_left;
            right = span_right;
        }
    }
    // `draw_line`
    let shown_left = left.min(len);
    let shown_right = if len.saturating_sub(left) <= column_width {
        len
    } else {
        len.min(right)
    };
    let mut shown = source[shown_left..shown_right].to_string();
    if left > 0 {
        shown.replace_range(..shown.len().min(3), "...");
    }
    let kept = if right == span_right || right == label_right {
        right - 6
    } else {
        right
    };
    if kept < len && left + column_width < len {
        let at = shown.len().saturating_sub(3);
        shown.replace_range(at.., "...");
    }
    (shown, shown_left)
}

/// The diagnostics of the case in `source` as rustc prints them.
fn render_case(path: &str, source: &str) -> Result<String, String> {
    let file = syn::parse_file(source).map_err(|e| format!("does not parse: {e}"))?;
    let input = derive_input(&file)?;
    let errors = match crate::expand::derive(&input) {
        Ok(_) => return Err("the expansion succeeds: no diagnostics".into()),
        Err(errors) => errors,
    };
    let lines: Vec<&str> = source.lines().collect();
    let blocks = errors
        .into_iter()
        .map(|e| render_error(path, &lines, &e))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(blocks.join("\n"))
}

#[test]
fn diagnostics_of_every_ui_case_match_its_stderr() {
    let overwrite = std::env::var("TT_DIAGNOSTICS").is_ok_and(|v| v == "overwrite");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = case_files();
    // every category of tests/ui/ holds cases (75 when this test was written)
    assert!(files.len() >= 75, "only {} cases found", files.len());
    let mut failures = String::new();
    let mut failed = 0;
    for file in &files {
        let path = file
            .strip_prefix(root)
            .expect("a case is under the crate")
            .to_str()
            .expect("a case's path is UTF-8")
            .replace('\\', "/");
        let source = std::fs::read_to_string(file).expect("a case is readable");
        let stderr_file = file.with_extension("stderr");
        let expected = std::fs::read_to_string(&stderr_file).unwrap_or_default();
        let rendered = std::panic::catch_unwind(|| render_case(&path, &source))
            .unwrap_or_else(|_| Err("the expansion panics".into()));
        match rendered {
            Ok(got) if got == expected => {}
            Ok(got) if overwrite => {
                std::fs::write(&stderr_file, &got).expect("the .stderr is writable");
            }
            Ok(got) => {
                failed += 1;
                let _ = writeln!(
                    failures,
                    "\n--- {path}: the diagnostics differ from {}\nexpected:\n{expected}\ngot:\n{got}",
                    stderr_file
                        .file_name()
                        .unwrap_or_default()
                        .to_string_lossy(),
                );
            }
            Err(why) => {
                failed += 1;
                let _ = writeln!(failures, "\n--- {path}: {why}");
            }
        }
    }
    assert!(
        failed == 0,
        "{failed} of {} cases under tests/ui/ do not match their .stderr \
         (TT_DIAGNOSTICS=overwrite rewrites them):\n{failures}",
        files.len()
    );
}
