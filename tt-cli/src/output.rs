//! The outputs of `tt simulate`: the samples as CSV or JSON, and the summary.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::Path;

use serde_json::{json, Map, Value};
use tt_model::simulate::Sample;

use crate::simulate::Simulation;

/// The file format of `--output`, by extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Comma-separated values with a header row.
    Csv,
    /// One JSON object.
    Json,
}

impl Format {
    /// The format for `path`'s extension (`.csv`, `.json`, any case).
    pub fn from_path(path: &Path) -> Option<Format> {
        let extension = path.extension()?.to_str()?.to_ascii_lowercase();
        match extension.as_str() {
            "csv" => Some(Format::Csv),
            "json" => Some(Format::Json),
            _ => None,
        }
    }
}

/// A column of the output: its name and how to read it from a sample.
struct Column {
    name: &'static str,
    value: fn(&Sample) -> Option<f64>,
}

/// The columns, in order: `t`, the Euler state, `g_n`, `energy`, `jellett`,
/// then `g_n_denominator` and (for forms that carry e3) `axis_norm`.
fn columns(with_axis: bool) -> Vec<Column> {
    let mut columns = vec![
        Column {
            name: "t",
            value: |s| Some(s.t),
        },
        Column {
            name: "theta",
            value: |s| Some(s.euler[0]),
        },
        Column {
            name: "theta_dot",
            value: |s| Some(s.euler[1]),
        },
        Column {
            name: "phi_dot",
            value: |s| Some(s.euler[2]),
        },
        Column {
            name: "omega3",
            value: |s| Some(s.euler[3]),
        },
        Column {
            name: "nu_x",
            value: |s| Some(s.euler[4]),
        },
        Column {
            name: "nu_y",
            value: |s| Some(s.euler[5]),
        },
        Column {
            name: "g_n",
            value: |s| Some(s.g_n),
        },
        Column {
            name: "energy",
            value: |s| Some(s.energy),
        },
        Column {
            name: "jellett",
            value: |s| s.jellett,
        },
        Column {
            name: "g_n_denominator",
            value: |s| Some(s.g_n_denominator),
        },
    ];
    if with_axis {
        columns.push(Column {
            name: "axis_norm",
            value: |s| s.axis_norm,
        });
    }
    columns
}

/// Writes `simulation` to `path` in `format`.
pub fn write_file(path: &Path, format: Format, simulation: &Simulation) -> io::Result<()> {
    let mut out = BufWriter::new(File::create(path)?);
    match format {
        Format::Csv => write_csv(&mut out, simulation)?,
        Format::Json => write_json(&mut out, simulation)?,
    }
    out.flush()
}

/// Whether the run's samples carry `|e3|`.
fn with_axis(simulation: &Simulation) -> bool {
    simulation
        .outcome
        .samples
        .iter()
        .any(|s| s.axis_norm.is_some())
}

/// The CSV: a header row, then one row per sample (SI units, radians; an
/// empty field where the quantity does not exist, such as `jellett` for a
/// planar body).
pub fn write_csv(out: &mut impl Write, simulation: &Simulation) -> io::Result<()> {
    let columns = columns(with_axis(simulation));
    let header: Vec<&str> = columns.iter().map(|c| c.name).collect();
    writeln!(out, "{}", header.join(","))?;
    for sample in &simulation.outcome.samples {
        let row: Vec<String> = columns
            .iter()
            .map(|c| (c.value)(sample).map_or(String::new(), |v| v.to_string()))
            .collect();
        writeln!(out, "{}", row.join(","))?;
    }
    Ok(())
}

