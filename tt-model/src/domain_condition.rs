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

    /// The sentence for a state outside the domain by this condition, in the
    /// words of the description (the same as a run refused at its start).
    ///
    /// ```
    /// use tt_model::DomainCondition;
    /// let c = DomainCondition { text: "x > 0", failure: "x reaches 0", strict: true };
    /// assert_eq!(c.outside(), "the state is outside the body's domain: x > 0 does not hold (x reaches 0)");
    /// ```
    pub fn outside(&self) -> String {
        format!(
            "the state is outside the body's domain: {} does not hold ({})",
            self.text, self.failure
        )
    }

    /// The first of `conditions` that `values` (one per condition, positive
    /// inside) violate.
    ///
    /// ```
    /// use tt_model::DomainCondition;
    /// let c = [
    ///     DomainCondition { text: "x > 0", failure: "x reaches 0", strict: true },
    ///     DomainCondition { text: "y >= 0", failure: "y turns negative", strict: false },
    /// ];
    /// assert_eq!(DomainCondition::first_violated(&c, &[1.0, 0.0]), None);
    /// assert_eq!(DomainCondition::first_violated(&c, &[1.0, -1.0]), Some(&c[1]));
    /// assert_eq!(DomainCondition::first_violated(&c, &[f64::NAN, -1.0]), Some(&c[0]));
    /// ```
    pub fn first_violated<'a>(
        conditions: &'a [DomainCondition],
        values: &[f64],
    ) -> Option<&'a DomainCondition> {
        conditions
            .iter()
            .zip(values)
            .find(|(c, v)| c.violated(**v))
            .map(|(c, _)| c)
    }
}
