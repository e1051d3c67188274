//! [`Error`]: why a request could not be carried out, with the exit status
//! of the command that made it. One type for every request (a run, a sweep,
//! a merge, a figure, the equations, `tt eval`'s stream), mapped once to an
//! exit status by the command and once to an exception by the Python
//! package.
//!
//! How a run that was made ended is not an error: a run stopped early
//! (exit status 3) or whose monitors disagree (4) is a result, with its
//! samples ([`crate::simulate::exit_code`]).

use std::fmt;

/// Why a request could not be carried out.
///
/// ```
/// use tt_app::Error;
/// let usage = Error::Usage("--t-end: not a positive number".into());
/// assert_eq!((usage.exit_code(), usage.to_string().as_str()), (2, "--t-end: not a positive number"));
/// assert_eq!(Error::Io("x.csv: cannot be written".into()).exit_code(), 1);
/// assert_eq!(Error::BodyFile("error: ...".into()).exit_code(), 2);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A bad argument or bad input: the message names it (exit status 2).
    Usage(String),
    /// A file or stream that cannot be read or written (exit status 1).
    Io(String),
    /// A body file that cannot be used: its diagnostics, rendered as rustc
    /// renders a compile error, with the file's lines (exit status 2).
    BodyFile(String),
}

impl Error {
    /// The exit status of the command: 2 for bad input (an argument, a body
    /// file), 1 for input/output.
    pub fn exit_code(&self) -> u8 {
        match self {
            Error::Usage(_) | Error::BodyFile(_) => 2,
            Error::Io(_) => 1,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Usage(message) | Error::Io(message) | Error::BodyFile(message) => {
                f.write_str(message)
            }
        }
    }
}

impl std::error::Error for Error {}
