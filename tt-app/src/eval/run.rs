//! [`eval_request`]: an [`EvalRequest`] run on a stream of lines, its body a
//! built-in one or one described in a file.

use std::io::{BufRead, Write};

use crate::Error;
use crate::body_file::{self, FileBody};
use crate::requests::{BodyRef, EvalRequest};

use super::{EvalSummary, Flush, eval_stream_with};

/// Answers the lines of `input` on `output` for the request's body (see
/// [`eval_stream_with`]); a body file is read and derived first.
pub fn eval_request(
    request: &EvalRequest,
    input: impl BufRead,
    output: impl Write,
    flush: Flush,
) -> Result<EvalSummary, Error> {
    let file = match &request.body {
        None => {
            return eval_stream_with(None::<crate::registry::BodyName>, input, output, flush)
                .map_err(|e| Error::Io(e.to_string()));
        }
        Some(BodyRef::Builtin(body)) => {
            return eval_stream_with(Some(*body), input, output, flush)
                .map_err(|e| Error::Io(e.to_string()));
        }
        Some(BodyRef::File(path)) => {
            body_file::load(path).map_err(|diagnostic| Error::BodyFile(diagnostic.to_string()))?
        }
        Some(BodyRef::Loaded(loaded)) => loaded.file.clone(),
    };
    eval_stream_with(Some(FileBody::new(file)), input, output, flush)
        .map_err(|e| Error::Io(e.to_string()))
}
