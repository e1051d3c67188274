//! [`Native`]: a tape's machine code, and the one unsafe call into it.

use std::fmt;

use cranelift_jit::JITModule;
use tt_symbolic::tape::Listing;

use crate::error::JitError;
use crate::lower::{self, Entry};

/// The machine code of one tape's [`Listing`]: evaluates the tape's outputs
/// given its constants. See the [crate documentation](crate).
pub struct Native {
    /// The module owning the code's memory (freed when dropped).
    module: Option<JITModule>,
    entry: Entry,
    /// The number of constants, state coordinates and outputs the code
    /// reads and writes.
    constants: usize,
    state: usize,
    outputs: usize,
}

// SAFETY: after `finalize_definitions` the module is never used again but
// to free its memory when the `Native` is dropped (which needs `&mut`, so no
// call is running then). The code is immutable and reentrant: a call reads
// only the slices `eval` passes and writes only its own output slice, so
// calls from any number of threads at once are sound.
unsafe impl Send for Native {}
// SAFETY: see `Send`: `&Native` only gives access to `eval`.
unsafe impl Sync for Native {}

impl fmt::Debug for Native {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Native")
            .field("constants", &self.constants)
            .field("state", &self.state)
            .field("outputs", &self.outputs)
            .finish_non_exhaustive()
    }
}

impl Drop for Native {
    fn drop(&mut self) {
        if let Some(module) = self.module.take() {
            // SAFETY: the only pointer into the module's memory is `entry`,
            // which dies with `self`.
            unsafe { module.free_memory() };
        }
    }
}

impl Native {
    /// Compiles `listing` to machine code for this processor.
    pub fn compile(listing: &Listing) -> Result<Native, JitError> {
        let (module, entry) = lower::compile(listing)?;
        Ok(Native {
            module: Some(module),
            entry,
            constants: listing.first,
            state: listing.state_len(),
            outputs: listing.outputs.len(),
        })
    }

    /// The number of outputs.
    pub fn len(&self) -> usize {
        self.outputs
    }

    /// Whether the code computes no output.
    pub fn is_empty(&self) -> bool {
        self.outputs == 0
    }

    /// Evaluates the outputs at the state `y` into `out`, with `constants`
    /// the [`Tape::constants`](tt_symbolic::tape::Tape::constants) of a tape
    /// of the listing compiled. No allocation.
    ///
    /// # Panics
    ///
    /// If `constants`, `y` or `out` is shorter than the listing needs.
    pub fn eval(&self, constants: &[f64], y: &[f64], out: &mut [f64]) {
        assert!(
            constants.len() >= self.constants && y.len() >= self.state && out.len() >= self.outputs,
            "native code: {} constants, {} state values and {} outputs needed, {}, {} and {} given",
            self.constants,
            self.state,
            self.outputs,
            constants.len(),
            y.len(),
            out.len()
        );
        // SAFETY: the code reads `constants[..self.constants]` and
        // `y[..self.state]` and writes `out[..self.outputs]` (the offsets
        // `lower` emits come from the listing these counts were taken from),
        // all in bounds by the check above; it has no other effect.
        unsafe { (self.entry)(constants.as_ptr(), y.as_ptr(), out.as_mut_ptr()) }
    }
}
