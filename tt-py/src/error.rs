//! [`BodyFileError`]: the exception of a body description that cannot be
//! used (a `ValueError`), raised by `tt.Body.from_description`, `tt.simulate`
//! and `tt.sweep`.

pyo3::create_exception!(
    _native,
    BodyFileError,
    pyo3::exceptions::PyValueError,
    "A body description that cannot be used: the message is the engine's diagnostic, with the line and a caret under the offending token."
);

/// The exception for an error of the application ([`tt_app::Error`]), the
/// one place the package maps them: bad input is a `ValueError` (a body
/// description's diagnostic a [`BodyFileError`], which is one), a file that
/// cannot be read or written an `OSError`, as the command exits 2 and 1.
pub(crate) fn exception(error: tt_app::Error) -> pyo3::PyErr {
    use pyo3::exceptions::{PyOSError, PyValueError};
    match error {
        tt_app::Error::Usage(message) => PyValueError::new_err(message),
        tt_app::Error::BodyFile(message) => BodyFileError::new_err(message),
        tt_app::Error::Io(message) => PyOSError::new_err(message),
    }
}
