//! `tt eval`'s reader on arbitrary bytes: never a panic, and one answer per
//! non-blank line, each a JSON object of finite outputs or
//! `{"error": "line N: ..."}` with the right N.
#![no_main]

use libfuzzer_sys::fuzz_target;
use tt::bodies::BodyName;
use tt::eval::eval_stream;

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
    let numbers: Vec<usize> = input
        .split_inclusive(|&b| b == b'\n')
        .enumerate()
        .filter(|(_, line)| std::str::from_utf8(line).map_or(true, |t| !t.trim().is_empty()))
        .map(|(i, _)| i + 1)
        .collect();
    let answers: Vec<&str> = text.lines().collect();
    assert_eq!(
        answers.len(),
        numbers.len(),
        "one answer per non-blank line"
    );
    assert_eq!(summary.answered, answers.len());
    let mut bad = 0;
    for (number, answer) in numbers.iter().zip(&answers) {
        let value: serde_json::Value = serde_json::from_str(answer).expect("an answer is JSON");
        let object = value.as_object().expect("an answer is an object");
        match object.get("error") {
            Some(error) => {
                bad += 1;
                assert_eq!(object.len(), 1);
                let message = error.as_str().expect("the error is a string");
                assert!(
                    message.starts_with(&format!("line {number}: ")),
                    "{message}"
                );
            }
            None => assert!(object
                .values()
                .all(|v| v.as_f64().is_some_and(f64::is_finite))),
        }
    }
    assert_eq!(summary.bad, bad);
});
