//! `tt.eval(body, params, states)`: a built-in body's outputs at the rows of
//! a 2-D array of states, computed in Rust with the GIL released.

use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::inputs;

/// The outputs of `body` (`tt describe`'s `outputs`, in order) at every row
/// of `states` (`tt describe`'s `state`, in order), the body made from
/// `params` and the defaults of the others.
#[pyfunction]
pub(crate) fn eval<'py>(
    py: Python<'py>,
    body: &str,
    params: Vec<(String, f64)>,
    states: PyReadonlyArray2<'py, f64>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let body = inputs::body(body)?;
    let params = inputs::named(params, "params")?;
    let width = body.state_names().len();
    let (rows, columns) = states.as_array().dim();
    if columns != width {
        return Err(PyValueError::new_err(format!(
            "states has {} columns; the {} has {width} state coordinates ({})",
            columns,
            body.name(),
            body.state_names().join(", ")
        )));
    }
    // Copied while the GIL is held: once it is released, another thread could
    // write to the array while the rows are read.
    let flat: Vec<f64> = match states.as_slice() {
        Ok(slice) => slice.to_vec(),
        Err(_) => states.as_array().iter().copied().collect(),
    };
    let table = py
        .detach(|| body.outputs_table(&params, &flat))
        .map_err(PyValueError::new_err)?;
    let outputs = body.output_names().len();
    PyArray1::from_vec(py, table).reshape([rows, outputs])
}
