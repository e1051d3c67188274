//! The checks of the arguments that the Python layer passes on: names of
//! bodies, methods and forms, named numbers, with the command's messages.

use pyo3::PyResult;
use pyo3::exceptions::PyValueError;
use tt::bodies::BodyName;
use tt::cli::{FormName, MethodName};
use tt::eval::BodySet;

/// The built-in body called `name`.
pub(crate) fn body(name: &str) -> PyResult<BodyName> {
    BodyName::from_name(name).ok_or_else(|| {
        PyValueError::new_err(format!(
            "unknown body {name:?}; expected one of {}",
            BodyName::names().join(", ")
        ))
    })
}

/// The integration method called `name`.
pub(crate) fn method(name: &str) -> PyResult<MethodName> {
    match name {
        "dop853" => Ok(MethodName::Dop853),
        "radau5" => Ok(MethodName::Radau5),
        _ => Err(PyValueError::new_err(format!(
            "unknown method {name:?}; expected one of dop853, radau5"
        ))),
    }
}

/// The form called `name`; `None` for the default (the vector form where the body has it).
pub(crate) fn form(name: Option<&str>) -> PyResult<Option<FormName>> {
    match name {
        None => Ok(None),
        Some("vector") => Ok(Some(FormName::Vector)),
        Some("euler") => Ok(Some(FormName::Euler)),
        Some(other) => Err(PyValueError::new_err(format!(
            "unknown form {other:?}; expected one of vector, euler"
        ))),
    }
}

/// Named numbers (`params`, `init`): each value finite, as the command's
/// `--param KEY=VALUE` requires.
pub(crate) fn named(values: Vec<(String, f64)>, what: &str) -> PyResult<Vec<(String, f64)>> {
    if let Some((key, value)) = values.iter().find(|(_, v)| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{what}: the value of {key} is not finite (got {value})"
        )));
    }
    Ok(values)
}

/// An option that must be a finite number > 0 (`t_end`, `rtol`, `atol`, `dt`).
pub(crate) fn positive(value: f64, name: &str) -> PyResult<f64> {
    tt::cli::parse_positive(&value.to_string())
        .map_err(|message| PyValueError::new_err(format!("{name}: {message}")))
}
