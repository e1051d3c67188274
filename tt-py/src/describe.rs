//! `tt.bodies()`, `tt.describe(name)` and the check of a body description
//! (`tt.Body.from_description`).

use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Arc;

use tt_app::describe::body_info;
use tt_app::loaded_file::LoadedFile;

use crate::error::BodyFileError;
use crate::inputs;

/// The names of the built-in bodies (the registry's, in its order).
#[pyfunction]
pub(crate) fn bodies() -> Vec<&'static str> {
    tt_app::registry::names().to_vec()
}

/// What `tt describe --body NAME` shows, as a dict.
#[pyfunction]
pub(crate) fn describe<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyDict>> {
    let info = body_info(inputs::body(name)?);
    let out = PyDict::new(py);
    out.set_item("name", info.name)?;
    out.set_item("summary", info.summary)?;
    let parameters = PyDict::new(py);
    for (name, default, unit) in info.parameters {
        let entry = PyDict::new(py);
        entry.set_item("default", default)?;
        entry.set_item("unit", unit)?;
        parameters.set_item(name, entry)?;
    }
    out.set_item("parameters", parameters)?;
    let state = PyDict::new(py);
    for (name, default) in info.state {
        state.set_item(name, default)?;
    }
    out.set_item("state", state)?;
    out.set_item("outputs", info.outputs.to_vec())?;
    // None where the engine could not derive them (not the same as none)
    out.set_item("conserved", info.conserved.ok())?;
    out.set_item("description", info.description)?;
    Ok(out)
}

/// A body description read and derived once (the text of a body file), kept
/// for every run of it: `tt.Body` holds one.
#[pyclass(frozen, module = "tt._native")]
pub(crate) struct Description {
    /// The file as the engine read and derived it, with the body of its
    /// first run (the next runs take its machine code with their parameters).
    pub(crate) file: Arc<LoadedFile>,
}

#[pymethods]
impl Description {
    /// Reads and derives `text`, named `name`; `BodyFileError` with the
    /// engine's diagnostic if it cannot be used.
    #[new]
    fn new(text: &str, name: &str) -> PyResult<Self> {
        Ok(Description {
            file: Arc::new(LoadedFile::new(parse(text, name)?)),
        })
    }

    /// The body's name.
    #[getter]
    fn name(&self) -> &str {
        &self.file.file.name
    }

    /// Each parameter's default (`None` where the description gives none), in order.
    #[getter]
    fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let parameters = PyDict::new(py);
        for p in &self.file.file.parameters {
            parameters.set_item(&p.name, p.default)?;
        }
        Ok(parameters)
    }
}

/// The body file of `text`, named `name` (a diagnostic names `<name>`).
pub(crate) fn parse(text: &str, name: &str) -> PyResult<tt_description::file::BodyFile> {
    tt_description::file::parse(text, &format!("<{name}>"), name)
        .map_err(|d| BodyFileError::new_err(d.to_string()))
}
