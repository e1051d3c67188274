//! `tt sweep merge`: joins the parts of a sharded sweep. Each part's first
//! line holds the sweep's definition and its shard; the parts must share the
//! definition and the header, be the parts 1 to N of N each exactly once, and
//! hold every row of their part in order. The rows are read in turn from the
//! parts (run `k` is in part `k mod N + 1`), so the merge streams: its memory
//! does not grow with the number of runs (except one byte a run for --plot).

use std::io::{self, Write};
use std::path::{Path, PathBuf};

use crate::Error;
use crate::paths::check_outputs;
use crate::requests::{BodyRef, MergeRequest, SweepRequest};
use crate::sweep::body::SweepBody;
use crate::sweep::classify::Class;
use crate::sweep::classify::slot;
use crate::sweep::command::{Swept, class_counts, create, csv_output, plot_format, write_plot};
use crate::sweep::csv::{self, MARK, check_row};
use crate::sweep::plan::{Plan, definition};
use crate::sweep::rows::Lines;
use crate::sweep::shard::Shard;

/// Reads a sweep's definition line (the words after `# tt sweep `) back
/// into its request, or says why it does not parse: the command line's
/// parser, which the caller has (this crate has none).
pub type DefinitionParser<'a> = &'a dyn Fn(&str) -> Result<SweepRequest, String>;

/// A part being read.
struct Part {
    path: PathBuf,
    shard: Shard,
    lines: Lines,
}

/// A part that is not a sweep's, and why.
fn not_a_part(path: &Path, why: &str) -> Error {
    Error::Usage(format!("{}: not a part of a sweep ({why})", path.display()))
}

/// Opens a part and reads its definition (the arguments of the whole
/// sweep) and header.
fn open_part(
    path: &Path,
    parse: DefinitionParser<'_>,
) -> Result<(SweepRequest, String, Part), Error> {
    let mut lines = Lines::open(path)?;
    let not_a_part = |why: &str| not_a_part(path, why);
    let first = lines.next_line()?.ok_or_else(|| not_a_part("empty"))?;
    let definition = first
        .strip_prefix(MARK)
        .ok_or_else(|| not_a_part("its first line is not `# tt sweep ...`"))?;
    let parsed = parse(definition)
        .map_err(|e| not_a_part(&format!("its definition does not parse: {e}")))?;
    let shard = parsed.shard.unwrap_or(Shard::WHOLE);
    let mut whole = parsed;
    whole.shard = None;
    let header = lines.next_line()?.ok_or_else(|| not_a_part("no header"))?;
    Ok((
        whole,
        header,
        Part {
            path: path.to_path_buf(),
            shard,
            lines,
        },
    ))
}

/// The plan of the sweep of which the part at `path` is one: its body (a
/// body file read again, and checked against the hash in the definition).
fn plan_of(path: &Path, args: &SweepRequest) -> Result<Plan, Error> {
    let body = SweepBody::load(args).map_err(|e| match e {
        Error::BodyFile(diagnostic) => Error::BodyFile(format!(
            "tt sweep merge: {} is a part of a sweep of a body file, read again to merge:\n{diagnostic}",
            path.display()
        )),
        Error::Usage(m) => Error::Usage(format!("{}: {m}", path.display())),
        other => other,
    })?;
    Plan::new(args, body).map_err(|e| not_a_part(path, &e))
}

