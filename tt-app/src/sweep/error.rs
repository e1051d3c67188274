//! [`SweepError`]: why a sweep could not do its job, and its exit status.

use std::fmt;

/// Why a sweep could not do its job.
#[derive(Debug, Clone, PartialEq)]
pub enum SweepError {
    /// A bad argument or bad input files (exit status 2).
    Usage(String),
    /// A file cannot be read or written (exit status 1).
    Io(String),
    /// A body file that cannot be used: its diagnostic, rendered as
    /// `tt simulate --body-file` renders it (exit status 2).
    BodyFile(String),
}

impl SweepError {
    /// The exit status.
    pub fn exit_code(&self) -> u8 {
        match self {
            SweepError::Usage(_) | SweepError::BodyFile(_) => 2,
            SweepError::Io(_) => 1,
        }
    }
}

impl fmt::Display for SweepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SweepError::Usage(m) | SweepError::Io(m) | SweepError::BodyFile(m) => f.write_str(m),
        }
    }
}
