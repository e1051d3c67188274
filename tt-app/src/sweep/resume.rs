//! `tt sweep --resume PART.csv`: the rows of a part written before (a sweep
//! interrupted by a signal writes the rows of the runs it finished) are
//! checked against this sweep and copied, so that only the runs after them
//! are made. The part must be of this sweep (its first line, the
//! definition, and its header the same), and each of its rows the row of
//! the next run, complete ([`crate::sweep::csv::check_row`]).

use std::path::Path;

use crate::Error;
use crate::sweep::classify::Class;
use crate::sweep::csv::{check_row, definition_line, header_line};
use crate::sweep::plan::Plan;
use crate::sweep::rows::Lines;

/// Reads the part at `path` and hands each of its rows (the run's index,
/// the line with its end of line, its class) to `copy`; gives how many runs
/// of this part it holds.
pub fn copy(
    plan: &Plan,
    path: &Path,
    copy: &mut dyn FnMut(usize, &str, Class) -> Result<(), Error>,
) -> Result<usize, Error> {
    let mut lines = Lines::open(path)?;
    let refuse = |line: usize, why: String| {
        Error::Usage(format!("--resume {}:{line}: {why}", path.display()))
    };
    let definition = definition_line(plan, plan.shard);
    let first = lines.next_line()?.unwrap_or_default();
    if first != definition.trim_end() {
        return Err(refuse(
            1,
            format!(
                "not a part of this sweep: its definition is\n  {first}\nand this sweep's is\n  {}",
                definition.trim_end()
            ),
        ));
    }
    let header = lines.next_line()?.unwrap_or_default();
    if header != header_line(plan).trim_end() {
        return Err(refuse(
            2,
            format!("the header is not this sweep's: {header:?}"),
        ));
    }
    let total = plan.shard.len(plan.runs);
    let mut k = 0;
    while let Some(line) = lines.next_line()? {
        if k == total {
            return Err(refuse(
                lines.number,
                format!("a row beyond the {total} runs of this part"),
            ));
        }
        let index = plan.shard.index(k);
        let class = check_row(&line, plan, index)
            .map_err(|why| refuse(lines.number, format!("the row of run {index}: {why}")))?;
        copy(index, &(line + "\n"), class)?;
        k += 1;
    }
    Ok(k)
}
