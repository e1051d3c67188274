//! The right-hand side at many states at once, in structure-of-arrays
//! layout: [`PreparedBody::rhs_batch`](crate::PreparedBody::rhs_batch).
//!
//! `states` holds `DIM` columns of `n` values each, one column per
//! coordinate: `states[i * n + k]` is coordinate `i` of state `k`; `rates`
//! is laid out the same way. With a column per coordinate, consecutive
//! states are consecutive in memory, and the compiler can evaluate several
//! states per instruction: the generated bodies' `rhs_batch` is a loop over
//! the states with their rates inlined into it.

use std::fmt;

/// Why a batch cannot be evaluated: the lengths of its slices.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BatchError {
    /// `states` is not a whole number of columns.
    NotColumns {
        /// The length of `states`.
        len: usize,
        /// The number of coordinates, the number of columns.
        dim: usize,
    },
    /// `rates` is not as long as `states`.
    RatesLength {
        /// The length of `states`.
        states: usize,
        /// The length of `rates`.
        rates: usize,
    },
}

impl fmt::Display for BatchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BatchError::NotColumns { len, dim } => write!(
                f,
                "{len} values are not {dim} columns of equal length (one per coordinate)"
            ),
            BatchError::RatesLength { states, rates } => write!(
                f,
                "the rates have {rates} values for {states} values of states"
            ),
        }
    }
}

impl std::error::Error for BatchError {}

/// The number of states in a batch of `dim` columns, checking the lengths.
pub fn batch_len(dim: usize, states: usize, rates: usize) -> Result<usize, BatchError> {
    if dim == 0 || !states.is_multiple_of(dim) {
        return Err(BatchError::NotColumns { len: states, dim });
    }
    if rates != states {
        return Err(BatchError::RatesLength { states, rates });
    }
    Ok(states / dim)
}

/// Calls `rhs` at each state of a batch of `D` columns, writing its rates
/// into the columns of `rates`; the number of states. Generated bodies
/// implement [`PreparedBody::rhs_batch`](crate::PreparedBody::rhs_batch) with it, `rhs` being their rates
/// inlined: a loop the compiler can vectorise.
///
/// ```
/// use tt_model::batch::columns;
/// // d/dt (x, v) = (v, -x) at two states (1, 0) and (0, 2)
/// let states = [1.0, 0.0, /* v: */ 0.0, 2.0];
/// let mut rates = [0.0; 4];
/// let n = columns::<2>(&states, &mut rates, |y, d| *d = [y[1], -y[0]])?;
/// assert_eq!(n, 2);
/// assert_eq!(rates, [0.0, 2.0, /* v_dot: */ -1.0, 0.0]);
/// # Ok::<(), tt_model::batch::BatchError>(())
/// ```
#[inline(always)]
pub fn columns<const D: usize>(
    states: &[f64],
    rates: &mut [f64],
    mut rhs: impl FnMut(&[f64; D], &mut [f64; D]),
) -> Result<usize, BatchError> {
    let n = batch_len(D, states.len(), rates.len())?;
    let (states, rates) = (&states[..D * n], &mut rates[..D * n]);
    for k in 0..n {
        let y: [f64; D] = std::array::from_fn(|i| states[i * n + k]);
        let mut dydt = [0.0; D];
        rhs(&y, &mut dydt);
        for (i, d) in dydt.into_iter().enumerate() {
            rates[i * n + k] = d;
        }
    }
    Ok(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_are_checked() {
        assert_eq!(batch_len(8, 24, 24), Ok(3));
        assert_eq!(batch_len(8, 0, 0), Ok(0));
        assert_eq!(
            batch_len(8, 20, 20),
            Err(BatchError::NotColumns { len: 20, dim: 8 })
        );
        assert_eq!(
            batch_len(8, 16, 24),
            Err(BatchError::RatesLength {
                states: 16,
                rates: 24
            })
        );
        assert!(batch_len(0, 0, 0).is_err());
        let mut rates = [0.0; 3];
        assert!(columns::<2>(&[0.0; 4], &mut rates, |_, _| {}).is_err());
    }
}
