//! The derivation's budget: a bound on the work the engine may do for one
//! body, so that a description whose expressions grow without limit (nested
//! square roots, high powers of long sums, long products) stops with a
//! sentence instead of exhausting the machine's time and memory.
//!
//! The measure is deterministic, not a clock: every term a polynomial
//! operation makes (a product of two terms, a term of a sum, a term
//! rewritten to the normal form) costs one unit, every node of the programs
//! one unit. The same description uses the same number of units on every
//! machine, so whether it derives does not depend on the machine's speed
//! or load. [`within`] runs a computation under a budget; when it is spent,
//! the computation is abandoned (unwound, without a panic message) and
//! [`within`] returns [`Exceeded`], with the place in the description that
//! was being worked on ([`at`]).
//!
//! ```
//! use tt_symbolic::budget;
//! let p = &tt_symbolic::Poly::param("a") + &tt_symbolic::Poly::param("b");
//! // (a + b)^20 makes a few hundred terms: well inside a budget of 10^5 ...
//! let (q, used) = budget::within(100_000, || p.pow(20)).unwrap();
//! assert_eq!(q.len(), 21);
//! assert!(used > 100 && used < 10_000, "{used}");
//! // ... but not inside one of 50 units
//! assert_eq!(budget::within(50, || p.pow(20)).unwrap_err().budget, 50);
//! ```

use crate::error::Loc;
use std::cell::Cell;

/// The budget of a derivation unless the description says otherwise
/// (`budget = N`): 10^8 units, one to two seconds of work. The built-in
/// bodies use at most a few million (docs/engine.md gives each body's use).
pub const DEFAULT: u64 = 100_000_000;

thread_local! {
    /// Units left before the running computation is abandoned; `u64::MAX`
    /// when no budget is running.
    static LEFT: Cell<u64> = const { Cell::new(u64::MAX) };
    /// Units spent since the budget started.
    static SPENT: Cell<u64> = const { Cell::new(0) };
    /// The place in the description being worked on, and what it is.
    static PLACE: Cell<Option<(Loc, &'static str)>> = const { Cell::new(None) };
}

/// The budget ran out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Exceeded {
    /// The budget, in units.
    pub budget: u64,
    /// The place in the description that was being worked on when it ran
    /// out, and what the engine was doing there (`None` if no place was set).
    pub place: Option<(Loc, &'static str)>,
}

/// The payload of the unwinding that abandons a computation.
struct Spent;

/// Spends `units`; abandons the running computation (see [`within`]) when
/// its budget is exhausted. Free when no budget runs.
#[inline]
pub fn spend(units: usize) {
    let units = units as u64;
    let left = LEFT.get();
    if left == u64::MAX {
        return;
    }
    SPENT.set(SPENT.get().saturating_add(units));
    if units > left {
        LEFT.set(0);
        // resume_unwind, not panic!: no panic hook runs, nothing is printed
        std::panic::resume_unwind(Box::new(Spent));
    }
    LEFT.set(left - units);
}

/// Marks `loc` as the place being worked on, `doing` what the engine does
/// there (a phrase: "expanding this expression"); returns the place it
/// replaces, for [`restore`].
pub fn at(loc: Loc, doing: &'static str) -> Option<(Loc, &'static str)> {
    PLACE.replace(Some((loc, doing)))
}

/// Puts back the place [`at`] replaced.
pub fn restore(place: Option<(Loc, &'static str)>) {
    PLACE.set(place);
}

/// Runs `f` with a budget of `budget` units: its value and the units it
/// spent, or [`Exceeded`] if it needed more. Budgets nest: an inner one
/// spends the outer one's units too, and may not exceed what is left.
pub fn within<T>(budget: u64, f: impl FnOnce() -> T) -> Result<(T, u64), Exceeded> {
    let outer_left = LEFT.get();
    let outer_spent = SPENT.get();
    let outer_place = PLACE.get();
    let limit = budget.min(outer_left.saturating_sub(1));
    LEFT.set(limit);
    SPENT.set(0);
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(f));
    let spent = SPENT.get();
    let place = PLACE.get();
    LEFT.set(if outer_left == u64::MAX {
        u64::MAX
    } else {
        outer_left.saturating_sub(spent)
    });
    SPENT.set(outer_spent.saturating_add(spent));
    PLACE.set(outer_place);
    match result {
        Ok(value) => Ok((value, spent)),
        Err(payload) if payload.is::<Spent>() => {
            if outer_left != u64::MAX && limit < budget {
                // the outer budget ran out: abandon its computation too
                std::panic::resume_unwind(payload);
            }
            Err(Exceeded { budget, place })
        }
        Err(payload) => std::panic::resume_unwind(payload),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Poly;

    fn grow() -> Poly {
        let p = &(&Poly::param("a") + &Poly::param("b")) + &Poly::param("c");
        p.pow(30)
    }

    #[test]
    fn the_same_work_costs_the_same_units_every_time() {
        let (_, first) = within(u64::MAX - 1, grow).unwrap();
        let (_, again) = within(u64::MAX - 1, grow).unwrap();
        assert_eq!(first, again);
        // (a + b + c)^30 has 496 terms; making it costs more than that
        assert!(first > 496, "{first}");
        // exactly enough passes, one unit less does not
        assert!(within(first, grow).is_ok());
        assert_eq!(within(first - 1, grow).unwrap_err().budget, first - 1);
    }

    #[test]
    fn an_exhausted_budget_names_the_place_and_leaves_no_budget_running() {
        let err = within(1000, || {
            let before = at(7, "expanding this expression");
            let p = grow();
            restore(before);
            p
        })
        .unwrap_err();
        assert_eq!(err.place, Some((7, "expanding this expression")));
        // outside a budget nothing is counted and nothing is abandoned
        assert_eq!(LEFT.get(), u64::MAX);
        assert_eq!(PLACE.get(), None);
        assert_eq!(grow().len(), 496);
    }

    #[test]
    fn an_inner_budget_spends_the_outer_ones_units() {
        let (_, alone) = within(u64::MAX - 1, grow).unwrap();
        let (inner, outer) =
            within(u64::MAX - 1, || within(u64::MAX - 1, grow).unwrap().1).unwrap();
        assert_eq!(inner, alone);
        assert_eq!(outer, alone);
        // an outer budget too small for the inner work stops the outer computation
        let stopped = within(alone / 2, || within(u64::MAX - 1, grow).is_ok());
        assert_eq!(stopped.unwrap_err().budget, alone / 2);
    }
}
