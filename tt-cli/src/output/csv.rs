//! The CSV output, one row per sample as it is made.

use std::io::{self, Write};

use tt_model::simulate::Sample;

use crate::output::number::shortest;
use crate::output::{columns, Column, Layout};

/// Writes a header row, then one row per sample (SI units, radians; an
/// empty field where a quantity does not exist at that sample).
///
/// ```
/// use tt::output::{csv::CsvWriter, Layout};
/// let mut csv = CsvWriter::new(Vec::new(), &Layout::default()).unwrap();
/// let text = String::from_utf8(csv.into_inner()).unwrap();
/// assert!(text.starts_with("t,theta,"));
/// ```
#[derive(Debug)]
pub struct CsvWriter<W: Write> {
    out: W,
    columns: Vec<Column>,
    line: String,
}

impl<W: Write> CsvWriter<W> {
    /// A writer of the columns of `layout` to `out`; writes the header.
    pub fn new(mut out: W, layout: &Layout) -> io::Result<Self> {
        let columns = columns(layout);
        let header: Vec<&str> = columns.iter().map(|c| c.name.as_str()).collect();
        writeln!(out, "{}", header.join(","))?;
        Ok(CsvWriter {
            out,
            columns,
            line: String::new(),
        })
    }

    /// Writes the row of `sample`.
    pub fn row(&mut self, sample: &Sample) -> io::Result<()> {
        self.line.clear();
        for (i, column) in self.columns.iter().enumerate() {
            if i > 0 {
                self.line.push(',');
            }
            if let Some(text) = column.value(sample).and_then(shortest) {
                self.line.push_str(&text);
            }
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())
    }

    /// The underlying writer.
    pub fn into_inner(self) -> W {
        self.out
    }
}
