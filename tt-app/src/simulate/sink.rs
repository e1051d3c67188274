//! [`Sink`]: where the samples of a `tt simulate` run go as they are made:
//! the `--output` file, a thinned copy for the plot, the progress bar.

use std::io;

use tt_model::simulate::{Observer, Options, Reads, Sample};

use crate::atomic_file::AtomicFile;
use crate::output::columns::ColumnStore;
use crate::output::csv::CsvWriter;
use crate::output::json::JsonWriter;
use crate::simulate::progress::Progress;

/// The most samples kept for the plot; longer runs keep every k-th.
pub const PLOT_POINTS: usize = 4000;

/// The data file being written.
#[derive(Debug)]
pub enum DataWriter {
    /// CSV rows, straight into the file.
    Csv(CsvWriter<AtomicFile>),
    /// JSON columns, spilled until the document is assembled into the file.
    Json(JsonWriter, AtomicFile),
    /// Columns in memory, for the caller of [`crate::simulate::simulate_to_columns`].
    Columns(ColumnStore),
}

impl DataWriter {
    fn row(&mut self, sample: &Sample) -> io::Result<()> {
        match self {
            DataWriter::Csv(csv) => csv.row(sample),
            DataWriter::Json(json, _) => json.row(sample),
            DataWriter::Columns(store) => {
                store.row(sample);
                Ok(())
            }
        }
    }
}

/// The observer of a `tt simulate` run.
pub struct Sink<'a> {
    /// The data file, if `--output` was given.
    pub data: Option<DataWriter>,
    /// The first error writing it (the run goes on; the summary says so).
    pub data_error: Option<io::Error>,
    /// The samples kept for the plot (every `stride`-th); none without a plot.
    pub plot: Vec<Sample>,
    /// Whether the run is plotted.
    plotted: bool,
    stride: usize,
    seen: usize,
    /// The index of the next sample kept for the plot.
    next_kept: usize,
    progress: Progress,
    /// The initial Euler coordinates as given (slot in `EulerState::to_array`,
    /// value), written in the first row instead of their round trip through
    /// the integrated form.
    initial_euler: Vec<(usize, f64)>,
    interrupted: &'a dyn Fn() -> bool,
}

impl<'a> Sink<'a> {
    /// A sink for a run with `options`, writing to `data`, keeping samples
    /// for the plot if `plotted`.
    pub fn new(
        options: &Options,
        data: Option<DataWriter>,
        plotted: bool,
        initial_euler: Vec<(usize, f64)>,
        interrupted: &'a dyn Fn() -> bool,
    ) -> Self {
        let count = options.sample_count();
        Sink {
            data,
            data_error: None,
            plot: Vec::with_capacity(if plotted {
                count.min(PLOT_POINTS) + 2
            } else {
                0
            }),
            plotted,
            stride: count.div_ceil(PLOT_POINTS).max(1),
            seen: 0,
            next_kept: 0,
            progress: Progress::new(count),
            initial_euler,
            interrupted,
        }
    }

    /// The end of the run: clears the progress bar, and keeps `last` (the
    /// final state) for the plot if it is not kept yet.
    pub fn finish(&mut self, last: &Sample) {
        self.progress.finish();
        if self.plotted && self.plot.last().is_none_or(|s| s.t < last.t) {
            self.plot.push(last.clone());
        }
    }

    fn take(&mut self, sample: &Sample) {
        if let Some(data) = &mut self.data
            && self.data_error.is_none()
            && let Err(e) = data.row(sample)
        {
            self.data_error = Some(e);
        }
        if self.plotted && self.seen == self.next_kept {
            self.plot.push(sample.clone());
            self.next_kept += self.stride;
        }
        self.seen += 1;
        self.progress.update();
    }
}

impl Observer for Sink<'_> {
    fn sample(&mut self, sample: &Sample) {
        if self.seen == 0 && !self.initial_euler.is_empty() {
            let mut first = sample.clone();
            let mut euler = first.euler_state.to_array();
            for (slot, value) in std::mem::take(&mut self.initial_euler) {
                euler[slot] = value;
            }
            first.euler_state = tt_model::EulerState::from_array(euler);
            self.take(&first);
        } else {
            self.take(sample);
        }
    }

    fn interrupted(&mut self) -> bool {
        (self.interrupted)()
    }

    /// The data file and the plot read every sample; the progress bar (on a
    /// terminal) only counts them.
    fn reads(&self) -> Reads {
        if self.data.is_some() || self.plotted {
            Reads::Everything
        } else if self.progress.on_terminal() {
            Reads::States
        } else {
            Reads::Nothing
        }
    }
}
