//! [`EvalRequest`]: evaluate a body's outputs at states read as JSON lines.

use super::BodyRef;

/// Evaluate JSON lines (`tt eval`).
#[derive(Debug, Clone, Default)]
pub struct EvalRequest {
    /// The body of lines that do not name one (`None`: every line must).
    /// A body file's lines may name only it, by the file's stem.
    pub body: Option<BodyRef>,
}
