//! Running a sweep: each run built from its [`Point`], integrated and
//! classified ([`crate::sweep::integrate`] is the one call of `tt_model::simulate`), on a rayon
//! thread pool; the records handed on in index order as they finish.
//!
//! The workers take the next index from a shared counter, so the runs finish
//! roughly in order; a worker more than [`WINDOW`] runs ahead of the writer
//! waits, so that the reorder buffer holds at most [`WINDOW`] records
//! however many runs the sweep has.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::sync::{Condvar, Mutex};

use tt_model::simulate::{EulerEquations, Options, VectorEquations};
use tt_model::{ContactBody, VectorForm};

use crate::registry::{self, BodyEntry, BodyVisitor};
use crate::requests::FormName;
use crate::sweep::body::SweepBody;
use crate::sweep::classify::{Record, classify};
use crate::sweep::file_run::{Built, run_file};
use crate::sweep::integrate::{Ran, integrate};
use crate::sweep::plan::Plan;
use crate::sweep::point::{Point, point};

/// The most records waiting for an earlier run to finish.
pub const WINDOW: usize = 4096;

/// The integration options of a sweep's runs.
pub fn options(plan: &Plan) -> Options {
    plan.args.integration.options()
}

/// Checks what cannot differ between runs before any starts: the options,
/// the `--param`/`--init` keys, a default for every parameter not given,
/// the form for the body.
pub fn check(plan: &Plan) -> Result<(), String> {
    options(plan).validate().map_err(|e| e.to_string())?;
    let body = plan.body();
    if !body.has_vector_form() && plan.args.integration.form == Some(FormName::Vector) {
        return Err(match body {
            SweepBody::Builtin(_) => {
                format!("--form vector: the {} has only the Euler form", body.name())
            }
            SweepBody::File(_) => format!(
                "--form vector: the body {} has only the Euler form",
                body.name()
            ),
        });
    }
    if plan.runs > 0 {
        point(plan, 0)?;
    }
    Ok(())
}

/// Runs and classifies run `index` of `plan`; never fails: a run that cannot
/// start is an invalid record. `built` is the calling thread's interpreted
/// body of a body file (unused for a built-in body).
pub fn run_one(plan: &Plan, index: usize, options: &Options, built: &mut Built) -> Record {
    let point = match point(plan, index) {
        Ok(point) => point,
        Err(reason) => return Record::not_started(reason),
    };
    let euler = plan.args.integration.form == Some(FormName::Euler);
    let ran = match plan.body() {
        SweepBody::File(file) => run_file(file, &point, options, euler, built),
        SweepBody::Builtin(body) => registry::visit(
            *body,
            RunBuiltin {
                point: &point,
                options,
                euler,
            },
        ),
    };
    match ran {
        Ok((outcome, tracker)) => classify(&outcome, &tracker),
        Err(reason) => Record::not_started(reason),
    }
}

/// A run of a built-in body's type: [`run_body`] for a body with a vector
/// form, [`run_euler`] for one without ([`check`] refused `--form vector`).
struct RunBuiltin<'a> {
    point: &'a Point,
    options: &'a Options,
    /// `--form euler`.
    euler: bool,
}

impl BodyVisitor for RunBuiltin<'_> {
    type Output = Ran;

    fn visit<B: ContactBody>(self, _: &'static BodyEntry) -> Ran {
        run_euler::<B>(self.point, self.options)
    }

    fn visit_vector<B: VectorForm>(self, _: &'static BodyEntry) -> Ran {
        run_body::<B>(self.point, self.options, self.euler)
    }
}

/// A body with a vector form: that form, or the Euler form if asked.
fn run_body<B: VectorForm>(point: &Point, options: &Options, euler: bool) -> Ran {
    if euler {
        return run_euler::<B>(point, options);
    }
    let body = build::<B>(point)?;
    let y0 = body.euler_to_vector(&point.initial_values());
    integrate(&VectorEquations::new(body), &y0, options)
}

/// The Euler form.
fn run_euler<B: ContactBody>(point: &Point, options: &Options) -> Ran {
    let body = build::<B>(point)?;
    integrate(&EulerEquations::new(body), &point.initial_values(), options)
}

/// The body of `point`'s parameters.
fn build<B: ContactBody>(point: &Point) -> Result<B, String> {
    B::from_parameters(&point.parameter_values()).map_err(|e| format!("bad parameters: {e}"))
}

/// Runs this part of `plan` on `threads` threads, giving `write` every
/// record in index order (with its index); stops early if `write` fails,
/// returning its error.
pub fn run_all<E: Send>(
    plan: &Plan,
    threads: usize,
    mut write: impl FnMut(usize, Record) -> Result<(), E>,
) -> Result<(), E> {
    let options = options(plan);
    let shard = plan.shard;
    let total = shard.len(plan.runs);
    let pool = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool,
        // no threads to be had: run here, one at a time
        Err(_) => {
            let mut built = Built::default();
            for k in 0..total {
                let index = shard.index(k);
                write(index, run_one(plan, index, &options, &mut built))?;
            }
            return Ok(());
        }
    };
    let next = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let written = Mutex::new(0usize);
    let advanced = Condvar::new();
    let (sender, receiver) = mpsc::channel::<(usize, Record)>();
    std::thread::scope(|scope| {
        let (next, stop, written, advanced, options) =
            (&next, &stop, &written, &advanced, &options);
        let pool = &pool;
        let work = move || {
            pool.broadcast(|_| {
                let sender = sender.clone();
                let mut built = Built::default();
                loop {
                    let k = next.fetch_add(1, Ordering::Relaxed);
                    if k >= total || stop.load(Ordering::Relaxed) {
                        break;
                    }
                    {
                        let mut done = written.lock().unwrap_or_else(|e| e.into_inner());
                        while k >= *done + WINDOW && !stop.load(Ordering::Relaxed) {
                            done = advanced.wait(done).unwrap_or_else(|e| e.into_inner());
                        }
                    }
                    let index = shard.index(k);
                    if sender
                        .send((k, run_one(plan, index, options, &mut built)))
                        .is_err()
                    {
                        break;
                    }
                }
            });
        };
        let workers = scope.spawn(work);
        let mut waiting = BTreeMap::new();
        let mut expected = 0usize;
        let mut result = Ok(());
        for (k, record) in receiver.iter() {
            if result.is_err() {
                continue;
            }
            waiting.insert(k, record);
            while let Some(record) = waiting.remove(&expected) {
                if let Err(e) = write(shard.index(expected), record) {
                    result = Err(e);
                    stop.store(true, Ordering::Relaxed);
                    break;
                }
                expected += 1;
            }
            *written.lock().unwrap_or_else(|e| e.into_inner()) = expected;
            advanced.notify_all();
        }
        let _ = workers.join();
        result
    })
}
