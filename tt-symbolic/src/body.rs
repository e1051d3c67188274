//! The whole derivation of a body from its description, in the order every
//! reader of descriptions runs it (the macro at compile time, a body file at
//! run time): check the description, derive and solve the Newton-Euler
//! equations, interpret and prove the declared quantities, derive the vector
//! form. One code path, so a body file is refused exactly where the macro
//! refuses the same `#[body(...)]`.

use crate::error::Error;
use crate::mechanics::{Derivation, DerivedQuantity};
use crate::{Description, VectorForm};

/// A description with everything derived from it.
#[derive(Debug, Clone)]
pub struct DerivedBody {
    /// The description.
    pub description: Description,
    /// The equations of motion, solved.
    pub derivation: Derivation,
    /// The declared quantities, those claimed conserved proven so.
    pub quantities: Vec<DerivedQuantity>,
    /// The vector form, for bodies that have one.
    pub vector: Option<VectorForm>,
}

impl DerivedBody {
    /// Derives everything from `description`; the errors of the first stage
    /// that fails, each at its location in the description.
    ///
    /// ```
    /// use tt_symbolic::{Description, DerivedBody};
    /// let d = Description::parse("name = Top; params = m, g, l, I1, I3, mu; contact = -l*e3; \
    ///                             inertia = axisymmetric(I1, I3); friction = viscous(mu)").unwrap();
    /// let body = DerivedBody::derive(d).unwrap();
    /// assert!(body.vector.is_some() && body.derivation.jellett.is_some());
    /// ```
    pub fn derive(description: Description) -> Result<DerivedBody, Vec<Error>> {
        DerivedBody::derive_within(description, crate::budget::DEFAULT).map(|(body, _)| body)
    }

    /// Derives everything from `description` within a budget of `budget`
    /// units of work ([`crate::budget`]): the body and the units it used, or
    /// the errors of the first stage that fails; a derivation that needs more
    /// stops with one error, at the expression that grew.
    ///
    /// ```
    /// use tt_symbolic::{Description, DerivedBody};
    /// let text = "name = Top; params = m, g, R, alpha, I1, I3, mu; \
    ///             contact = R*(alpha*e3 - ez); \
    ///             inertia = axisymmetric(I1, I3); friction = viscous(mu)";
    /// let (_, used) = DerivedBody::derive_within(Description::parse(text).unwrap(), 10_000_000).unwrap();
    /// let errors = DerivedBody::derive_within(Description::parse(text).unwrap(), used / 2).unwrap_err();
    /// assert!(errors[0].message.contains("budget"), "{}", errors[0]);
    /// ```
    pub fn derive_within(
        description: Description,
        budget: u64,
    ) -> Result<(DerivedBody, u64), Vec<Error>> {
        let geometry = description
            .contact
            .as_ref()
            .or(description.shape.as_ref())
            .map(|e| e.loc);
        let outcome = crate::budget::within(budget, || {
            let place = |doing| {
                if let Some(loc) = geometry {
                    crate::budget::at(loc, doing);
                }
            };
            place("checking the body described by");
            let model = description.check()?;
            place("deriving the equations of motion from");
            let mut derivation = Derivation::new(model).map_err(|e| vec![e])?;
            let quantities = derivation.quantities(&description)?;
            place("deriving the vector form from");
            let vector = VectorForm::new(&derivation.model).map_err(|e| vec![e])?;
            Ok::<_, Vec<Error>>((derivation, quantities, vector))
        });
        match outcome {
            Ok((result, used)) => {
                let (derivation, quantities, vector) = result?;
                Ok((
                    DerivedBody {
                        description,
                        derivation,
                        quantities,
                        vector,
                    },
                    used,
                ))
            }
            Err(exceeded) => Err(vec![over_budget(exceeded)]),
        }
    }
}

/// The error of a derivation that needed more than its budget.
fn over_budget(exceeded: crate::budget::Exceeded) -> Error {
    let budget = exceeded.budget;
    let (loc, doing) = match exceeded.place {
        Some((loc, doing)) => (Some(loc), doing),
        None => (None, "deriving"),
    };
    let message = format!(
        "the derivation outgrew its budget of {budget} units of work while {doing} this expression: \
         the polynomials it expands to grow too large (powers of sums, long products and nested \
         square roots multiply their terms); write it in fewer terms, or raise the budget with \
         `budget = {}` in the description (docs/engine.md)",
        budget.saturating_mul(10)
    );
    Error { loc, message }
}
