//! Limits and reductions between bodies, stated in a line and proven: the
//! tippe top tends to the gliding heavy symmetric top as `alpha = -l / R,
//! R -> 0`; the planar reduction `phi_dot = omega3 = nu_y = 0` of the tippe
//! top is the eccentric cylinder; a spheroid with `a = R, b = R` is a sphere.
//!
//! [`verify`] derives both bodies from their descriptions at run time with
//! the same engine as the macro, applies the statement to the first, and
//! compares exactly (rational functions in normal form) every solved unknown,
//! the energy, the Jellett integral and every declared quantity both bodies
//! have, giving the order of the error in the small parameter.
//! [`verify_numerically`] is its companion for statements the exact
//! comparison does not cover (a square root whose argument depends on the
//! small parameter, such as a spheroid flattening to a disk) or a check at
//! given parameter values: the error of the outputs at seeded random states
//! along a sequence of the small parameter, with its order fitted.
//!
//! The statement: comma-separated items, each `p = EXPRESSION` (a parameter
//! of the first body, the expression in the second body's parameters and the
//! small parameter), `a = b = ... = EXPRESSION` (several at once),
//! `q = 0` for a state coordinate of the first body that the reduction drops
//! (its rate must then vanish: the reduced set is invariant), and at most one
//! `p -> 0` (the small parameter, a parameter of the first body). Parameters
//! of the first body that the statement does not give are identified by
//! name with the second body's.
//!
//! ```
//! use tt_model::{limit, GlidingHst, TippeTop};
//! let report = limit::verify::<TippeTop, GlidingHst>("alpha = -l / R, R -> 0")?;
//! assert!(report.holds(), "{report}");
//! assert_eq!(report.order(), Some(1)); // the error is O(R)
//! # Ok::<(), tt_model::limit::ReductionError>(())
//! ```

mod numeric;

pub use numeric::{NumericComparison, NumericOptions, NumericReport, verify_numerically};
pub use tt_symbolic::reduction::{Comparison, ReductionError, Report, Statement};

use tt_symbolic::DerivedQuantity;
use tt_symbolic::{Derivation, Description};

use crate::ContactBody;

/// A body derived at run time from its embedded description.
pub(crate) struct Derived {
    derivation: Derivation,
    quantities: Vec<DerivedQuantity>,
}

/// Derives `B` from [`ContactBody::description`].
pub(crate) fn derive<B: ContactBody>() -> Result<Derived, ReductionError> {
    let failed = |errors: Vec<tt_symbolic::Error>| {
        let messages: Vec<String> = errors.into_iter().map(|e| e.message).collect();
        ReductionError::Derivation(messages.join("; "))
    };
    let description = Description::parse(B::description()).map_err(failed)?;
    let model = description.check().map_err(failed)?;
    let mut derivation = Derivation::new(model).map_err(|e| failed(vec![e]))?;
    let quantities = derivation.quantities(&description).map_err(failed)?;
    Ok(Derived {
        derivation,
        quantities,
    })
}

/// The quantities the engine proves conserved for `B`, derived from its
/// description: the Jellett integral where the body has it (named
/// `jellett`), and the declared quantities marked conserved.
///
/// ```
/// use tt_model::{limit, RollingTippeTop, TippeTop};
/// assert_eq!(limit::conserved_quantities::<TippeTop>()?, ["jellett"]);
/// assert!(limit::conserved_quantities::<RollingTippeTop>()?.len() >= 2);
/// # Ok::<(), tt_model::limit::ReductionError>(())
/// ```
pub fn conserved_quantities<B: ContactBody>() -> Result<Vec<String>, ReductionError> {
    let derived = derive::<B>()?;
    let mut names = Vec::new();
    if derived.derivation.jellett.is_some() {
        names.push("jellett".to_string());
    }
    for q in derived.quantities.iter().filter(|q| q.conserved) {
        if !names.contains(&q.name) {
            names.push(q.name.clone());
        }
    }
    Ok(names)
}

/// Proves (or refutes) that `From`, after `statement`, is `To`: derives both
/// bodies, applies the statement, and compares every solved unknown, g_n,
/// the energy, the Jellett integral and the declared quantities they share,
/// exactly. The outputs of `From` that `To` does not have (the rates of the
/// coordinates the statement sets to 0) must vanish.
///
/// A reduction that does not hold is a [`Report`] that says which output
/// fails and by how much; a statement that cannot be checked (an unknown
/// name, a parameter of `From` left without a value, different state
/// coordinates, a diverging term) is a [`ReductionError`].
///
/// ```
/// use tt_model::{limit, EccentricCylinder, TippeTop};
/// // the planar reduction: I3 does not enter with omega3 = 0; I1 is the cylinder's I
/// let planar = limit::verify::<TippeTop, EccentricCylinder>(
///     "phi_dot = omega3 = nu_y = 0, I1 = I, I3 = I",
/// )?;
/// assert!(planar.holds(), "{planar}");
/// assert_eq!(planar.order(), None); // exact, no small parameter
/// // a wrong statement is a report that says so
/// let wrong = limit::verify::<TippeTop, EccentricCylinder>(
///     "phi_dot = omega3 = nu_y = 0, I1 = 2*I, I3 = I",
/// )?;
/// assert!(!wrong.holds());
/// assert!(wrong.failures().any(|c| c.name == "theta_ddot"));
/// # Ok::<(), tt_model::limit::ReductionError>(())
/// ```
pub fn verify<From: ContactBody, To: ContactBody>(
    statement: &str,
) -> Result<Report, ReductionError> {
    let statement = Statement::parse(statement)?;
    let from = derive::<From>()?;
    let to = derive::<To>()?;
    tt_symbolic::reduction::compare(
        &statement,
        (&from.derivation, &from.quantities),
        (&to.derivation, &to.quantities),
    )
}
