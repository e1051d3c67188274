//! A body's outputs at many states at once: the rows of a table of states
//! in, the rows of a table of outputs out (the Python package's `tt.eval`).

use rayon::prelude::*;
use tt_model::ContactBody;

/// The rows a worker evaluates at a time.
const CHUNK_ROWS: usize = 4096;

/// The outputs of `body` at every row of `states` (row-major, a row per
/// state, [`ContactBody::STATE`] in order): row-major, [`ContactBody::OUTPUTS`]
/// in order, rows evaluated in parallel. An error names the first row (from 0)
/// holding a value that is not finite, outside the body's domain, or where an
/// output is not finite (the model is not defined there), with the message of
/// `tt eval`.
///
/// ```
/// use tt_model::{ContactBody, TippeTop};
/// let top = tt_model::analysis::TippeTopAnalysis::paper_top();
/// let state = [0.1, 0.0, 0.0, 155.0, 0.0, 0.0];
/// let table = tt_app::eval::table(&top, &state).unwrap();
/// let mut one = vec![0.0; TippeTop::OUTPUTS.len()];
/// top.outputs(&state, &mut one);
/// assert_eq!(table, one);
/// assert!(tt_app::eval::table(&top, &state[..5]).is_err());
/// // the paper's top with its centre of mass below its tip is outside the domain
/// let gliding = tt_model::GlidingHst { m: 0.1, g: 9.81, l: 0.05, I1: 1e-4, I3: 5e-5, mu: 0.3 };
/// let err = tt_app::eval::table(&gliding, &[0.1, 0.0, 0.0, 10.0, 0.0, 0.0, 2.0, 0.0, 0.0, 10.0, 0.0, 0.0]).unwrap_err();
/// assert!(err.starts_with("row 1: the state is outside the body's domain"), "{err}");
/// ```
pub fn table<B: ContactBody + Sync>(body: &B, states: &[f64]) -> Result<Vec<f64>, String> {
    let width = B::STATE.len();
    let outputs = B::OUTPUTS.len();
    if width == 0 || !states.len().is_multiple_of(width) {
        return Err(format!(
            "a state has {width} coordinates ({}); got {} numbers",
            B::STATE.join(", "),
            states.len()
        ));
    }
    if let Some((i, _)) = states.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(format!(
            "row {}: {} is not finite",
            i / width,
            B::STATE[i % width]
        ));
    }
    if let Some((row, message)) = states
        .par_chunks(width)
        .enumerate()
        .find_map_first(|(row, state)| super::answer::outside_domain(body, state).map(|m| (row, m)))
    {
        return Err(format!("row {row}: {message}"));
    }
    let rows = states.len() / width;
    let mut table = vec![0.0; rows * outputs];
    table
        .par_chunks_mut(CHUNK_ROWS * outputs)
        .zip(states.par_chunks(CHUNK_ROWS * width))
        .for_each(|(out, input)| {
            for (row_out, row_in) in out.chunks_exact_mut(outputs).zip(input.chunks_exact(width)) {
                body.outputs(row_in, row_out);
            }
        });
    if let Some((i, _)) = table.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(format!(
            "row {}: the model is not defined at this state: {} is not finite",
            i / outputs,
            B::OUTPUTS[i % outputs]
        ));
    }
    Ok(table)
}
