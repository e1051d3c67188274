//! [`JitError`]: why there is no machine code for a tape.

use std::fmt;

/// Why a tape could not be compiled to machine code (the processor is not
/// one Cranelift generates code for, or Cranelift refused the function).
/// The tape itself still evaluates.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct JitError(pub String);

impl fmt::Display for JitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "no machine code for the tape: {}", self.0)
    }
}

impl std::error::Error for JitError {}
