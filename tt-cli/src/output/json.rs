//! The JSON output: one document whose `samples` are column arrays, made in
//! constant memory. While the run goes, each column's values are appended to
//! a temporary file of their own (in the output's folder); at the end the
//! document is assembled from them, in the documented order: `body`,
//! `parameters`, `initial_state`, `options`, `samples`, `outcome`, `summary`.

use std::fs::File;
use std::io::{self, BufWriter, Seek, SeekFrom, Write};
use std::path::Path;

use serde_json::Value;
use tt_model::simulate::{Sample, StopReason};

use crate::output::number::shortest;
use crate::output::{columns, Column, Layout};
use crate::simulation::Simulation;

/// A JSON object written with its keys in the order they are given.
///
/// ```
/// use tt::output::json::Object;
/// let text = Object::new().field("b", 1).field("a", "x").raw("c", "[1,2]").end();
/// assert_eq!(text, r#"{"b":1,"a":"x","c":[1,2]}"#);
/// ```
#[derive(Debug, Default)]
pub struct Object(String);

impl Object {
    /// An empty object.
    pub fn new() -> Self {
        Object(String::from("{"))
    }

    /// Appends `key: raw`, where `raw` is JSON text.
    pub fn raw(mut self, key: &str, raw: &str) -> Self {
        if self.0.len() > 1 {
            self.0.push(',');
        }
        self.0.push_str(&Value::from(key).to_string());
        self.0.push(':');
        self.0.push_str(raw);
        self
    }

    /// Appends `key: value` (a non-finite number becomes `null`).
    pub fn field(self, key: &str, value: impl Into<Value>) -> Self {
        let raw = value.into().to_string();
        self.raw(key, &raw)
    }

    /// The object's text.
    pub fn end(mut self) -> String {
        self.0.push('}');
        self.0
    }
}

/// The number `value` as JSON text (`null` if it is not finite).
fn number(value: Option<f64>) -> String {
    value
        .and_then(shortest)
        .unwrap_or_else(|| "null".to_string())
}

/// `pairs` as an ordered object of numbers.
fn numbers(pairs: &[(&'static str, f64)]) -> String {
    pairs
        .iter()
        .fold(Object::new(), |o, (k, v)| o.raw(k, &number(Some(*v))))
        .end()
}

/// A column's values so far, in a temporary file.
#[derive(Debug)]
struct Spill {
    column: Column,
    file: BufWriter<File>,
    empty: bool,
}

/// Writes the samples of a run column by column into temporary files, and
/// the whole document at the end.
#[derive(Debug)]
pub struct JsonWriter {
    spills: Vec<Spill>,
}

impl JsonWriter {
    /// A writer of the columns of `layout`, spilling into `folder`.
    pub fn new(layout: &Layout, folder: &Path) -> io::Result<Self> {
        let spills = columns(layout)
            .into_iter()
            .map(|column| {
                Ok(Spill {
                    column,
                    file: BufWriter::new(tempfile::tempfile_in(folder)?),
                    empty: true,
                })
            })
            .collect::<io::Result<_>>()?;
        Ok(JsonWriter { spills })
    }

    /// Appends `sample` to every column.
    pub fn row(&mut self, sample: &Sample) -> io::Result<()> {
        for spill in &mut self.spills {
            if !spill.empty {
                spill.file.write_all(b",")?;
            }
            spill.empty = false;
            let text = number(spill.column.value(sample));
            spill.file.write_all(text.as_bytes())?;
        }
        Ok(())
    }

    /// Writes the document of `simulation` to `out`, the samples from the
    /// spilled columns.
    pub fn finish(self, simulation: &Simulation, out: &mut impl Write) -> io::Result<()> {
        let options = &simulation.options;
        let options = Object::new()
            .field("t_end", options.t_end)
            .field("rtol", options.rtol)
            .field("atol", options.atol)
            .field("dt", options.dt)
            .field("method", options.method.name())
            .end();
        let head = Object::new()
            .field("body", simulation.body)
            .raw("parameters", &numbers(&simulation.parameters))
            .raw("initial_state", &numbers(&simulation.initial))
            .raw("options", &options)
            .end();
        // the head without its closing brace, then the samples
        out.write_all(&head.as_bytes()[..head.len() - 1])?;
        out.write_all(b",\"samples\":{")?;
        for (i, spill) in self.spills.into_iter().enumerate() {
            if i > 0 {
                out.write_all(b",")?;
            }
            write!(out, "{}:[", Value::from(spill.column.name.as_str()))?;
            let mut file = spill.file.into_inner().map_err(|e| e.into_error())?;
            file.seek(SeekFrom::Start(0))?;
            io::copy(&mut file, out)?;
            out.write_all(b"]")?;
        }
        out.write_all(b"}")?;
        let tail = Object::new()
            .raw("outcome", &outcome(simulation))
            .raw("summary", &summary(simulation))
            .end();
        out.write_all(b",")?;
        out.write_all(&tail.as_bytes()[1..])?;
        out.write_all(b"\n")?;
        out.flush()
    }
}

/// The `outcome` object: how the run ended.
fn outcome(simulation: &Simulation) -> String {
    let stop = &simulation.outcome.stop;
    let state = match stop {
        StopReason::LiftOff { state, .. }
        | StopReason::InvalidModel { state, .. }
        | StopReason::LeftDomain { state, .. }
        | StopReason::StepSizeUnderflow { state, .. } => Some(state.clone()),
        _ => None,
    };
    Object::new()
        .field("stop", stop.kind())
        .field("completed", stop.completed())
        .field("message", stop.to_string())
        .field("t_stop", stop.time())
        .field("state_at_stop", state)
        .field("trusted", simulation.warnings.is_empty())
        .field(
            "warnings",
            simulation
                .warnings
                .iter()
                .map(|w| w.to_string())
                .collect::<Vec<_>>(),
        )
        .end()
}

/// The `summary` object: the final state, the monitors and the work done.
fn summary(simulation: &Simulation) -> String {
    let outcome = &simulation.outcome;
    let monitors = &outcome.monitors;
    let stats = &outcome.stats;
    Object::new()
        .field("theta_crosses_half_pi", outcome.theta_crosses_half_pi)
        .field("t_final", outcome.last.t)
        .field("theta_final", outcome.last.theta())
        .field("omega3_final", outcome.last.omega3())
        .field("energy_lost", outcome.energy_lost())
        .field("jellett_drift", monitors.jellett_drift)
        .field("energy_increase", monitors.energy_increase)
        .field(
            "energy_increase_relative",
            monitors.energy_increase_relative,
        )
        .field("axis_norm_deviation", monitors.axis_norm_deviation)
        .field("accepted_steps", stats.accepted_steps)
        .field("rejected_steps", stats.rejected_steps)
        .field("rhs_evaluations", stats.rhs_evaluations)
        .field("jacobian_evaluations", stats.jacobian_evaluations)
        .field("wall_time", stats.wall_time)
        .end()
}
