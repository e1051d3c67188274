//! The CSV output, one row per sample as it is made, through the `csv`
//! crate's writer.

use std::io::{self, Write};

use tt_model::simulate::Sample;

use crate::output::number::Buffer;
use crate::output::{Column, Layout, columns};

/// Writes a header row, then one row per sample (SI units, radians; an
/// empty field where a quantity does not exist at that sample, numbers in
/// their [`shortest`](crate::output::number::shortest) form).
///
/// ```
/// use tt_app::output::{csv::CsvWriter, Layout};
/// let csv = CsvWriter::new(Vec::new(), &Layout::default()).unwrap();
/// let text = String::from_utf8(csv.into_inner().unwrap()).unwrap();
/// assert!(text.starts_with("t,theta,"));
/// ```
#[derive(Debug)]
pub struct CsvWriter<W: Write> {
    /// Boxed: the csv writer's state is large beside the other outputs'.
    out: Box<csv::Writer<W>>,
    columns: Vec<Column>,
}

impl<W: Write> CsvWriter<W> {
    /// A writer of the columns of `layout` to `out`; writes the header.
    pub fn new(out: W, layout: &Layout) -> io::Result<Self> {
        let columns = columns(layout);
        let mut out = Box::new(
            csv::WriterBuilder::new()
                .terminator(csv::Terminator::Any(b'\n'))
                .from_writer(out),
        );
        out.write_record(columns.iter().map(|c| c.name.as_str()))?;
        Ok(CsvWriter { out, columns })
    }

    /// Writes the row of `sample`.
    pub fn row(&mut self, sample: &Sample) -> io::Result<()> {
        let mut buffer = Buffer::new();
        for column in &self.columns {
            let text = column.value(sample).and_then(|v| buffer.format(v));
            self.out.write_field(text.unwrap_or(""))?;
        }
        self.out.write_record(None::<&[u8]>)?;
        Ok(())
    }

    /// The writer the rows went to, once they are all written to it.
    pub fn get_ref(&self) -> &W {
        self.out.get_ref()
    }

    /// The underlying writer, with every row written to it.
    pub fn into_inner(self) -> io::Result<W> {
        self.out.into_inner().map_err(|e| e.into_error())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tt_model::EulerState;

    #[test]
    fn rows_have_shortest_numbers_and_empty_missing_fields() {
        let mut csv = CsvWriter::new(Vec::new(), &Layout::default()).unwrap();
        let sample = Sample {
            t: 0.01,
            y: vec![],
            euler_state: EulerState {
                theta: 0.1,
                phi_dot: f64::NAN,
                omega3: 155.0,
                ..EulerState::default()
            },
            g_n: 1e100,
            g_n_denominator: -2.5e-7,
            energy: f64::INFINITY,
            jellett: None,
            axis_norm: None,
            quantities: vec![],
        };
        csv.row(&sample).unwrap();
        let text = String::from_utf8(csv.into_inner().unwrap()).unwrap();
        assert_eq!(
            text,
            "t,theta,theta_dot,phi_dot,omega3,nu_x,nu_y,g_n,energy,jellett,g_n_denominator\n\
             0.01,0.1,0,,155,0,0,1e100,,,-2.5e-7\n"
        );
    }
}
