//! `tt eval`'s reader on arbitrary bytes: never a panic, and the answers in
//! the format `tt_app::transcript::check` holds them to (one per non-blank line,
//! finite outputs or `{"error": "line N: ..."}` with the right N).
#![no_main]

use libfuzzer_sys::fuzz_target;
use tt_app::registry::BodyName;
use tt_app::eval::eval_stream;
use tt_app::transcript::{check, Answer};

fuzz_target!(|data: &[u8]| {
    // the first byte picks the default body (or none), the rest is the input
    let Some((&choice, input)) = data.split_first() else {
        return;
    };
    let default = BodyName::ALL
        .get(usize::from(choice) % (BodyName::ALL.len() + 1))
        .copied();
    let mut out = Vec::new();
    let summary = eval_stream(default, input, &mut out).expect("writing to a Vec cannot fail");
    let text = String::from_utf8(out).expect("the answers are UTF-8");
    let answers = check(input, &text).unwrap_or_else(|e| panic!("{e}"));
    let bad = answers
        .iter()
        .filter(|(_, a)| matches!(a, Answer::Error(_)))
        .count();
    assert_eq!(summary.answered, answers.len());
    assert_eq!(summary.bad, bad);
});
