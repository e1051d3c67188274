//! The diagnostics of `#[derive(ContactBody)]`: every mistake in a body
//! description must be a compile error at the offending token, with a message
//! a physicist understands, and never a panic of the macro. Each case under
//! `tests/ui/<category>/` is a tiny crate with its expected `.stderr`;
//! regenerate them with `TRYBUILD=overwrite cargo test -p tt-derive --test compile_fail`
//! and read the diff.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    // Only mistakes here, so that trybuild type-checks the cases (cargo
    // check) instead of building them: the descriptions that must compile
    // (tests/pass/) are test targets of their own (Cargo.toml).
    t.compile_fail("tests/ui/*/*.rs");
}
