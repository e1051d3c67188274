//! `tt sweep`'s run ([`sweep_command`]): the plan checked, the runs made on
//! every core and written as one CSV row each in index order, the phase
//! diagram drawn; and what `tt sweep merge` ([`crate::sweep::merge`]) shares
//! with it: the files, the plot, the summary's counts.

use std::cell::Cell;
use std::io::{self, Write};
use std::path::Path;
use std::time::Instant;

use crate::Error;
use crate::atomic_file::AtomicFile;
use crate::figures::plot::backend::{ImageFormat, image_format, render};
use crate::figures::plot::phase_map::PhaseMap;
use crate::paths::{check_outputs, same_file};
use crate::requests::{BodyRef, SweepRequest};
use crate::simulate::progress::Progress;
use crate::simulate::signals::Signal;
use crate::sweep::body::SweepBody;
use crate::sweep::classify::{Class, slot};
use crate::sweep::keys::Key;
use crate::sweep::plan::{self, Plan};
use crate::sweep::{csv, point, resume, runner, shard};

/// A file opened for writing, or an I/O error naming its flag.
pub(crate) fn create(flag: &str, path: &Path) -> Result<AtomicFile, Error> {
    AtomicFile::create(path)
        .map_err(|e| Error::Io(format!("{flag} {}: cannot be written: {e}", path.display())))
}

/// The plot's format, checked before anything runs: the sweep must be a
/// grid of two axes.
pub(crate) fn plot_format(plan: &Plan, path: &Path) -> Result<ImageFormat, Error> {
    let format = image_format("--plot", path).map_err(Error::Usage)?;
    if plan.two_axes().is_none() {
        return Err(Error::Usage(format!(
            "--plot {}: the phase diagram needs a sweep over exactly two axes of --grid or --list ({} here)",
            path.display(),
            match &plan.design {
                plan::Design::Lhs(_) => "a Latin hypercube".to_string(),
                plan::Design::Product(axes) => format!("{} axes", axes.len()),
            }
        )));
    }
    Ok(format)
}

/// Draws the phase diagram of `plan` with `classes` (by run index) into `file`.
pub(crate) fn write_plot(
    plan: &Plan,
    classes: &[Option<Class>],
    marked: &[bool],
    format: ImageFormat,
    mut file: AtomicFile,
) -> Result<(), Error> {
    let path = file.path().to_path_buf();
    let map = PhaseMap::new(plan, classes, marked).map_err(Error::Usage)?;
    let bytes = render(&map, format).map_err(Error::Usage)?;
    file.write_all(&bytes)
        .and_then(|()| file.commit())
        .map_err(|e| Error::Io(format!("--plot {}: cannot be written: {e}", path.display())))
}

/// How the swept `gamma` sets the moments of inertia, for the summary.
fn gamma_note(plan: &Plan) -> Option<String> {
    if !plan.keys.contains(&Key::Gamma) {
        return None;
    }
    let point = point::point(plan, 0).ok()?;
    let i3 = point.parameters.iter().find(|(n, _)| *n == "I3")?.1;
    // to 12 significant digits: 2/5 m R^2 reads 3.2e-6, not 3.2000000000000003e-6
    let text = format!("{i3:.11e}");
    let (mantissa, exponent) = text.split_once('e').unwrap_or((&text, "0"));
    let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
    Some(format!(
        "gamma = I1/I3 is swept at I3 = {mantissa}e{exponent} kg m^2 (held), I1 = gamma I3\n"
    ))
}

