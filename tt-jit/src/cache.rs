//! The compiled listings of the process: a tape compiled for many parameter
//! sets (the runs of a sweep) is compiled to machine code once.

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

use tt_symbolic::tape::{Listing, Tape};

use crate::error::JitError;
use crate::native::Native;

/// Every listing compiled so far, by its full text (no hash collision can
/// hand out the wrong code).
fn cache() -> &'static Mutex<HashMap<Listing, Arc<Native>>> {
    static CACHE: OnceLock<Mutex<HashMap<Listing, Arc<Native>>>> = OnceLock::new();
    CACHE.get_or_init(Default::default)
}

/// The machine code of `listing`, compiled on first use.
fn native(listing: Listing) -> Result<Arc<Native>, JitError> {
    // a poisoned lock only means another thread panicked mid-insert: the
    // map itself is still whole
    let mut map = cache().lock().unwrap_or_else(|e| e.into_inner());
    if let Some(native) = map.get(&listing) {
        return Ok(Arc::clone(native));
    }
    let native = Arc::new(Native::compile(&listing)?);
    map.insert(listing, Arc::clone(&native));
    Ok(native)
}

impl Native {
    /// The machine code of `tape`'s listing, compiled once per process:
    /// the tapes of one program for different parameter values share it.
    pub fn for_tape(tape: &Tape) -> Result<Arc<Native>, JitError> {
        native(tape.listing())
    }
}
