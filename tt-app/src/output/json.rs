//! The JSON output: one document whose `samples` are column arrays, made in
//! constant memory. While the run goes, each column's values are appended to
//! a temporary file of their own (in the output's folder, [`Spill`]); at the
//! end the document is serialized with `serde_json`, the columns read back
//! from their files as they are written, its keys in the documented order:
//! `body`, `parameters`, `initial_state`, `options`, `samples`, `outcome`,
//! `summary`. Numbers are in their shortest round-trip form ([`Shortest`]),
//! missing values `null`.

use std::io::{self, Write};
use std::path::Path;

use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};
use tt_model::simulate::{Options, Sample, StopReason};

use crate::output::number::Shortest;
use crate::output::spill::{Spill, SpilledColumn};
use crate::output::{Column, Layout, columns};
use crate::simulation::Simulation;

/// Writes the samples of a run column by column into temporary files, and
/// the whole document at the end.
#[derive(Debug)]
pub struct JsonWriter {
    spills: Vec<(Column, Spill)>,
}

impl JsonWriter {
    /// A writer of the columns of `layout`, spilling into `folder`.
    pub fn new(layout: &Layout, folder: &Path) -> io::Result<Self> {
        let spills = columns(layout)
            .into_iter()
            .map(|column| Ok((column, Spill::new(folder)?)))
            .collect::<io::Result<_>>()?;
        Ok(JsonWriter { spills })
    }

    /// Appends `sample` to every column.
    pub fn row(&mut self, sample: &Sample) -> io::Result<()> {
        for (column, spill) in &mut self.spills {
            spill.push(column.value(sample))?;
        }
        Ok(())
    }

    /// Writes the document of `simulation` to `out`, the samples from the
    /// spilled columns.
    pub fn finish(self, simulation: &Simulation, out: &mut impl Write) -> io::Result<()> {
        let samples = self
            .spills
            .into_iter()
            .map(|(column, spill)| Ok((column.name, spill.finish()?)))
            .collect::<io::Result<Vec<_>>>()?;
        let document = Document {
            body: simulation.body,
            parameters: Numbers(&simulation.parameters),
            initial_state: Numbers(&simulation.initial),
            options: &simulation.options,
            samples: Some(Columns(&samples)),
            outcome: Ending::of(simulation),
            summary: Summary::of(simulation),
        };
        let mut serializer = serde_json::Serializer::with_formatter(&mut *out, Shortest);
        document
            .serialize(&mut serializer)
            .map_err(io::Error::from)?;
        out.write_all(b"\n")?;
        out.flush()
    }
}

/// The document of `simulation` without its `samples`: `body`,
/// `parameters`, `initial_state`, `options`, `outcome` and `summary`, as in
/// the JSON output (the Python package's run takes them from it).
pub fn run_document(simulation: &Simulation) -> String {
    let document = Document {
        body: simulation.body,
        parameters: Numbers(&simulation.parameters),
        initial_state: Numbers(&simulation.initial),
        options: &simulation.options,
        samples: None,
        outcome: Ending::of(simulation),
        summary: Summary::of(simulation),
    };
    let mut out = Vec::new();
    let mut serializer = serde_json::Serializer::with_formatter(&mut out, Shortest);
    match document.serialize(&mut serializer) {
        Ok(()) => String::from_utf8(out).unwrap_or_default(),
        Err(e) => serde_json::json!({ "error": e.to_string() }).to_string(),
    }
}

/// The document, its fields in the documented order.
#[derive(Serialize)]
struct Document<'a> {
    body: &'a str,
    parameters: Numbers<'a>,
    initial_state: Numbers<'a>,
    options: &'a Options,
    #[serde(skip_serializing_if = "Option::is_none")]
    samples: Option<Columns<'a>>,
    outcome: Ending,
    summary: Summary,
}

/// Named numbers as an object, in their order.
struct Numbers<'a>(&'a [(&'static str, f64)]);

impl Serialize for Numbers<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (name, value) in self.0 {
            map.serialize_entry(name, value)?;
        }
        map.end()
    }
}

/// The spilled columns as an object of arrays, in their order.
struct Columns<'a>(&'a [(String, SpilledColumn)]);

impl Serialize for Columns<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (name, column) in self.0 {
            map.serialize_entry(name, column)?;
        }
        map.end()
    }
}

/// The `outcome` object: how the run ended.
#[derive(Serialize)]
struct Ending {
    stop: &'static str,
    completed: bool,
    message: String,
    t_stop: Option<f64>,
    state_at_stop: Option<Vec<f64>>,
    trusted: bool,
    warnings: Vec<String>,
    /// With `--check`: the comparison with the rerun.
    #[serde(skip_serializing_if = "Option::is_none")]
    check: Option<tt_model::simulate::Check>,
}

impl Ending {
    fn of(simulation: &Simulation) -> Ending {
        let stop = &simulation.outcome.stop;
        let state_at_stop = match stop {
            StopReason::LiftOff { state, .. }
            | StopReason::InvalidModel { state, .. }
            | StopReason::LeftDomain { state, .. }
            | StopReason::StepSizeUnderflow { state, .. } => Some(state.clone()),
            _ => None,
        };
        Ending {
            stop: stop.kind(),
            completed: stop.completed(),
            message: stop.to_string(),
            t_stop: stop.time(),
            state_at_stop,
            trusted: simulation.warnings.is_empty() && !simulation.check_disagrees(),
            warnings: simulation.warnings.iter().map(|w| w.to_string()).collect(),
            check: simulation.check.clone(),
        }
    }
}

/// The `summary` object: the final state, the monitors and the work done.
#[derive(Serialize)]
struct Summary {
    theta_crosses_half_pi: Option<f64>,
    t_final: f64,
    theta_final: f64,
    omega3_final: f64,
    energy_lost: f64,
    jellett_drift: Option<f64>,
    energy_increase: f64,
    energy_increase_relative: f64,
    axis_norm_deviation: Option<f64>,
    accepted_steps: usize,
    rejected_steps: usize,
    rhs_evaluations: usize,
    jacobian_evaluations: usize,
    wall_time: f64,
}

impl Summary {
    fn of(simulation: &Simulation) -> Summary {
        let outcome = &simulation.outcome;
        let monitors = &outcome.monitors;
        let stats = &outcome.stats;
        Summary {
            theta_crosses_half_pi: outcome.theta_crosses_half_pi,
            t_final: outcome.last.t,
            theta_final: outcome.last.theta(),
            omega3_final: outcome.last.omega3(),
            energy_lost: outcome.energy_lost(),
            jellett_drift: monitors.jellett_drift,
            energy_increase: monitors.energy_increase,
            energy_increase_relative: monitors.energy_increase_relative,
            axis_norm_deviation: monitors.axis_norm_deviation,
            accepted_steps: stats.accepted_steps,
            rejected_steps: stats.rejected_steps,
            rhs_evaluations: stats.rhs_evaluations,
            jacobian_evaluations: stats.jacobian_evaluations,
            wall_time: stats.wall_time,
        }
    }
}
