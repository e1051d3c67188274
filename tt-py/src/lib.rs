//! `tt._native`: the extension module of the Python package `tt`. The
//! package's Python layer (python/tt/__init__.py) checks the arguments' types
//! and wraps what these functions give in its `Run`; everything that
//! computes is the application the `tt` command runs ([`tt_app`]): the
//! functions here fill its requests directly (no command line), so the
//! package and the command give the same numbers and the same messages.

mod bench;
mod describe;
mod error;
mod eval;
mod inputs;
mod simulate;
mod sweep;

use pyo3::prelude::*;

use error::BodyFileError;

/// The module: its functions and its exception.
#[pymodule]
fn _native(module: &Bound<'_, PyModule>) -> PyResult<()> {
    module.add_function(wrap_pyfunction!(describe::bodies, module)?)?;
    module.add_function(wrap_pyfunction!(describe::describe, module)?)?;
    module.add_class::<describe::Description>()?;
    module.add_function(wrap_pyfunction!(simulate::simulate, module)?)?;
    module.add_function(wrap_pyfunction!(eval::eval, module)?)?;
    module.add_function(wrap_pyfunction!(sweep::sweep, module)?)?;
    module.add_function(wrap_pyfunction!(sweep::sweep_outline, module)?)?;
    module.add_function(wrap_pyfunction!(bench::time_default_run, module)?)?;
    module.add("BodyFileError", module.py().get_type::<BodyFileError>())?;
    Ok(())
}
