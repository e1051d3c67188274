//! The diagnostics of `#[derive(ContactBody)]` in a real compile: every
//! mistake in a body description must be a compile error at the offending
//! token, with a message a physicist understands, and never a panic of the
//! macro.
//!
//! Each case under `tests/ui/<category>/` is a tiny crate with its expected
//! `.stderr`. Every case's diagnostics (message, line, column, snippet and
//! carets) are checked against its `.stderr` without rustc by the unit test
//! `src/diagnostics_tests.rs` (`cargo test -p tt-derive --lib`), which runs the
//! macro's expansion on the parsed case. Here trybuild compiles only the few
//! cases that show what only rustc can:
//!
//! - `stubs/spatial_body_in_use.rs`, `stubs/planar_body_in_use.rs` and
//!   `stubs/enum_in_use.rs`: code that uses a body whose description has an
//!   error (methods, prepared and vector forms, declared quantities, trait
//!   impls, of a spatial body, a planar body and a derive on an enum) finds
//!   the stub items of `src/stub.rs` and adds no follow-on error, and the
//!   error lands on a token deep inside an expression of the attribute;
//! - `shape/generic_struct.rs`: a struct of the wrong shape, with two errors,
//!   one on a span of several tokens (`<T>`), as rustc renders them;
//! - `attr/crate_not_a_path.rs`: the `crate = path` entry;
//! - `conservation/routh_of_gliding_top.rs`: a refused conservation claim,
//!   whose source line is too long for rustc's window and is cut (the cutting
//!   the unit test reproduces).
//!
//! Regenerate these cases' `.stderr` with
//! `TRYBUILD=overwrite cargo test -p tt-derive --test compile_fail`, all of
//! them with `TT_DIAGNOSTICS=overwrite cargo test -p tt-derive --lib diagnostics`,
//! and read the diff.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    // Only mistakes here, so that trybuild type-checks the cases (cargo
    // check) instead of building them: the descriptions that must compile
    // are the test target tests/pass/.
    for case in [
        "stubs/spatial_body_in_use",
        "stubs/planar_body_in_use",
        "stubs/enum_in_use",
        "shape/generic_struct",
        "attr/crate_not_a_path",
        "conservation/routh_of_gliding_top",
    ] {
        t.compile_fail(format!("tests/ui/{case}.rs"));
    }
}
