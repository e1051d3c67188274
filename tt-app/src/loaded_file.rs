//! [`LoadedFile`]: a body file read and derived once, kept for many runs
//! (a sweep's, or every run of Python's `tt.Body`).

use std::sync::Mutex;

use tt_description::file::BodyFile;
use tt_model::ParameterError;
use tt_model::interpreted::InterpretedBody;

/// A body file read and derived once, for many runs: the first run builds
/// its body ([`InterpretedBody::new`], the programs compiled to machine
/// code), the others take it with their parameter values
/// ([`InterpretedBody::with_parameters`]: the same numbers, bit for bit, in a
/// small part of the time).
#[derive(Debug)]
pub struct LoadedFile {
    /// The file.
    pub file: BodyFile,
    /// The body of the first run.
    first: Mutex<Option<InterpretedBody>>,
}

impl LoadedFile {
    /// The file, before any run of it.
    pub fn new(file: BodyFile) -> Self {
        LoadedFile {
            file,
            first: Mutex::new(None),
        }
    }

    /// The body with the parameter values `values`.
    pub(crate) fn body(&self, values: &[f64]) -> Result<InterpretedBody, ParameterError> {
        let mut first = self.first.lock().unwrap_or_else(|e| e.into_inner());
        match first.as_ref() {
            Some(body) => body.with_parameters(values),
            None => {
                let body = InterpretedBody::new(&self.file.body, values)?;
                let again = body.with_parameters(values)?;
                *first = Some(body);
                Ok(again)
            }
        }
    }
}