/// `tt sweep merge`: checks and joins the parts, their definition lines read
/// by `parse`; the summary (and, for a `--check` sweep, how many runs change
/// class).
pub fn merge_command(args: &MergeRequest, parse: DefinitionParser<'_>) -> Result<Swept, Error> {
    if let Some(path) = &args.output {
        csv_output("--output", path)?;
    }
    let outputs: Vec<(&str, &Path)> = [("--output", &args.output), ("--plot", &args.plot)]
        .into_iter()
        .filter_map(|(flag, path)| Some((flag, path.as_deref()?)))
        .collect();
    let parts_given: Vec<(&str, &Path)> =
        args.parts.iter().map(|p| ("part", p.as_path())).collect();
    check_outputs(&outputs, &parts_given)?;
    let mut plan: Option<(Plan, String)> = None;
    let mut parts: Vec<Option<Part>> = Vec::new();
    let mut count = None;
    for path in &args.parts {
        let (this, header, part) = open_part(path, parse)?;
        match &plan {
            None => plan = Some((plan_of(path, &this)?, header)),
            Some((first, first_header)) => {
                let this = definition(&this);
                if this != first.definition() || header != *first_header {
                    return Err(Error::Usage(format!(
                        "{} is a part of another sweep than {}: their definitions differ\n  {}\n  {}",
                        path.display(),
                        args.parts[0].display(),
                        first.definition(),
                        this
                    )));
                }
            }
        }
        let n = *count.get_or_insert(part.shard.count);
        if part.shard.count != n {
            return Err(Error::Usage(format!(
                "{} is part {} but {} is part {}/{n}: the parts are of different shardings",
                path.display(),
                part.shard,
                args.parts[0].display(),
                parts.iter().flatten().next().map_or(1, |p| p.shard.part)
            )));
        }
        if parts.is_empty() {
            parts.resize_with(n, || None);
        }
        let slot = part.shard.part - 1;
        if let Some(earlier) = &parts[slot] {
            return Err(Error::Usage(format!(
                "part {} is given twice: {} and {}",
                part.shard,
                earlier.path.display(),
                path.display()
            )));
        }
        parts[slot] = Some(part);
    }
    let Some((plan, header)) = plan else {
        return Err(Error::Usage("no parts given".into()));
    };
    if let BodyRef::File(body) = &plan.args.body {
        check_outputs(&outputs, &[("body file of the sweep", body.as_path())])?;
    }
    let n = parts.len();
    let missing: Vec<String> = (0..n)
        .filter(|i| parts[*i].is_none())
        .map(|i| format!("{}/{n}", i + 1))
        .collect();
    if !missing.is_empty() {
        return Err(Error::Usage(format!(
            "parts missing: {} (of {n})",
            missing.join(", ")
        )));
    }
    let mut parts: Vec<Part> = parts.into_iter().flatten().collect();
    let plot = args
        .plot
        .as_deref()
        .map(|path| plot_format(&plan, path))
        .transpose()?;
    let mut output = args
        .output
        .as_deref()
        .map(|path| create("--output", path))
        .transpose()?;
    let plot_file = match (&args.plot, plot) {
        (Some(path), Some(format)) => Some((format, create("--plot", path)?)),
        _ => None,
    };
    let failed = |e: io::Error| {
        Error::Io(format!(
            "--output {}: cannot be written: {e}",
            args.output.as_deref().unwrap_or(Path::new("")).display()
        ))
    };
    let mut classes: Vec<Option<Class>> = if plot_file.is_some() {
        vec![None; plan.runs]
    } else {
        Vec::new()
    };
    let mut counts = [0usize; 5];
    let mut marked: Vec<bool> = vec![false; classes.len()];
    let mut changed = 0usize;
    {
        let mut out = output.as_mut().map(|f| f.writer());
        if let Some(out) = &mut out {
            csv::write_text(out, &csv::definition_line(&plan, Shard::WHOLE)).map_err(failed)?;
            csv::write_text(out, &(header.clone() + "\n")).map_err(failed)?;
        }
        for index in 0..plan.runs {
            let part = &mut parts[index % n];
            let row_line = part.lines.number + 1;
            let short = || {
                Error::Usage(format!(
                    "{}:{} (part {}) is incomplete: it has no row for run {index} (a sweep \
                     stopped before its end: `tt sweep ... --resume {}` runs the rest)",
                    part.path.display(),
                    row_line,
                    part.shard,
                    part.path.display()
                ))
            };
            let next = part.lines.next_line()?;
            let line = next.ok_or_else(short)?;
            let class = check_row(&line, &plan, index).map_err(|why| {
                Error::Usage(format!(
                    "{}:{} (part {}): the row of run {index}: {why}",
                    part.path.display(),
                    part.lines.number,
                    part.shard
                ))
            })?;
            counts[slot(class)] += 1;
            if let Some(c) = classes.get_mut(index) {
                *c = Some(class);
            }
            if csv::class_at_check(&line, &plan).is_some_and(|c| c != class) {
                changed += 1;
                if let Some(m) = marked.get_mut(index) {
                    *m = true;
                }
            }
            if let Some(out) = &mut out {
                csv::write_text(out, &(line + "\n")).map_err(failed)?;
            }
        }
        for part in &mut parts {
            if let Some(line) = part.lines.next_line()? {
                return Err(Error::Usage(format!(
                    "{}:{} (part {}) has rows beyond its runs: {line:?}",
                    part.path.display(),
                    part.lines.number,
                    part.shard
                )));
            }
        }
        if let Some(out) = &mut out {
            out.flush().map_err(failed)?;
        }
    }
    if let Some(file) = output {
        file.commit().map_err(failed)?;
    }
    if let Some((format, file)) = plot_file {
        write_plot(&plan, &classes, &marked, format, file)?;
    }
    let mut summary = format!(
        "tt sweep merge: {n} parts, {} runs: {}\n",
        plan.runs,
        class_counts(&counts)
    );
    if plan.args.check {
        summary.push_str(&format!(
            "--check: {changed} of the {} runs change class at rtol {:e} (the column {}){}\n",
            plan.runs,
            plan.args.integration.rtol / tt_model::simulate::CHECK_FACTOR,
            csv::CHECK_COLUMN,
            if changed > 0 {
                ": their class depends on the tolerance; try a smaller --rtol"
            } else {
                ""
            }
        ));
    }
    for path in args.output.iter().chain(&args.plot) {
        summary.push_str(&format!("wrote {}\n", path.display()));
    }
    Ok(Swept {
        summary,
        stopped: None,
        changed_at_check: changed,
    })
}
