//! [`BodyRef`]: the body a request is about.

use std::path::PathBuf;
use std::sync::Arc;

use crate::loaded_file::LoadedFile;
use crate::registry::BodyName;

/// The body of a request: a built-in one, one described in a file (read and
/// derived when the request runs), or a description already read and derived.
#[derive(Debug, Clone)]
pub enum BodyRef {
    /// A built-in body (`--body NAME`).
    Builtin(BodyName),
    /// A body described in the file at this path (`--body-file PATH`).
    File(PathBuf),
    /// A body description read and derived before (Python's `tt.Body`), kept
    /// for every run of it.
    Loaded(Arc<LoadedFile>),
}

impl BodyRef {
    /// The built-in body, if it is one.
    pub fn builtin(&self) -> Option<BodyName> {
        match self {
            BodyRef::Builtin(body) => Some(*body),
            BodyRef::File(_) | BodyRef::Loaded(_) => None,
        }
    }
}

impl Default for BodyRef {
    /// The paper's tippe top, the command's default.
    fn default() -> Self {
        BodyRef::Builtin(BodyName::TippeTop)
    }
}

impl From<BodyName> for BodyRef {
    fn from(body: BodyName) -> Self {
        BodyRef::Builtin(body)
    }
}
