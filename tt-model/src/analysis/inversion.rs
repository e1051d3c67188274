//! The ends of an inversion at a given Jellett integral: from spinning
//! upright with angular momentum `L_0` to spinning inverted with `L_1`.

use super::TippeTopAnalysis;

/// The ends of an inversion: `lambda = L_0 R (1 - alpha) = L_1 R (1 + alpha)`,
/// `D` from `D_0 = L_0 sqrt(gamma + sigma (1 - alpha)^2)` to
/// `D_1 = -L_0 (1 - alpha) / (1 + alpha) sqrt(gamma + sigma (1 + alpha)^2)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InversionEnds {
    /// The angular momentum `I3 omega3` spinning upright (kg m^2/s).
    pub l0: f64,
    /// Its magnitude spinning inverted, `L_0 (1 - alpha) / (1 + alpha)` (kg m^2/s).
    pub l1: f64,
    /// The Jellett integral, conserved along the inversion (kg m^3/s).
    pub lambda: f64,
    /// The Routh function spinning upright (kg m^2/s).
    pub d0: f64,
    /// The Routh function spinning inverted (kg m^2/s).
    pub d1: f64,
}

impl TippeTopAnalysis {
    /// The ends of the inversion that starts spinning upright with angular
    /// momentum `l0`; `None` if `l0` is not finite.
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let t = top.top();
    /// let ends = top.inversion(t.I3 * 155.0).unwrap();
    /// assert!((ends.l1 - ends.l0 * 0.7 / 1.3).abs() < 1e-15);
    /// assert!((ends.lambda - ends.l1 * t.R * 1.3).abs() < 1e-15);
    /// assert!(ends.d1 < 0.0 && ends.d0 > 0.0);
    /// ```
    pub fn inversion(&self, l0: f64) -> Option<InversionEnds> {
        if !l0.is_finite() {
            return None;
        }
        let (a, s, g) = (self.alpha, self.sigma(), self.gamma());
        let l1 = l0 * (1.0 - a) / (1.0 + a);
        Some(InversionEnds {
            l0,
            l1,
            lambda: l0 * self.R * (1.0 - a),
            d0: l0 * (g + s * (1.0 - a).powi(2)).sqrt(),
            d1: -l1 * (g + s * (1.0 + a).powi(2)).sqrt(),
        })
    }

    /// The ends of the inversion with Jellett integral `lambda`
    /// (`L_0 = lambda / (R (1 - alpha))`); `None` if `lambda` is not finite.
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let ends = top.inversion_at_jellett(2e-6).unwrap();
    /// let lines = top.spinning_lines(2e-6).unwrap();
    /// assert!((ends.d0 - lines.upright).abs() < 1e-12 * ends.d0);
    /// assert!((ends.d1 - lines.inverted).abs() < 1e-12 * ends.d0);
    /// ```
    pub fn inversion_at_jellett(&self, lambda: f64) -> Option<InversionEnds> {
        if !lambda.is_finite() {
            return None;
        }
        self.inversion(lambda / (self.R * (1.0 - self.alpha)))
    }
}
