//! `tt.simulate(...)`: one run of the command's `tt simulate`, its samples
//! as NumPy arrays, integrated with the GIL released.

use std::cell::{Cell, RefCell};
use std::time::{Duration, Instant};

use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use tt_app::requests::{BodyRef, SimulateRequest};
use tt_app::simulate::{exit_code, simulate_to_columns};

use crate::describe::Description;
use crate::inputs;

/// How often the main thread looks for a pending KeyboardInterrupt during a run.
const SIGNAL_CHECK: Duration = Duration::from_millis(100);

/// What a run gives the Python layer: the columns (name, array) in the CSV's
/// order, the JSON document of the run without its samples, the summary the
/// command prints, and the command's exit status for the run (0 trusted and
/// complete, 3 stopped early, 4 untrusted).
type Ran<'py> = (Vec<(String, Bound<'py, PyArray1<f64>>)>, String, String, u8);

/// Runs a built-in body (`body`) or a described one (`description`): the
/// arguments of `tt simulate`, already checked for their types.
#[pyfunction]
#[pyo3(signature = (body, description, params, init, t_end, dt, rtol, atol, method, form, max_steps))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn simulate<'py>(
    py: Python<'py>,
    body: Option<&str>,
    description: Option<Bound<'py, Description>>,
    params: Vec<(String, f64)>,
    init: Vec<(String, f64)>,
    t_end: f64,
    dt: f64,
    rtol: f64,
    atol: f64,
    method: &str,
    form: Option<&str>,
    max_steps: usize,
) -> PyResult<Ran<'py>> {
    let body = match (body, description) {
        (_, Some(description)) => BodyRef::Loaded(description.get().file.clone()),
        (Some(name), None) => BodyRef::Builtin(inputs::body(name)?),
        (None, None) => return Err(PyValueError::new_err("no body given")),
    };
    let request = SimulateRequest {
        body,
        params: inputs::named(params, "params")?,
        init: inputs::named(init, "init")?,
        integration: inputs::integration(t_end, dt, rtol, atol, method, form, max_steps)?,
        ..SimulateRequest::default()
    };
    let (ran, pending) = py.detach(|| {
        let pending: RefCell<Option<PyErr>> = RefCell::new(None);
        let main = std::thread::current().name() == Some("main");
        let last = Cell::new(Instant::now());
        let interrupted = || {
            if !main || last.get().elapsed() < SIGNAL_CHECK {
                return false;
            }
            last.set(Instant::now());
            match Python::attach(|py| py.check_signals()) {
                Ok(()) => false,
                Err(error) => {
                    *pending.borrow_mut() = Some(error);
                    true
                }
            }
        };
        let ran = simulate_to_columns(&request, &interrupted);
        (ran, pending.into_inner())
    });
    if let Some(error) = pending {
        return Err(error);
    }
    let (simulation, columns) = ran.map_err(crate::error::exception)?;
    let arrays = columns
        .into_iter()
        .map(|(name, values)| (name, PyArray1::from_vec(py, values)))
        .collect();
    for array in &arrays {
        let (_, array): &(String, Bound<'py, PyArray1<f64>>) = array;
        array.readwrite().make_nonwriteable();
    }
    Ok((
        arrays,
        tt_app::output::json::run_document(&simulation),
        tt_app::output::summary(&simulation),
        exit_code(&simulation, false),
    ))
}
