//! `tt._native.time_default_run(repeats)`: the default run timed inside the
//! extension, with no Python object made, the baseline against which
//! `examples/python/inversion.py` measures the binding's overhead.

use std::time::Instant;

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use tt_app::requests::SimulateRequest;
use tt_app::simulate::simulate_to_columns;

/// The wall time (s) of each of `repeats` default runs (`tt simulate` without
/// arguments), the samples kept as columns as `tt.simulate()` keeps them.
#[pyfunction]
pub(crate) fn time_default_run(py: Python<'_>, repeats: usize) -> PyResult<Vec<f64>> {
    let request = SimulateRequest::default();
    py.detach(|| {
        (0..repeats)
            .map(|_| {
                let start = Instant::now();
                let ran = simulate_to_columns(&request, &|| false);
                let seconds = start.elapsed().as_secs_f64();
                ran.map(|_| seconds)
                    .map_err(|e| PyRuntimeError::new_err(e.to_string()))
            })
            .collect()
    })
}
