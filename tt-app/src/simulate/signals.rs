//! SIGINT and SIGTERM during `tt simulate`: the first one asks the run to
//! stop at its next step (what was computed is written, the summary says
//! "interrupted at t = ..."); a second one ends the process at once.

use std::sync::Once;
use std::sync::atomic::{AtomicBool, Ordering};

use signal_hook::consts::{SIGINT, SIGTERM};

/// Set by SIGINT.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);
/// Set by SIGTERM.
static TERMINATED: AtomicBool = AtomicBool::new(false);

/// A signal that asked the run to stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Signal {
    /// SIGINT (Ctrl-C): exit status 130.
    Interrupt,
    /// SIGTERM: exit status 143.
    Terminate,
}

impl Signal {
    /// The exit status after it: 128 + the signal number, as a shell reports
    /// a process killed by it.
    pub fn exit_code(self) -> u8 {
        match self {
            Signal::Interrupt => 130,
            Signal::Terminate => 143,
        }
    }
}

/// Installs the handlers (once per process). Where they cannot be installed
/// the signals keep their default action (the process ends at once).
pub fn install() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        for (signal, flag, status) in [(SIGINT, &INTERRUPTED, 130), (SIGTERM, &TERMINATED, 143)] {
            // The shutdown is armed by the flag, so it registers first: a
            // second signal ends the process without waiting for the run.
            let _ = signal_hook::flag::register_conditional_shutdown(signal, status, flag)
                .and_then(|_| signal_hook::flag::register(signal, flag));
        }
    });
}

/// The first signal received since [`install`], if any.
pub fn received() -> Option<Signal> {
    if INTERRUPTED.load(Ordering::SeqCst) {
        Some(Signal::Interrupt)
    } else if TERMINATED.load(Ordering::SeqCst) {
        Some(Signal::Terminate)
    } else {
        None
    }
}
