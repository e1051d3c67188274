//! [`BodyFileError`]: the exception of a body description that cannot be
//! used (a `ValueError`), raised by `tt.Body.from_description`, `tt.simulate`
//! and `tt.sweep`.

pyo3::create_exception!(
    _native,
    BodyFileError,
    pyo3::exceptions::PyValueError,
    "A body description that cannot be used: the message is the engine's diagnostic, with the line and a caret under the offending token."
);
