//! `tt.sweep(...)`: the command's `tt sweep` with its rows kept in memory,
//! run on every core with the GIL released.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use tt_app::requests::{BodyRef, SweepRequest};
use tt_app::sweep::grid::{parse_grid, parse_list, parse_range};
use tt_app::sweep::shard::Shard;
use tt_app::sweep::table::{sweep_outline as sweep_outline_of, sweep_table};

use crate::inputs;

/// How often the main thread looks for a pending KeyboardInterrupt.
const SIGNAL_CHECK: Duration = Duration::from_millis(100);

/// Each of `specs` (`KEY=...`, as the command's flag takes it) read by
/// `parse`, the message prefixed with `what`.
fn axes<T>(
    specs: Vec<String>,
    what: &str,
    parse: fn(&str) -> Result<T, String>,
) -> PyResult<Vec<T>> {
    specs
        .iter()
        .map(|spec| parse(spec).map_err(|e| PyValueError::new_err(format!("{what}: {e}"))))
        .collect()
}

/// The request of `tt.sweep`'s arguments, already checked for their types
/// by the Python layer: a built-in body (`body`) or a body file
/// (`body_file`, the description written by the Python layer), the axes
/// `grids` (`KEY=START:END:COUNT`), `lists` (`KEY=V1,V2,...`) or the Latin
/// hypercube of `lhs` points over `ranges` (`KEY=LOW:HIGH`), what is held
/// and how each run is integrated.
#[allow(clippy::too_many_arguments)]
fn request(
    body: Option<&str>,
    body_file: Option<PathBuf>,
    grids: Vec<String>,
    lists: Vec<String>,
    ranges: Vec<String>,
    lhs: Option<u64>,
    seed: u64,
    params: Vec<(String, f64)>,
    init: Vec<(String, f64)>,
    t_end: f64,
    dt: f64,
    rtol: f64,
    atol: f64,
    method: &str,
    form: Option<&str>,
    max_steps: usize,
) -> PyResult<SweepRequest> {
    let body = match (body, body_file) {
        (_, Some(path)) => BodyRef::File(path),
        (Some(name), None) => BodyRef::Builtin(inputs::body(name)?),
        (None, None) => return Err(PyValueError::new_err("no body given")),
    };
    let lhs = lhs
        .map(|n| {
            tt_app::inputs::count(n, "lhs", 1, tt_app::sweep::plan::MAX_RUNS as u64)
                .map_err(PyValueError::new_err)
        })
        .transpose()?;
    Ok(SweepRequest {
        body,
        grids: axes(grids, "grid", parse_grid)?,
        lists: axes(lists, "lists", parse_list)?,
        lhs,
        ranges: axes(ranges, "ranges", parse_range)?,
        seed,
        params: inputs::named(params, "params")?,
        init: inputs::named(init, "init")?,
        integration: inputs::integration(t_end, dt, rtol, atol, method, form, max_steps)?,
        ..SweepRequest::default()
    })
}

/// Checks the sweep of [`request`]'s arguments as [`sweep`] does before its
/// first run (the body loaded, the plan made, the options valid), running
/// nothing: its swept keys and its number of runs (of the whole sweep).
#[pyfunction]
#[pyo3(signature = (body, body_file, grids, lists, ranges, lhs, seed, params, init, t_end, dt, rtol, atol, method, form, max_steps))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn sweep_outline(
    py: Python<'_>,
    body: Option<&str>,
    body_file: Option<PathBuf>,
    grids: Vec<String>,
    lists: Vec<String>,
    ranges: Vec<String>,
    lhs: Option<u64>,
    seed: u64,
    params: Vec<(String, f64)>,
    init: Vec<(String, f64)>,
    t_end: f64,
    dt: f64,
    rtol: f64,
    atol: f64,
    method: &str,
    form: Option<&str>,
    max_steps: usize,
) -> PyResult<(Vec<String>, usize)> {
    let args = request(
        body, body_file, grids, lists, ranges, lhs, seed, params, init, t_end, dt, rtol, atol,
        method, form, max_steps,
    )?;
    let outline = py
        .detach(|| sweep_outline_of(&args))
        .map_err(crate::error::exception)?;
    Ok((outline.keys, outline.runs))
}

/// Runs the sweep of [`request`]'s arguments, or only its part `shard`
/// (`(I, N)`: the runs whose index is I - 1 modulo N, as `tt sweep --shard
/// I/N`), on `threads` threads: a dict of the CSV's columns (NumPy arrays;
/// `class`, `stop` and `reason` as lists of str), the swept keys and the
/// number of threads.
#[pyfunction]
#[pyo3(signature = (body, body_file, grids, lists, ranges, lhs, seed, params, init, t_end, dt, rtol, atol, method, form, max_steps, threads, shard=None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    body: Option<&str>,
    body_file: Option<PathBuf>,
    grids: Vec<String>,
    lists: Vec<String>,
    ranges: Vec<String>,
    lhs: Option<u64>,
    seed: u64,
    params: Vec<(String, f64)>,
    init: Vec<(String, f64)>,
    t_end: f64,
    dt: f64,
    rtol: f64,
    atol: f64,
    method: &str,
    form: Option<&str>,
    max_steps: usize,
    threads: Option<u64>,
    shard: Option<(u64, u64)>,
) -> PyResult<(Bound<'py, PyDict>, Vec<String>, usize)> {
    let mut args = request(
        body, body_file, grids, lists, ranges, lhs, seed, params, init, t_end, dt, rtol, atol,
        method, form, max_steps,
    )?;
    args.threads = threads
        .map(|n| {
            tt_app::inputs::count(n, "threads", 1, u64::from(u16::MAX))
                .map(|n| n as u16)
                .map_err(PyValueError::new_err)
        })
        .transpose()?;
    args.shard = shard
        .map(|(part, count)| {
            format!("{part}/{count}")
                .parse::<Shard>()
                .map_err(|e| PyValueError::new_err(format!("shard: {e}")))
        })
        .transpose()?;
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
        Err(Err(error)) => return Err(crate::error::exception(error)),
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
    let number = |f: &dyn Fn(&tt_app::sweep::classify::Record) -> Option<f64>| {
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
