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
use std::sync::mpsc::{self, RecvTimeoutError};
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

use tt_model::simulate::{EulerEquations, Options, VectorEquations, check_options};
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

/// The most threads a sweep runs on, whatever `--threads` asks.
pub const MAX_THREADS: usize = 256;

/// How often the writer asks whether the sweep was interrupted while no
/// record arrives.
const POLL: Duration = Duration::from_millis(50);

/// The threads of a sweep of `runs` runs: `asked` (every core if `None`),
/// at most one a run and at most [`MAX_THREADS`]; and, where `asked` was
/// lowered, the sentence that says so.
///
/// ```
/// use tt_app::sweep::runner::thread_count;
/// assert_eq!(thread_count(Some(4), 100).0, 4);
/// let (threads, note) = thread_count(Some(10000), 2);
/// assert_eq!(threads, 2);
/// assert_eq!(note.as_deref(), Some("--threads 10000 lowered to 2, one thread a run"));
/// assert_eq!(thread_count(Some(10000), 100_000).0, 256);
/// ```
pub fn thread_count(asked: Option<u16>, runs: usize) -> (usize, Option<String>) {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let wanted = asked.map_or(cores, usize::from);
    let threads = wanted.min(runs.max(1)).min(MAX_THREADS);
    let note = match asked {
        Some(a) if usize::from(a) > threads && threads == runs.max(1) => Some(format!(
            "--threads {a} lowered to {threads}, one thread a run"
        )),
        Some(a) if usize::from(a) > threads => Some(format!(
            "--threads {a} lowered to {threads}, the most a sweep runs on"
        )),
        _ => None,
    };
    (threads, note)
}

/// How [`run_from`] ended when no write failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Finished {
    /// Every run was written.
    All,
    /// Interrupted: the runs written are those before this index of the part
    /// (`k`, counting the skipped ones), the rest were not.
    Stopped(usize),
}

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
///
/// A run still going when `stop` is set stops at its next step (its record
/// is not a result: [`run_from`] does not hand it on).
pub fn run_one(
    plan: &Plan,
    index: usize,
    options: &Options,
    built: &mut Built,
    stop: &Arc<AtomicBool>,
) -> Record {
    let point = match point(plan, index) {
        Ok(point) => point,
        Err(reason) => return Record::not_started(reason),
    };
    let euler = plan.args.integration.form == Some(FormName::Euler);
    let mut run = |options: &Options| {
        let ran = match plan.body() {
            SweepBody::File(file) => run_file(file, &point, options, euler, built, stop),
            SweepBody::Builtin(body) => registry::visit(
                *body,
                RunBuiltin {
                    point: &point,
                    options,
                    euler,
                    stop,
                },
            ),
        };
        match ran {
            Ok((outcome, tracker)) => classify(&outcome, &tracker),
            Err(reason) => Record::not_started(reason),
        }
    };
    let mut record = run(options);
    if plan.args.check && record.stop != "not_started" {
        // the plan checked that the tighter tolerance can be served
        if let Ok(reference) = check_options(options) {
            record.class_at_check = Some(run(&reference).class);
        }
    }
    record
}

/// A run of a built-in body's type: [`run_body`] for a body with a vector
/// form, [`run_euler`] for one without ([`check`] refused `--form vector`).
struct RunBuiltin<'a> {
    point: &'a Point,
    options: &'a Options,
    /// `--form euler`.
    euler: bool,
    stop: &'a Arc<AtomicBool>,
}

impl BodyVisitor for RunBuiltin<'_> {
    type Output = Ran;

    fn visit<B: ContactBody>(self, _: &'static BodyEntry) -> Ran {
        run_euler::<B>(self.point, self.options, self.stop)
    }

    fn visit_vector<B: VectorForm>(self, _: &'static BodyEntry) -> Ran {
        run_body::<B>(self.point, self.options, self.euler, self.stop)
    }
}

/// A body with a vector form: that form, or the Euler form if asked.
fn run_body<B: VectorForm>(
    point: &Point,
    options: &Options,
    euler: bool,
    stop: &Arc<AtomicBool>,
) -> Ran {
    if euler {
        return run_euler::<B>(point, options, stop);
    }
    let body = build::<B>(point)?;
    let y0 = body.euler_to_vector(&point.initial_values());
    integrate(&VectorEquations::new(body), &y0, options, stop)
}

/// The Euler form.
fn run_euler<B: ContactBody>(point: &Point, options: &Options, stop: &Arc<AtomicBool>) -> Ran {
    let body = build::<B>(point)?;
    integrate(
        &EulerEquations::new(body),
        &point.initial_values(),
        options,
        stop,
    )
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
    write: impl FnMut(usize, Record) -> Result<(), E>,
) -> Result<(), E> {
    run_from(plan, threads, 0, &|| false, write).map(drop)
}

/// Runs this part of `plan` from its `skip`-th run on (the earlier ones were
/// made before: `--resume`) on `threads` threads, giving `write` every record
/// in index order (with its index); stops early if `write` fails, returning
/// its error, or once `interrupted()` (asked between records, and at least
/// every 50 ms): the runs going then stop at their next step, and no record
/// after the last one written is handed on.
pub fn run_from<E: Send>(
    plan: &Plan,
    threads: usize,
    skip: usize,
    interrupted: &dyn Fn() -> bool,
    mut write: impl FnMut(usize, Record) -> Result<(), E>,
) -> Result<Finished, E> {
    let options = options(plan);
    let shard = plan.shard;
    let total = shard.len(plan.runs);
    let stop = Arc::new(AtomicBool::new(false));
    let pool = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool,
        // no threads to be had: run here, one at a time
        Err(_) => {
            let mut built = Built::default();
            for k in skip..total {
                if interrupted() {
                    return Ok(Finished::Stopped(k));
                }
                let index = shard.index(k);
                let record = run_one(plan, index, &options, &mut built, &stop);
                if interrupted() {
                    return Ok(Finished::Stopped(k));
                }
                write(index, record)?;
            }
            return Ok(Finished::All);
        }
    };
    let next = AtomicUsize::new(skip);
    let written = Mutex::new(skip);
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
                        .send((k, run_one(plan, index, options, &mut built, stop)))
                        .is_err()
                    {
                        break;
                    }
                }
            });
        };
        let workers = scope.spawn(work);
        let mut waiting = BTreeMap::new();
        let mut expected = skip;
        let mut result = Ok(Finished::All);
        let halt = |result: &mut Result<Finished, E>, outcome: Result<Finished, E>| {
            *result = outcome;
            stop.store(true, Ordering::SeqCst);
            advanced.notify_all();
        };
        loop {
            let received = receiver.recv_timeout(POLL);
            let disconnected = matches!(received, Err(RecvTimeoutError::Disconnected));
            if matches!(result, Ok(Finished::All)) {
                if interrupted() {
                    halt(&mut result, Ok(Finished::Stopped(expected)));
                } else if let Ok((k, record)) = received {
                    waiting.insert(k, record);
                    while let Some(record) = waiting.remove(&expected) {
                        if let Err(e) = write(shard.index(expected), record) {
                            halt(&mut result, Err(e));
                            break;
                        }
                        expected += 1;
                    }
                    *written.lock().unwrap_or_else(|e| e.into_inner()) = expected;
                    advanced.notify_all();
                }
            }
            if disconnected {
                break;
            }
        }
        let _ = workers.join();
        result
    })
}
