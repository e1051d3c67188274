//! [`SimulateError`]: why a run could not be made, and its exit status.

use std::fmt;

/// Why `tt simulate` could not do its job.
#[derive(Debug, Clone, PartialEq)]
pub enum SimulateError {
    /// A bad argument (exit status 2).
    Usage(String),
    /// An output cannot be created (exit status 1).
    Io(String),
    /// A body file that cannot be used: its diagnostic, rendered (exit status 2).
    BodyFile(String),
}

impl SimulateError {
    /// The exit status.
    pub fn exit_code(&self) -> u8 {
        match self {
            SimulateError::Usage(_) | SimulateError::BodyFile(_) => 2,
            SimulateError::Io(_) => 1,
        }
    }
}

impl fmt::Display for SimulateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimulateError::Usage(message)
            | SimulateError::Io(message)
            | SimulateError::BodyFile(message) => f.write_str(message),
        }
    }
}
