//! `tt eval`: a body's outputs at states read as JSON lines.
//!
//! Every input line is one JSON object
//!
//! ```text
//! {"params": {"m": 0.02, ...}, "state": {"theta": 0.1, ...}, "body": "tippe-top"}
//! ```
//!
//! with the keys of `params` exactly [`ContactBody::PARAMETERS`], those of
//! `state` exactly [`ContactBody::STATE`], and `body` optional (it overrides
//! the command's `--body` for that line). Every non-blank input line gets one
//! output line, in input order: an object with [`ContactBody::OUTPUTS`] as keys,
//! in that order, or `{"error": "line N: ..."}` (N counts every input line,
//! blank ones included, from 1). Blank lines get no answer.
//!
//! The input rules, each broken one answered with an error line:
//!
//! - a line ends at a newline (`\n`) or the end of the input; a carriage
//!   return before the newline is whitespace;
//! - a line is blank if it is empty or holds only ASCII spaces, tabs and
//!   carriage returns; any other whitespace (a form feed, U+00A0, U+2028)
//!   makes it a line to answer;
//! - a line may be at most [`MAX_LINE_BYTES`] (1 MiB) long, newline not
//!   counted; the rest of a longer line is read and dropped, not kept;
//! - a line is UTF-8 and does not start with a byte-order mark (U+FEFF);
//! - no key comes twice, in the line or in its `params` or `state` (JSON
//!   allows it, but which of the two would count is a guess);
//! - keys, names and values that an error message quotes are cut after 40
//!   characters.
//!
//! The answers are buffered; [`Flush`] says when they are written out (with
//! [`eval_stream`], whenever the reader is about to wait for more input, so
//! that a program that writes a line and waits gets its answer).
//!
//! Nothing here knows the concrete bodies: they come in through [`BodySet`],
//! which [`crate::registry::BodyName`] implements for the real ones.
//!
//! [`ContactBody::PARAMETERS`]: tt_model::ContactBody::PARAMETERS
//! [`ContactBody::STATE`]: tt_model::ContactBody::STATE
//! [`ContactBody::OUTPUTS`]: tt_model::ContactBody::OUTPUTS

mod answer;
mod fields;
mod lines;
mod request;
mod run;
mod table;
mod text;
mod writer;

#[cfg(test)]
mod tests;

use std::io::{self, BufRead, Write};

pub use answer::{answer, output_object};
pub use lines::MAX_LINE_BYTES;
pub use request::{Request, parse_fields, parse_line, parse_request, parse_values};
pub use run::eval_request;
pub use table::table;
pub use writer::Flush;

use lines::{Line, LineReader};
use text::{quoted, shown_name};
use writer::Answers;

/// A closed set of bodies that an input line can be evaluated for, chosen by
/// name (`--body` or the line's `"body"`).
pub trait BodySet: Copy {
    /// The accepted names, in the order that error messages list them.
    fn names() -> &'static [&'static str];

    /// The body called `name`, if there is one.
    fn from_name(name: &str) -> Option<Self>;

    /// Answers `request` for this body: the JSON object of the output line
    /// (no newline), or an error message without the `line N: ` prefix.
    /// Implementations dispatch to [`answer`] with the concrete body type.
    fn answer(self, request: &Request) -> Result<String, String>;
}

/// What [`eval_stream`] did.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct EvalSummary {
    /// Lines answered (handed to the output), good and bad. If the output
    /// was closed, the last of them may not have reached its reader.
    pub answered: usize,
    /// Lines answered with an error.
    pub bad: usize,
    /// Whether the output was closed by its reader (a broken pipe) before the
    /// input was used up; reading stopped there.
    pub output_closed: bool,
}

impl EvalSummary {
    /// The process exit status for this run: 2 if any line was bad, else 0.
    pub fn exit_code(&self) -> u8 {
        if self.bad > 0 { 2 } else { 0 }
    }
}

/// Reads JSON lines from `input` and writes one answer line per non-blank
/// input line to `output` (see the module documentation), flushing with
/// [`Flush::BeforeRead`].
///
/// `default_body` is the body for lines without a `"body"` key; with `None`
/// such lines are answered with an error. Bad lines do not stop the stream.
/// A broken pipe on `output` ends the run quietly (`Ok`, with
/// [`EvalSummary::output_closed`] set); other I/O errors are returned, after
/// the answers so far have been flushed.
pub fn eval_stream<S: BodySet>(
    default_body: Option<S>,
    input: impl BufRead,
    output: impl Write,
) -> io::Result<EvalSummary> {
    eval_stream_with(default_body, input, output, Flush::BeforeRead)
}

/// [`eval_stream`], with the answers flushed as `flush` says.
pub fn eval_stream_with<S: BodySet>(
    default_body: Option<S>,
    input: impl BufRead,
    output: impl Write,
    flush: Flush,
) -> io::Result<EvalSummary> {
    let mut summary = EvalSummary::default();
    let mut reader = LineReader::new(input);
    let mut answers = Answers::new(output);
    let mut number = 0usize;
    loop {
        match reader.read_line(|| answers.flush()) {
            Ok(true) if !answers.closed() => {}
            Ok(_) => break,
            Err(e) => {
                // The answers so far still go out; the read error is the news.
                let _ = answers.flush();
                return Err(e);
            }
        }
        number += 1;
        let reply = match reader.line() {
            Line::Blank => continue,
            Line::Text(text) => evaluate_line(default_body, text),
            Line::Bad(message) => Err(message),
        };
        let line = reply.unwrap_or_else(|message| {
            summary.bad += 1;
            error_line(number, &message)
        });
        answers.write_line(&line)?;
        if flush == Flush::EachLine {
            answers.flush()?;
        }
        if answers.closed() {
            break;
        }
        summary.answered += 1;
    }
    answers.flush()?;
    summary.output_closed = answers.closed();
    Ok(summary)
}

/// The answer to one non-blank line: the output object or an error message.
fn evaluate_line<S: BodySet>(default_body: Option<S>, text: &str) -> Result<String, String> {
    let request = parse_request(text)?;
    let body = match &request.body {
        Some(name) => S::from_name(name).ok_or_else(|| {
            format!(
                "unknown body {}; expected one of {}",
                shown_name(name),
                S::names().join(", ")
            )
        })?,
        None => default_body
            .ok_or_else(|| "no body given: pass --body or add a \"body\" key".to_string())?,
    };
    body.answer(&request)
}

/// The error line `{"error":"line N: message"}` (no newline).
pub fn error_line(number: usize, message: &str) -> String {
    format!(
        "{{\"error\":{}}}",
        quoted(&format!("line {number}: {message}"))
    )
}
