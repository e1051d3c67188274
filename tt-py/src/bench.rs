//! `tt._native.time_default_run(repeats)`: the default run timed inside the
//! extension, with no Python object made, the baseline against which
//! `examples/python/inversion.py` measures the binding's overhead.

use std::time::Instant;

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use tt::cli::{FormName, IntegrationArgs, MethodName, SimulateArgs};
use tt::simulate::simulate_to_columns;

/// The wall time (s) of each of `repeats` default runs (`tt simulate` without
/// arguments), the samples kept as columns as `tt.simulate()` keeps them.
#[pyfunction]
pub(crate) fn time_default_run(py: Python<'_>, repeats: usize) -> PyResult<Vec<f64>> {
    let args = SimulateArgs {
        body: tt::bodies::BodyName::TippeTop,
        body_file: None,
        params: Vec::new(),
        init: Vec::new(),
        integration: IntegrationArgs {
            t_end: 12.0,
            rtol: 1e-10,
            atol: 1e-12,
            dt: 0.01,
            method: MethodName::Dop853,
            form: None::<FormName>,
            max_steps: 10_000_000,
        },
        output: None,
        plot: None,
        panels: None,
        degrees: false,
        ignore_monitors: false,
    };
    py.detach(|| {
        (0..repeats)
            .map(|_| {
                let start = Instant::now();
                let ran = simulate_to_columns(&args, None, &|| false);
                let seconds = start.elapsed().as_secs_f64();
                ran.map(|_| seconds)
                    .map_err(|e| PyRuntimeError::new_err(e.to_string()))
            })
            .collect()
    })
}
