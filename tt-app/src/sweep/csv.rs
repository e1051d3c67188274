//! The CSV of a sweep: a first line `# tt sweep DEFINITION` (the command
//! line that makes the sweep, with `--shard I/N` for a part), the header,
//! then one row per run in index order. Numbers are written in their
//! shortest round-trip form; what is not defined (no crossing of pi/2, no
//! Jellett integral, a value that is not finite) is an empty field, never NaN.

use std::io::{self, Write};

use crate::output::number::shortest;
use crate::sweep::classify::{Class, Record};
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
    if plan.args.check {
        columns.push(CHECK_COLUMN.to_string());
    }
    columns.join(",") + "\n"
}

/// The column of `--check`: the class of the run at the tighter tolerance.
pub const CHECK_COLUMN: &str = "class_at_check";

/// A field as CSV: quoted if it holds a comma, a quote or a line break.
fn quoted(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

/// The row of run `index` with the swept `values`; with `checked`, the
/// class at the tighter tolerance last (empty for a run that did not start).
pub fn row(index: usize, values: &[f64], record: &Record, checked: bool) -> String {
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
    if checked {
        fields.push(record.class_at_check.map_or("", Class::name).to_string());
    }
    fields.join(",") + "\n"
}

/// Writes `text`.
pub fn write_text(out: &mut impl Write, text: &str) -> io::Result<()> {
    out.write_all(text.as_bytes())
}

/// The fields of a row: split at the commas outside quotes, a quoted
/// field unquoted; `None` for a quote left open.
fn fields(line: &str) -> Option<Vec<String>> {
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut chars = line.chars().peekable();
    let mut quoted = false;
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (false, ',') => fields.push(std::mem::take(&mut field)),
            (false, '"') if field.is_empty() => quoted = true,
            (true, '"') if chars.peek() == Some(&'"') => {
                chars.next();
                field.push('"');
            }
            (true, '"') => quoted = false,
            (_, c) => field.push(c),
        }
    }
    (!quoted).then(|| {
        fields.push(field);
        fields
    })
}

/// The class at the tighter tolerance of a row of a `--check` sweep of
/// `plan` (`None` for a sweep without `--check`, or a run that did not
/// start).
///
/// ```
/// use tt_app::sweep::csv::class_at_check;
/// use tt_app::sweep::{body::SweepBody, plan::Plan, classify::Class};
/// use tt_app::requests::SweepRequest;
/// use tt_app::sweep::grid::parse_list;
/// let args = SweepRequest { lists: vec![parse_list("alpha=0.3,0.4").unwrap()], check: true, ..Default::default() };
/// let plan = Plan::new(&args, SweepBody::load(&args).unwrap()).unwrap();
/// let row = "1,0.4,inverted,5.2,,3.1,12,1e-3,3.96e-11,1e-9,completed,,lift_off\n";
/// assert_eq!(class_at_check(row, &plan), Some(Class::LiftOff));
/// ```
pub fn class_at_check(line: &str, plan: &Plan) -> Option<Class> {
    if !plan.args.check {
        return None;
    }
    let fields = fields(line.trim_end_matches(['\n', '\r']))?;
    Class::from_name(fields.last()?)
}

/// Checks a row of a sweep's CSV as the sweep of `plan` writes run `index`:
/// as many fields as the header, the index, the swept values of that run
/// (bit for bit), a known class, numbers (or empty) where the results are
/// numbers, a stop's kind. Gives the class, or what is wrong.
///
/// ```
/// use tt_app::sweep::csv::check_row;
/// use tt_app::sweep::{body::SweepBody, plan::Plan};
/// use tt_app::requests::SweepRequest;
/// use tt_app::sweep::grid::parse_list;
/// let args = SweepRequest { lists: vec![parse_list("alpha=0.3,0.4").unwrap()], ..Default::default() };
/// let plan = Plan::new(&args, SweepBody::load(&args).unwrap()).unwrap();
/// let row = "1,0.4,inverted,5.2,,3.1,12,1e-3,3.96e-11,1e-9,completed,";
/// assert_eq!(check_row(row, &plan, 1), Ok(tt_app::sweep::classify::Class::Inverted));
/// // another run's values, a number cut short, a field too many
/// assert!(check_row(&row.replace(",0.4,", ",0.5,"), &plan, 1).unwrap_err().contains("alpha"));
/// assert!(check_row(&row.replace("3.96e-11", "3.96e"), &plan, 1).unwrap_err().contains("jellett_drift"));
/// assert!(check_row(&format!("{row},x"), &plan, 1).unwrap_err().contains("13 fields"));
/// ```
pub fn check_row(line: &str, plan: &Plan, index: usize) -> Result<Class, String> {
    let keys = plan.keys.len();
    let expected = 1 + keys + RESULT_COLUMNS.len() + usize::from(plan.args.check);
    let fields = fields(line).ok_or("a quoted field is not closed")?;
    if fields.len() != expected {
        return Err(format!(
            "{} fields where the header has {expected}",
            fields.len()
        ));
    }
    if fields[0] != index.to_string() {
        return Err(format!(
            "the index is {:?} where the row of run {index} is expected",
            fields[0]
        ));
    }
    let values = plan.values(index);
    for ((key, value), field) in plan.keys.iter().zip(&values).zip(&fields[1..]) {
        let same = field
            .parse::<f64>()
            .is_ok_and(|read| read.to_bits() == value.to_bits());
        if !same {
            return Err(format!(
                "{} is {field:?} where run {index} of the sweep has {}",
                key.name(),
                shortest(*value).unwrap_or_default()
            ));
        }
    }
    let class = Class::from_name(&fields[1 + keys])
        .ok_or_else(|| format!("the class {:?} is not one of a sweep's", fields[1 + keys]))?;
    for (name, field) in RESULT_COLUMNS[1..8].iter().zip(&fields[2 + keys..]) {
        let number = field.is_empty() || field.parse::<f64>().is_ok_and(f64::is_finite);
        // a number cut short still parses: its form must be the shortest one
        // the sweep writes
        let whole = field.is_empty()
            || field
                .parse::<f64>()
                .ok()
                .and_then(shortest)
                .is_some_and(|s| s == *field);
        if !number || !whole {
            return Err(format!(
                "{name} is {field:?}, not a number as the sweep writes it"
            ));
        }
    }
    let stop = &fields[9 + keys];
    if stop.is_empty() || !stop.bytes().all(|b| b.is_ascii_lowercase() || b == b'_') {
        return Err(format!("stop is {stop:?}, not a stop's kind"));
    }
    if plan.args.check {
        let checked = &fields[11 + keys];
        if !checked.is_empty() && Class::from_name(checked).is_none() {
            return Err(format!(
                "{CHECK_COLUMN} is {checked:?}, not one of a sweep's classes"
            ));
        }
    }
    Ok(class)
}
