//! The outputs of `tt simulate`: the samples as CSV ([`csv`]) or JSON
//! ([`json`]), written as they are made, and the summary ([`mod@summary`]).
//!
//! Every number is written in its shortest round-trip form ([`number`]); a
//! value that does not exist at a sample (the Jellett integral of a body
//! without one, `phi_dot` on the symmetry axis, `g_n` where its denominator
//! vanishes) is an empty CSV field and a JSON `null`, never NaN.

pub mod columns;
pub mod csv;
pub mod json;
pub mod number;
pub mod spill;
pub mod summary;

use std::path::Path;

use tt_model::simulate::Sample;

pub use summary::summary;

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

/// Which columns a run has, known from the model before the run starts (so
/// that the header does not depend on whether samples were made).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Layout {
    /// The names of the integrated state's coordinates, when they are not the
    /// Euler coordinates (the vector form's `L_x, ..., e3_z, ..., r_dot_y`:
    /// defined everywhere, unlike the Euler angles); empty otherwise.
    pub state: Vec<String>,
    /// Whether the state carries `e3` (an `axis_norm` column).
    pub axis: bool,
    /// The body's declared quantities (the tippe top's `rolling_energy` and
    /// `routh`), after `jellett`.
    pub quantities: Vec<String>,
}

/// Where a column's values come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Source {
    Time,
    Euler(usize),
    NormalForce,
    Energy,
    Jellett,
    Quantity(usize),
    Denominator,
    State(usize),
    AxisNorm,
}

/// A column of the output: its name and where its values come from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Column {
    /// The header.
    pub name: String,
    source: Source,
}

impl Column {
    /// The column's value at `sample`; `None` where it does not exist or is
    /// not finite.
    pub fn value(&self, sample: &Sample) -> Option<f64> {
        let value = match self.source {
            Source::Time => Some(sample.t),
            Source::Euler(i) => sample.euler_coordinate(i),
            Source::NormalForce => Some(sample.g_n),
            Source::Energy => Some(sample.energy),
            Source::Jellett => sample.jellett,
            Source::Quantity(i) => sample.quantities.get(i).copied(),
            Source::Denominator => Some(sample.g_n_denominator),
            Source::State(i) => sample.y.get(i).copied(),
            Source::AxisNorm => sample.axis_norm,
        };
        value.filter(|v| v.is_finite())
    }
}

/// The names of the Euler columns, in the order of `EulerState::to_array`.
const EULER: [&str; 6] = ["theta", "theta_dot", "phi_dot", "omega3", "nu_x", "nu_y"];

/// The columns, in order: `t`, the Euler state, `g_n`, `energy`, `jellett`,
/// the declared quantities, `g_n_denominator`, then the integrated state
/// where it is not the Euler state, and `axis_norm` where the state carries e3.
///
/// ```
/// use tt_app::output::{columns, Layout};
/// let names: Vec<String> = columns(&Layout::default()).into_iter().map(|c| c.name).collect();
/// assert_eq!(names.join(","), "t,theta,theta_dot,phi_dot,omega3,nu_x,nu_y,g_n,energy,jellett,g_n_denominator");
/// ```
pub fn columns(layout: &Layout) -> Vec<Column> {
    let column = |name: &str, source| Column {
        name: name.to_string(),
        source,
    };
    let mut columns = vec![column("t", Source::Time)];
    columns.extend(
        EULER
            .iter()
            .enumerate()
            .map(|(i, name)| column(name, Source::Euler(i))),
    );
    columns.push(column("g_n", Source::NormalForce));
    columns.push(column("energy", Source::Energy));
    columns.push(column("jellett", Source::Jellett));
    columns.extend(
        layout
            .quantities
            .iter()
            .enumerate()
            .map(|(i, name)| column(name, Source::Quantity(i))),
    );
    columns.push(column("g_n_denominator", Source::Denominator));
    columns.extend(
        layout
            .state
            .iter()
            .enumerate()
            .map(|(i, name)| column(name, Source::State(i))),
    );
    if layout.axis {
        columns.push(column("axis_norm", Source::AxisNorm));
    }
    columns
}
