//! A run of a body from a file: its [`InterpretedBody`] built from the
//! shared derived body with the run's parameters, integrated in the vector
//! form where the body has one (the Euler form with `--form euler`), by the
//! integrator and classifier of the built-in bodies.
//!
//! Building an interpreted body from the derived body makes every program
//! and compiles its tape, several milliseconds; an interpreted body is not
//! `Sync` (its tapes have scratch registers), so each worker thread keeps its
//! own [`Built`]: the body of its last parameters, used again while they
//! stay the same (a sweep over initial values builds one body per thread),
//! and for other parameters turned into theirs by
//! `InterpretedBody::with_parameters` (the constants computed again, the
//! programs and machine code kept: microseconds, and bit for bit the body
//! `InterpretedBody::new` would build).

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use tt_model::interpreted::InterpretedBody;
use tt_model::simulate::Options;
use tt_symbolic::DerivedBody;

use crate::sweep::file::SweepFile;
use crate::sweep::integrate::{Ran, integrate};
use crate::sweep::point::Point;

/// A worker's interpreted body, with the parameters it was built for (their bits).
#[derive(Debug, Default)]
pub struct Built {
    last: Option<(Vec<u64>, InterpretedBody)>,
}

impl Built {
    /// The interpreted body of `derived` with the parameters `values`: the
    /// last one if built for the same values, bit for bit, a new one
    /// otherwise; the reason if the values make no body.
    pub fn body(
        &mut self,
        derived: &DerivedBody,
        values: &[f64],
    ) -> Result<&InterpretedBody, String> {
        let key: Vec<u64> = values.iter().map(|v| v.to_bits()).collect();
        if !matches!(&self.last, Some((built, _)) if *built == key) {
            let body = match &self.last {
                Some((_, last)) => last.with_parameters(values),
                None => InterpretedBody::new(derived, values),
            }
            .map_err(|e| format!("bad parameters: {e}"))?;
            self.last = Some((key, body));
        }
        match &self.last {
            Some((_, body)) => Ok(body),
            None => Err("internal: no body built".into()),
        }
    }
}

/// Runs `point` of the body of `file`.
pub fn run_file(
    file: &SweepFile,
    point: &Point,
    options: &Options,
    euler: bool,
    built: &mut Built,
    stop: &Arc<AtomicBool>,
) -> Ran {
    let body = built.body(&file.body, &point.parameter_values())?;
    let initial = point.initial_values();
    match body.vector() {
        Some(vector) if !euler => {
            let y0 = body
                .euler_to_vector(&initial)
                .ok_or("internal: no vector state")?;
            integrate(&vector, &y0, options, stop)
        }
        _ => integrate(&body.euler(), &initial, options, stop),
    }
}
