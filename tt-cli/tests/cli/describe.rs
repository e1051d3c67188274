//! End-to-end tests of `tt bodies` and `tt describe`.

use crate::support;

use support::{assert_usage_error, stderr, stdout, tt};

#[test]
fn bodies_lists_every_body_and_describe_tells_one() {
    let output = tt(&["bodies"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let list = stdout(&output);
    for name in ["tippe-top", "gliding-hst", "spinning-egg", "euler-disk"] {
        assert!(list.contains(name), "{list}");
    }
    let output = tt(&["describe", "--body", "spinning-egg"]);
    assert_eq!(output.status.code(), Some(0), "{}", stderr(&output));
    let text = stdout(&output);
    assert!(text.contains("  b   0.03 "), "{text}");
    assert!(text.contains("shape = spheroid(a, b)"), "{text}");
    assert!(text.contains("theta = 1.4"), "{text}");
}

#[test]
fn an_unknown_body_lists_the_known_ones() {
    assert_usage_error(&tt(&["describe", "--body", "egg"]), "spinning-egg");
}

#[test]
fn tolerance_defaults_read_as_written() {
    let help = stdout(&tt(&["simulate", "--help"]));
    assert!(help.contains("[default: 1e-10]"), "{help}");
    assert!(help.contains("tt describe --body NAME"), "{help}");
}
