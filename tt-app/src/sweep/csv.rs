//! The CSV of a sweep: a first line `# tt sweep DEFINITION` (the command
//! line that makes the sweep, with `--shard I/N` for a part), the header,
//! then one row per run in index order. Numbers are written in their
//! shortest round-trip form; what is not defined (no crossing of pi/2, no
//! Jellett integral, a value that is not finite) is an empty field, never NaN.

use std::io::{self, Write};

use crate::output::number::shortest;
use crate::sweep::classify::Record;
use crate::sweep::plan::Plan;
use crate::sweep::shard::Shard;

/// What the first line of a sweep's CSV starts with.
pub const MARK: &str = "# tt sweep ";

/// The columns after the index and the swept keys.
pub const RESULT_COLUMNS: [&str; 10] = [
    "class",
    "t_half_pi",
    "t_stop",
    "theta_final",
    "omega3_final",
    "theta_spread",
    "jellett_drift",
    "energy_increase",
    "stop",
    "reason",
];

/// The first line: the definition, and the shard if it is a part.
pub fn definition_line(plan: &Plan, shard: Shard) -> String {
    if shard == Shard::WHOLE && plan.args.shard.is_none() {
        format!("{MARK}{}\n", plan.definition())
    } else {
        format!("{MARK}{} --shard {shard}\n", plan.definition())
    }
}

/// The header line.
pub fn header_line(plan: &Plan) -> String {
    let mut columns = vec!["index".to_string()];
    columns.extend(plan.keys.iter().map(|k| k.name()));
    columns.extend(RESULT_COLUMNS.iter().map(|c| c.to_string()));
    columns.join(",") + "\n"
}

/// A field as CSV: quoted if it holds a comma, a quote or a line break.
fn quoted(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// The row of run `index` with the swept `values`.
pub fn row(index: usize, values: &[f64], record: &Record) -> String {
    let number = |v: Option<f64>| v.and_then(shortest).unwrap_or_default();
    let mut fields = vec![index.to_string()];
    fields.extend(values.iter().map(|v| number(Some(*v))));
    fields.push(record.class.name().to_string());
    fields.extend(
        [
            record.t_half_pi,
            record.t_stop,
            record.theta_final,
            record.omega3_final,
            record.theta_spread,
            record.jellett_drift,
            record.energy_increase,
        ]
        .map(number),
    );
    fields.push(record.stop.to_string());
    fields.push(quoted(&record.reason.replace(['\n', '\r'], " ")));
    fields.join(",") + "\n"
}

/// Writes `text`.
pub fn write_text(out: &mut impl Write, text: &str) -> io::Result<()> {
    out.write_all(text.as_bytes())
}

/// The index and the class name of a row (the first field, and the field
/// after the `keys` swept values); `None` for a row that does not have them.
pub fn index_and_class(line: &str, keys: usize) -> Option<(usize, &str)> {
    let mut fields = line.splitn(keys + 3, ',');
    let index = fields.next()?.parse().ok()?;
    let class = fields.nth(keys)?;
    Some((index, class))
}