/// A count of each class, as the summary prints it.
pub(crate) fn class_counts(counts: &[usize; 5]) -> String {
    Class::ALL
        .iter()
        .zip(counts)
        .map(|(c, n)| format!("{} {n}", c.name()))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The CSV path of `flag`, checked before anything runs: a sweep writes
/// CSV only (its phase diagram goes to `--plot`).
pub(crate) fn csv_output(flag: &str, path: &Path) -> Result<(), Error> {
    let extension = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if extension.as_deref() == Some("csv") {
        return Ok(());
    }
    Err(Error::Usage(format!(
        "{flag} {}: a sweep writes its rows as CSV: give a path ending in .csv (the phase \
         diagram goes to --plot, .svg or .png)",
        path.display()
    )))
}

/// What a sweep did: its summary (stdout), and, if a signal stopped it or
/// arrived while it wrote its files, the signal and what became of the
/// sweep (stderr).
#[derive(Debug, Clone)]
pub struct Swept {
    /// The summary.
    pub summary: String,
    /// The signal, and the sentence saying what was written and how to go on.
    pub stopped: Option<(Signal, String)>,
    /// With `--check`: how many runs made here changed class at the tighter
    /// tolerance.
    pub changed_at_check: usize,
}

impl Swept {
    /// The exit status: 0; 4 if a run changed class under `--check`; 130 /
    /// 143 after SIGINT / SIGTERM.
    pub fn exit_code(&self) -> u8 {
        match &self.stopped {
            Some((signal, _)) => signal.exit_code(),
            None if self.changed_at_check > 0 => crate::simulate::EXIT_UNTRUSTED,
            None => 0,
        }
    }
}

/// `tt sweep`: runs this part of the sweep, writes its CSV (and plot); the summary.
pub fn sweep_command(args: &SweepRequest) -> Result<String, Error> {
    sweep_interruptible(args, &|| None).map(|swept| swept.summary)
}

/// [`sweep_command`], stopped once `interrupted()` gives a signal: the rows
/// of the runs finished by then are written (a part that `--resume`
/// completes), no phase diagram.
pub fn sweep_interruptible(
    args: &SweepRequest,
    interrupted: &dyn Fn() -> Option<Signal>,
) -> Result<Swept, Error> {
    csv_output("--output", &args.output)?;
    let mut outputs: Vec<(&str, &Path)> = vec![("--output", &args.output)];
    outputs.extend(args.plot.iter().map(|p| ("--plot", p.as_path())));
    let mut inputs: Vec<(&str, &Path)> = Vec::new();
    if let BodyRef::File(path) = &args.body {
        inputs.push(("--body-file", path));
    }
    // --resume may be the output: it is read before the new file replaces it
    inputs.extend(
        args.resume
            .iter()
            .filter(|p| !same_file(p, &args.output))
            .map(|p| ("--resume", p.as_path())),
    );
    check_outputs(&outputs, &inputs)?;
    let body = SweepBody::load(args)?;
    let plan = Plan::new(args, body).map_err(Error::Usage)?;
    runner::check(&plan).map_err(Error::Usage)?;
    let plot = args
        .plot
        .as_deref()
        .map(|path| plot_format(&plan, path))
        .transpose()?;
    let total = plan.shard.len(plan.runs);
    let (threads, threads_note) = runner::thread_count(args.threads, total);
    let mut file = create("--output", &args.output)?;
    let plot_file = match (&args.plot, plot) {
        (Some(path), Some(format)) => Some((format, create("--plot", path)?)),
        _ => None,
    };
    let failed = |e: io::Error| {
        Error::Io(format!(
            "--output {}: cannot be written: {e}",
            args.output.display()
        ))
    };
    let mut classes: Vec<Option<Class>> = if plot_file.is_some() {
        vec![None; plan.runs]
    } else {
        Vec::new()
    };
    let mut marked: Vec<bool> = vec![false; classes.len()];
    let mut counts = [0usize; 5];
    // with --check: the runs whose class changes at the tighter tolerance
    let mut changed = 0usize;
    let mut resumed_changed = 0usize;
    let start = Instant::now();
    let signal: Cell<Option<Signal>> = Cell::new(None);
    let (finished, resumed) = {
        let out = file.writer();
        csv::write_text(out, &csv::definition_line(&plan, plan.shard)).map_err(failed)?;
        csv::write_text(out, &csv::header_line(&plan)).map_err(failed)?;
        let resumed = match &args.resume {
            Some(path) => resume::copy(&plan, path, &mut |index, line, class| {
                counts[slot(class)] += 1;
                if let Some(c) = classes.get_mut(index) {
                    *c = Some(class);
                }
                if csv::class_at_check(line, &plan).is_some_and(|c| c != class) {
                    resumed_changed += 1;
                    if let Some(m) = marked.get_mut(index) {
                        *m = true;
                    }
                }
                csv::write_text(out, line).map_err(failed)
            })?,
            None => 0,
        };
        let mut progress = Progress::new(total - resumed);
        let poll = || {
            if signal.get().is_none() {
                signal.set(interrupted());
            }
            signal.get().is_some()
        };
        let finished = runner::run_from(&plan, threads, resumed, &poll, |index, record| {
            counts[slot(record.class)] += 1;
            if let Some(c) = classes.get_mut(index) {
                *c = Some(record.class);
            }
            progress.update();
            // each row out at once: a sweep's runs take milliseconds, and a
            // look at the file (or a signal) finds every row finished
            if record.class_at_check.is_some_and(|c| c != record.class) {
                changed += 1;
                if let Some(m) = marked.get_mut(index) {
                    *m = true;
                }
            }
            let row = csv::row(index, &plan.values(index), &record, plan.args.check);
            csv::write_text(out, &row).and_then(|()| out.flush())
        })
        .map_err(failed)?;
        progress.finish();
        out.flush().map_err(failed)?;
        (finished, resumed)
    };
    let done = match finished {
        runner::Finished::All => total,
        runner::Finished::Stopped(k) => k,
    };
    file.commit().map_err(failed)?;
    let seconds = start.elapsed().as_secs_f64();
    let complete = finished == runner::Finished::All;
    if complete && let Some((format, file)) = plot_file {
        write_plot(&plan, &classes, &marked, format, file)?;
    }
    let ran = done - resumed;
    let mut summary = format!(
        "tt sweep: {} of {} runs ({}) on {threads} threads in {seconds:.3} s ({:.1} runs/s): {}\n",
        done,
        plan.runs,
        if plan.shard == shard::Shard::WHOLE {
            "the whole sweep".to_string()
        } else {
            format!("part {}", plan.shard)
        },
        ran as f64 / seconds.max(1e-9),
        class_counts(&counts)
    );
    if let Some(note) = threads_note {
        summary.push_str(&note);
        summary.push('\n');
    }
    if resumed > 0 {
        summary.push_str(&format!(
            "{resumed} runs taken from --resume {}, {ran} run now\n",
            args.resume.as_deref().unwrap_or(Path::new("")).display()
        ));
    }
    if plan.args.check {
        let reference = tt_model::simulate::CHECK_FACTOR;
        let resumed_note = if resumed > 0 {
            format!(" and {resumed_changed} of the {resumed} taken from --resume")
        } else {
            String::new()
        };
        summary.push_str(&format!(
            "--check: {changed} of the {ran} runs made here{resumed_note} change class at rtol {:e} \
             (the column {}){}\n",
            plan.args.integration.rtol / reference,
            csv::CHECK_COLUMN,
            if changed + resumed_changed > 0 {
                ": their class depends on the tolerance; try a smaller --rtol"
            } else {
                ""
            }
        ));
    }
    summary.push_str(&gamma_note(&plan).unwrap_or_default());
    summary.push_str(&format!("wrote {}\n", args.output.display()));
    if complete && let Some(path) = &args.plot {
        summary.push_str(&format!("wrote {}\n", path.display()));
    }
    let signal = signal.get().or_else(interrupted);
    let stopped = signal.map(|signal| {
        let message = if complete {
            format!(
                "{} arrived after the last run, while the files were written: they are complete",
                signal.name()
            )
        } else {
            format!(
                "interrupted by {}: {done} of the {total} runs of this part are finished and \
                 written to {out}{plot} (a part that --resume completes: tt sweep merge refuses \
                 it until then); to run the other {rest}: tt sweep {definition} --resume {out} \
                 --output {out}",
                signal.name(),
                out = args.output.display(),
                plot = if args.plot.is_some() {
                    ", no phase diagram"
                } else {
                    ""
                },
                rest = total - done,
                definition = csv::definition_line(&plan, plan.shard)
                    .trim_end()
                    .trim_start_matches(csv::MARK),
            )
        };
        (signal, message)
    });
    Ok(Swept {
        summary,
        stopped,
        changed_at_check: changed + resumed_changed,
    })
}
