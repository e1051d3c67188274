//! The checks of the arguments that the Python layer passes on: names of
//! bodies, methods and forms, named numbers, with the command's messages.

use clap::ValueEnum;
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

/// The value of the command's `what` option called `name` (its clap
/// value enum: the same names as `--method` and `--form` take).
fn choice<E: ValueEnum>(name: &str, what: &str) -> PyResult<E> {
    E::from_str(name, false).map_err(|_| {
        let names: Vec<String> = E::value_variants()
            .iter()
            .filter_map(|v| v.to_possible_value().map(|p| p.get_name().to_string()))
            .collect();
        PyValueError::new_err(format!(
            "unknown {what} {name:?}; expected one of {}",
            names.join(", ")
        ))
    })
}

/// The integration method called `name`.
pub(crate) fn method(name: &str) -> PyResult<MethodName> {
    choice(name, "method")
}

/// The form called `name`; `None` for the default (the vector form where the body has it).
pub(crate) fn form(name: Option<&str>) -> PyResult<Option<FormName>> {
    name.map(|name| choice(name, "form")).transpose()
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
