//! `tt.sweep(...)`: the command's `tt sweep` with its rows kept in memory,
//! run on every core with the GIL released.

use std::time::{Duration, Instant};

use clap::Parser;
use numpy::PyArray1;
use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tt::cli::{Cli, Command};
use tt::sweep::SweepError;
use tt::sweep::table::sweep_table;

use crate::BodyFileError;

/// How often the main thread looks for a pending KeyboardInterrupt.
const SIGNAL_CHECK: Duration = Duration::from_millis(100);

/// Runs the sweep of the command line `words` (`tt sweep ...`, built by the
/// Python layer from its keyword arguments): a dict of the CSV's columns
/// (NumPy arrays; `class`, `stop` and `reason` as lists of str) and the
/// number of threads.
#[pyfunction]
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    words: Vec<String>,
) -> PyResult<(Bound<'py, PyDict>, Vec<String>, usize)> {
    let cli = Cli::try_parse_from(&words).map_err(|e| {
        let text = e.render().to_string();
        let first = text.lines().next().unwrap_or_default();
        PyValueError::new_err(first.trim_start_matches("error: ").to_string())
    })?;
    let Command::Sweep(command) = cli.command else {
        return Err(PyValueError::new_err("not a sweep"));
    };
    let args = command.run;
    let table = py.detach(|| {
        let main = std::thread::current().name() == Some("main");
        let mut last = Instant::now();
        let mut interrupted = || {
            if !main || last.elapsed() < SIGNAL_CHECK {
                return None;
            }
            last = Instant::now();
            Python::attach(|py| py.check_signals()).err()
        };
        sweep_table(&args, &mut interrupted)
    });
    let table = match table {
        Ok(table) => table,
        Err(Ok(interrupt)) => return Err(interrupt),
        Err(Err(SweepError::Usage(message))) => return Err(PyValueError::new_err(message)),
        Err(Err(SweepError::BodyFile(message))) => return Err(BodyFileError::new_err(message)),
        Err(Err(SweepError::Io(message))) => return Err(PyOSError::new_err(message)),
    };
    let out = PyDict::new(py);
    let index: Vec<i64> = table.rows.iter().map(|(i, _, _)| *i as i64).collect();
    out.set_item("index", PyArray1::from_vec(py, index))?;
    for (k, key) in table.keys.iter().enumerate() {
        let values: Vec<f64> = table.rows.iter().map(|(_, v, _)| v[k]).collect();
        out.set_item(key, PyArray1::from_vec(py, values))?;
    }
    let classes: Vec<&str> = table.rows.iter().map(|(_, _, r)| r.class.name()).collect();
    out.set_item("class", classes)?;
    let number = |f: &dyn Fn(&tt::sweep::classify::Record) -> Option<f64>| {
        let values: Vec<f64> = table
            .rows
            .iter()
            .map(|(_, _, r)| f(r).unwrap_or(f64::NAN))
            .collect();
        PyArray1::from_vec(py, values)
    };
    out.set_item("t_half_pi", number(&|r| r.t_half_pi))?;
    out.set_item("t_stop", number(&|r| r.t_stop))?;
    out.set_item("theta_final", number(&|r| r.theta_final))?;
    out.set_item("omega3_final", number(&|r| r.omega3_final))?;
    out.set_item("theta_spread", number(&|r| r.theta_spread))?;
    out.set_item("jellett_drift", number(&|r| r.jellett_drift))?;
    out.set_item("energy_increase", number(&|r| r.energy_increase))?;
    let stops: Vec<&str> = table.rows.iter().map(|(_, _, r)| r.stop).collect();
    out.set_item("stop", stops)?;
    let reasons: Vec<&str> = table
        .rows
        .iter()
        .map(|(_, _, r)| r.reason.as_str())
        .collect();
    out.set_item("reason", reasons)?;
    Ok((out, table.keys, table.threads))
}
