//! `tt sweep`'s run ([`sweep_command`]): the plan checked, the runs made on
//! every core and written as one CSV row each in index order, the phase
//! diagram drawn; and what `tt sweep merge` ([`crate::sweep::merge`]) shares
//! with it: the files, the plot, the summary's counts.

use std::io::{self, Write};
use std::path::Path;
use std::time::Instant;

use crate::Error;
use crate::atomic_file::AtomicFile;
use crate::figures::plot::backend::{ImageFormat, image_format, render};
use crate::figures::plot::phase_map::PhaseMap;
use crate::requests::SweepRequest;
use crate::simulate::progress::Progress;
use crate::sweep::body::SweepBody;
use crate::sweep::classify::{Class, slot};
use crate::sweep::keys::Key;
use crate::sweep::plan::{self, Plan};
use crate::sweep::{csv, point, runner, shard};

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
    format: ImageFormat,
    mut file: AtomicFile,
) -> Result<(), Error> {
    let path = file.path().to_path_buf();
    let map = PhaseMap::new(plan, classes).map_err(Error::Usage)?;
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

/// `tt sweep`: runs this part of the sweep, writes its CSV (and plot); the summary.
pub fn sweep_command(args: &SweepRequest) -> Result<String, Error> {
    let body = SweepBody::load(args)?;
    let plan = Plan::new(args, body).map_err(Error::Usage)?;
    runner::check(&plan).map_err(Error::Usage)?;
    let plot = args
        .plot
        .as_deref()
        .map(|path| plot_format(&plan, path))
        .transpose()?;
    let threads = args.threads.map_or_else(
        || std::thread::available_parallelism().map_or(1, |n| n.get()),
        usize::from,
    );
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
    let mut counts = [0usize; 5];
    let start = Instant::now();
    let total = plan.shard.len(plan.runs);
    {
        let out = file.writer();
        csv::write_text(out, &csv::definition_line(&plan, plan.shard)).map_err(failed)?;
        csv::write_text(out, &csv::header_line(&plan)).map_err(failed)?;
        let mut progress = Progress::new(total);
        runner::run_all(&plan, threads, |index, record| {
            counts[slot(record.class)] += 1;
            if let Some(c) = classes.get_mut(index) {
                *c = Some(record.class);
            }
            progress.update();
            csv::write_text(out, &csv::row(index, &plan.values(index), &record))
        })
        .map_err(failed)?;
        progress.finish();
        out.flush().map_err(failed)?;
    }
    file.commit().map_err(failed)?;
    let seconds = start.elapsed().as_secs_f64();
    if let Some((format, file)) = plot_file {
        write_plot(&plan, &classes, format, file)?;
    }
    let mut summary = format!(
        "tt sweep: {} of {} runs ({}) on {threads} threads in {seconds:.3} s ({:.1} runs/s): {}\n",
        total,
        plan.runs,
        if plan.shard == shard::Shard::WHOLE {
            "the whole sweep".to_string()
        } else {
            format!("part {}", plan.shard)
        },
        total as f64 / seconds.max(1e-9),
        class_counts(&counts)
    );
    summary.push_str(&gamma_note(&plan).unwrap_or_default());
    summary.push_str(&format!("wrote {}\n", args.output.display()));
    if let Some(path) = &args.plot {
        summary.push_str(&format!("wrote {}\n", path.display()));
    }
    Ok(summary)
}
