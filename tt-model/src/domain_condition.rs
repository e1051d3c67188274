//! [`DomainCondition`]: a condition of validity of a body's description.

/// A condition of validity of a body's description, checked along a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct DomainCondition {
    /// The condition as a physicist reads it (`-a . ez > 0`).
    pub text: &'static str,
    /// What it means when it fails (`the disk lands flat ...`).
    pub failure: &'static str,
    /// Whether a value of exactly 0 is outside the domain.
    pub strict: bool,
}

impl DomainCondition {
    /// Whether `value` is outside the domain.
    ///
    /// ```
    /// use tt_model::DomainCondition;
    /// let c = DomainCondition { text: "x > 0", failure: "x reaches 0", strict: true };
    /// assert!(c.violated(0.0) && c.violated(-1.0) && !c.violated(1e-300));
    /// assert!(c.violated(f64::NAN));
    /// ```
    pub fn violated(&self, value: f64) -> bool {
        !(value > 0.0 || (!self.strict && value == 0.0))
    }
}
