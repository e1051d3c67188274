//! The checks of the arguments that the Python layer passes on: names of
//! bodies, methods and forms, named numbers, numbers that must be positive.
//! Each is tt-app's own check ([`tt_app::inputs`], the choices' names of
//! [`tt_app::requests`]), so the messages are the command's.

use pyo3::PyResult;
use pyo3::exceptions::PyValueError;
use tt_app::registry::BodyName;
use tt_app::requests::{FormName, Integration, MethodName};

/// A check's message as a `ValueError`.
fn value_error(message: String) -> pyo3::PyErr {
    PyValueError::new_err(message)
}

/// The built-in body called `name`.
pub(crate) fn body(name: &str) -> PyResult<BodyName> {
    tt_app::inputs::body(name).map_err(value_error)
}

/// The integration method called `name` (the names `--method` takes).
pub(crate) fn method(name: &str) -> PyResult<MethodName> {
    MethodName::from_name(name).map_err(value_error)
}

/// The form called `name`; `None` for the default (the vector form where the body has it).
pub(crate) fn form(name: Option<&str>) -> PyResult<Option<FormName>> {
    name.map(|name| FormName::from_name(name).map_err(value_error))
        .transpose()
}

/// Named numbers (`params`, `init`): each value finite, as the command's
/// `--param KEY=VALUE` requires.
pub(crate) fn named(values: Vec<(String, f64)>, what: &str) -> PyResult<Vec<(String, f64)>> {
    tt_app::inputs::named(values, what).map_err(value_error)
}

/// An option that must be a finite number > 0 (`t_end`, `rtol`, `atol`, `dt`).
pub(crate) fn positive(value: f64, name: &str) -> PyResult<f64> {
    tt_app::inputs::positive(value, name).map_err(value_error)
}

/// How a run is integrated, from the options of `tt.simulate` and `tt.sweep`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn integration(
    t_end: f64,
    dt: f64,
    rtol: f64,
    atol: f64,
    method: &str,
    form: Option<&str>,
    max_steps: usize,
) -> PyResult<Integration> {
    Ok(Integration {
        t_end: positive(t_end, "t_end")?,
        rtol: positive(rtol, "rtol")?,
        atol: positive(atol, "atol")?,
        dt: positive(dt, "dt")?,
        method: self::method(method)?,
        form: self::form(form)?,
        max_steps,
    })
}