/// `names` and `values` as a JSON object, in order.
fn object(pairs: &[(&'static str, f64)]) -> Value {
    let map: Map<String, Value> = pairs
        .iter()
        .map(|(name, value)| ((*name).to_string(), Value::from(*value)))
        .collect();
    Value::Object(map)
}

/// The JSON document: `body`, `parameters`, `initial_state`, `options`,
/// `samples` (column arrays, `null` where a value does not exist), `outcome`
/// and `summary`.
pub fn to_json(simulation: &Simulation) -> Value {
    let outcome = &simulation.outcome;
    let mut samples = Map::new();
    for column in columns(with_axis(simulation)) {
        let values: Vec<Value> = outcome
            .samples
            .iter()
            .map(|s| (column.value)(s).map_or(Value::Null, Value::from))
            .collect();
        samples.insert(column.name.to_string(), Value::Array(values));
    }
    let options = &simulation.options;
    let stop = &outcome.stop;
    let stop_state = match stop {
        tt_model::simulate::StopReason::LiftOff { state, .. }
        | tt_model::simulate::StopReason::InvalidModel { state, .. }
        | tt_model::simulate::StopReason::LeftDomain { state, .. }
        | tt_model::simulate::StopReason::StepSizeUnderflow { state, .. } => json!(state),
        _ => Value::Null,
    };
    json!({
        "body": simulation.body,
        "parameters": object(&simulation.parameters),
        "initial_state": object(&simulation.initial),
        "options": {
            "t_end": options.t_end,
            "rtol": options.rtol,
            "atol": options.atol,
            "dt": options.dt,
            "method": options.method.name(),
        },
        "samples": samples,
        "outcome": {
            "stop": stop.kind(),
            "completed": stop.completed(),
            "message": stop.to_string(),
            "t_stop": stop.time(),
            "state_at_stop": stop_state,
        },
        "summary": {
            "theta_crosses_half_pi": outcome.theta_crosses_half_pi,
            "t_final": outcome.last.t,
            "theta_final": outcome.last.theta(),
            "omega3_final": outcome.last.omega3(),
            "energy_lost": outcome.energy_lost(),
            "jellett_drift": outcome.monitors.jellett_drift,
            "energy_increase": outcome.monitors.energy_increase,
            "energy_increase_relative": outcome.monitors.energy_increase_relative,
            "axis_norm_deviation": outcome.monitors.axis_norm_deviation,
            "accepted_steps": outcome.stats.accepted_steps,
            "rejected_steps": outcome.stats.rejected_steps,
            "rhs_evaluations": outcome.stats.rhs_evaluations,
            "jacobian_evaluations": outcome.stats.jacobian_evaluations,
            "wall_time": outcome.stats.wall_time,
        },
    })
}

/// Writes [`to_json`] (non-finite numbers, which JSON cannot hold, are `null`).
pub fn write_json(out: &mut impl Write, simulation: &Simulation) -> io::Result<()> {
    serde_json::to_writer(&mut *out, &to_json(simulation))?;
    writeln!(out)
}

/// The human-readable summary printed by `tt simulate`.
pub fn summary(simulation: &Simulation) -> String {
    let outcome = &simulation.outcome;
    let mut lines = Vec::new();
    lines.push(format!(
        "{} from t = 0 to {} s ({}, rtol {:e}, atol {:e})",
        simulation.body,
        simulation.options.t_end,
        simulation.options.method,
        simulation.options.rtol,
        simulation.options.atol
    ));
    lines.extend(simulation.notes.iter().cloned());
    lines.push(match outcome.theta_crosses_half_pi {
        Some(t) => format!("theta first crosses pi/2 at t = {t:.6} s"),
        None => "theta does not cross pi/2".to_string(),
    });
    lines.push(format!(
        "final (t = {:.6} s): theta = {:.9} rad, omega3 = {:.9} rad/s",
        outcome.last.t,
        outcome.last.theta(),
        outcome.last.omega3()
    ));
    lines.push(match outcome.samples.first() {
        Some(first) => format!(
            "energy lost: {:.6e} J ({:.4}% of {:.6e} J)",
            outcome.energy_lost(),
            100.0 * outcome.energy_lost() / first.energy,
            first.energy
        ),
        None => "energy lost: no sample was recorded".to_string(),
    });
    lines.push(match outcome.monitors.jellett_drift {
        Some(drift) => format!("largest relative drift of the Jellett integral: {drift:.3e}"),
        None => "Jellett integral: none for this body".to_string(),
    });
    lines.push(format!(
        "largest energy increase: {:.3e} J ({:.3e} relative)",
        outcome.monitors.energy_increase, outcome.monitors.energy_increase_relative
    ));
    if let Some(deviation) = outcome.monitors.axis_norm_deviation {
        lines.push(format!("largest | |e3| - 1 |: {deviation:.3e}"));
    }
    let stats = &outcome.stats;
    lines.push(format!(
        "steps: {} ({} accepted, {} rejected), rhs evaluations: {}, jacobian evaluations: {}",
        stats.steps(),
        stats.accepted_steps,
        stats.rejected_steps,
        stats.rhs_evaluations,
        stats.jacobian_evaluations
    ));
    lines.push(format!("wall time: {:.3} ms", 1e3 * stats.wall_time));
    lines.push(format!("stop: {}", outcome.stop));
    let mut text = lines.join("\n");
    text.push('\n');
    text
}
