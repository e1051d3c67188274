//! SIGINT and SIGTERM during `tt simulate`: the first one asks the run to
//! stop at its next step (what was computed is written, the summary says
//! "interrupted at t = ..."); a second SIGINT ends the process at once, a
//! second SIGTERM does not (`timeout` sends two at once). One
//! that arrives after the run ended, while the outputs are written, lets the
//! writing finish (the files are complete) and is reported: the summary
//! says so and the exit status is the signal's ([`during_write`]).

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

    /// Its name: `SIGINT` or `SIGTERM`.
    pub fn name(self) -> &'static str {
        match self {
            Signal::Interrupt => "SIGINT",
            Signal::Terminate => "SIGTERM",
        }
    }
}

/// Installs the handlers (once per process). Where they cannot be installed
/// the signals keep their default action (the process ends at once).
pub fn install() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        // The shutdown is armed by the flag, so it registers first: a second
        // Ctrl-C ends the process without waiting for the run.
        let _ = signal_hook::flag::register_conditional_shutdown(SIGINT, 130, &INTERRUPTED)
            .and_then(|_| signal_hook::flag::register(SIGINT, &INTERRUPTED));
        // A second SIGTERM does not: `timeout` sends its SIGTERM twice (to
        // the process and to its group), and a program that terminates
        // another waits, then sends SIGKILL.
        let _ = signal_hook::flag::register(SIGTERM, &TERMINATED);
    });
}

/// The environment variable of the tests' hook ([`test_hook`]).
pub const TEST_HOOK: &str = "TT_TEST_SIGNAL_DURING_WRITE";

/// For the tests of a signal arriving while the outputs are written (after
/// the run, which a signal would otherwise stop): where the environment
/// variable [`TEST_HOOK`] is `SIGINT` or `SIGTERM`, the process sends itself
/// that signal. Nothing otherwise.
pub fn test_hook() {
    let signal = match std::env::var(TEST_HOOK).as_deref() {
        Ok("SIGINT") => SIGINT,
        Ok("SIGTERM") => SIGTERM,
        _ => return,
    };
    let _ = signal_hook::low_level::raise(signal);
}

/// The signal that arrived after a run ended, while its outputs were
/// written (`None` if none did, or if the run was stopped by it).
pub fn during_write(stop: &tt_model::simulate::StopReason) -> Option<Signal> {
    match stop {
        tt_model::simulate::StopReason::Interrupted { .. } => None,
        _ => received(),
    }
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
