//! How error messages quote what they echo from the input: as JSON text, and
//! cut short, so that a megabyte of key, name or value does not come back as
//! a megabyte of message.

use serde_json::Value;

/// How many characters of an offending JSON value, key or name an error
/// message quotes.
const SHOWN_CHARS: usize = 40;

/// `s` as a JSON string literal, quotes and escapes included.
pub(super) fn quoted(s: &str) -> String {
    Value::from(s).to_string()
}

/// The JSON text `text`, shortened for an error message: its first
/// [`SHOWN_CHARS`] characters and `...` if it is longer.
pub(super) fn shown(text: &str) -> String {
    match text.char_indices().nth(SHOWN_CHARS) {
        Some((end, _)) => format!("{}...", &text[..end]),
        None => text.to_string(),
    }
}

/// The string `s` (a key or a body name from the input) as an error message
/// quotes it: [`quoted`], then [`shown`].
pub(super) fn shown_name(s: &str) -> String {
    shown(&quoted(s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_text_is_kept() {
        assert_eq!(shown("[1]"), "[1]");
        assert_eq!(shown_name("m"), "\"m\"");
        assert_eq!(shown_name("q\"\n"), "\"q\\\"\\n\"");
    }

    #[test]
    fn long_text_is_cut_at_a_character() {
        let name = "é".repeat(100);
        assert_eq!(shown_name(&name), format!("\"{}...", "é".repeat(39)));
        assert_eq!(shown(&"x".repeat(41)), format!("{}...", "x".repeat(40)));
        assert_eq!(shown(&"x".repeat(40)), "x".repeat(40));
    }
}
