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
        let model = description.check()?;
        let mut derivation = Derivation::new(model).map_err(|e| vec![e])?;
        let quantities = derivation.quantities(&description)?;
        let vector = VectorForm::new(&derivation.model).map_err(|e| vec![e])?;
        Ok(DerivedBody {
            description,
            derivation,
            quantities,
            vector,
        })
    }
}
