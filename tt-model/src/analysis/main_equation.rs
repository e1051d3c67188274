//! The functions of the main equation (METT) `E~ = g(cos theta) theta_dot^2
//! + V(cos theta, D, lambda)` and of (MErTT), its rolling special case.

use super::TippeTopAnalysis;

/// `z` if it is a finite number in `[-1, 1]`.
pub(super) fn closed(z: f64) -> Option<f64> {
    (z.is_finite() && (-1.0..=1.0).contains(&z)).then_some(z)
}

impl TippeTopAnalysis {
    /// `d(z) = gamma + sigma (alpha - z)^2 + sigma gamma (1 - z^2)`, for `z = cos theta`
    /// in `[-1, 1]` (`None` outside); always > 0 there.
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let (s, g) = (top.sigma(), top.gamma());
    /// assert!((top.d(1.0).unwrap() - (g + s * 0.49)).abs() < 1e-12);
    /// assert!(top.d(0.0).unwrap() > 0.0);
    /// assert_eq!(top.d(1.5), None);
    /// ```
    pub fn d(&self, z: f64) -> Option<f64> {
        let z = closed(z)?;
        Some(self.d_unchecked(z))
    }

    pub(super) fn d_unchecked(&self, z: f64) -> f64 {
        let (s, g) = (self.sigma(), self.gamma());
        g + s * (self.alpha - z).powi(2) + s * g * (1.0 - z * z)
    }

    /// The paper's `g(z) = 1/2 I3 (sigma ((alpha - z)^2 + 1 - z^2) + gamma)`, the
    /// coefficient of `theta_dot^2` in (METT) (not the gravitational acceleration);
    /// `None` outside `[-1, 1]`.
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// // at theta = pi / 2: 1/2 (I1 + m R^2 (alpha^2 + 1))
    /// let t = top.top();
    /// let expected = 0.5 * (t.I1 + t.m * t.R * t.R * (t.alpha * t.alpha + 1.0));
    /// assert!((top.g(0.0).unwrap() - expected).abs() < 1e-18);
    /// ```
    pub fn g(&self, z: f64) -> Option<f64> {
        let z = closed(z)?;
        let (s, g) = (self.sigma(), self.gamma());
        Some(0.5 * self.I3 * (s * ((self.alpha - z).powi(2) + 1.0 - z * z) + g))
    }

    /// The effective potential `V(z, D, lambda)` of (METT) at `z = cos theta` in
    /// the open interval `(-1, 1)` (`None` at the ends, where it is singular off
    /// the spinning lines, or for non-finite `D`, `lambda`).
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let t = top.top();
    /// // no spin at all: only the height of the centre of mass
    /// let v = top.potential(0.5, 0.0, 0.0).unwrap();
    /// assert!((v - t.m * t.g * t.R * (1.0 - t.alpha * 0.5)).abs() < 1e-15);
    /// assert!(top.potential(0.5, 1e-4, 1e-6).unwrap() > v);
    /// assert_eq!(top.potential(1.0, 1e-4, 1e-6), None);
    /// ```
    pub fn potential(&self, z: f64, big_d: f64, lambda: f64) -> Option<f64> {
        if !(z.is_finite() && z > -1.0 && z < 1.0 && big_d.is_finite() && lambda.is_finite()) {
            return None;
        }
        let v = self.potential_unchecked(z, big_d, lambda);
        v.is_finite().then_some(v)
    }

    pub(super) fn potential_unchecked(&self, z: f64, big_d: f64, lambda: f64) -> f64 {
        let (s, g, r, a) = (self.sigma(), self.gamma(), self.R, self.alpha);
        let d = self.d_unchecked(z);
        let w = lambda * d.sqrt() + r * (a - z) * big_d;
        let first = w * w * (s * (a - z).powi(2) + g) / (r * r * g * g * (1.0 - z * z));
        let second = big_d * big_d * (s * (1.0 - z * z) + 1.0);
        let third = 2.0 / (r * g) * big_d * s * (a - z) * w;
        self.m * self.g * r * (1.0 - a * z) + (first + second + third) / (2.0 * self.I3 * d)
    }
}
