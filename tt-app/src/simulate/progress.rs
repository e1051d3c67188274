//! The progress bar of a long `tt simulate` run.

use std::io::{self, IsTerminal};
use std::time::{Duration, Instant};

use indicatif::ProgressBar;

/// How long a run goes before it shows a progress bar (on a terminal).
const PROGRESS_AFTER: Duration = Duration::from_millis(500);

/// A progress bar on stderr, shown only on a terminal and only once the run
/// has lasted [`PROGRESS_AFTER`].
pub(crate) struct Progress {
    start: Instant,
    total: usize,
    done: u64,
    terminal: bool,
    bar: Option<ProgressBar>,
}

impl Progress {
    pub(crate) fn new(total: usize) -> Self {
        Progress {
            start: Instant::now(),
            total,
            done: 0,
            terminal: io::stderr().is_terminal(),
            bar: None,
        }
    }

    /// Whether the bar can be shown (stderr is a terminal).
    pub(crate) fn on_terminal(&self) -> bool {
        self.terminal
    }

    pub(crate) fn update(&mut self) {
        self.done += 1;
        if !self.terminal {
            return;
        }
        if self.bar.is_none() && self.start.elapsed() >= PROGRESS_AFTER {
            self.bar = Some(ProgressBar::new(self.total as u64));
        }
        if let Some(bar) = &self.bar {
            bar.set_position(self.done);
        }
    }

    pub(crate) fn finish(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}
