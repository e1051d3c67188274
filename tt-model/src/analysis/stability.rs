//! The stability of the spinning and tumbling solutions: the potential of
//! steady motions `E_lambda(theta)`, its minimiser, and the threshold of
//! `|lambda|` above which only the inverted spinning position is stable.

use std::f64::consts::PI;

use super::minimize::minimize;
use super::{AnalysisError, TippeTopAnalysis};

/// The grid of the minimisations over theta in `[0, pi]`.
pub(super) const GRID: usize = 2000;

/// The tolerance of the minimiser (rad).
pub(super) const TOLERANCE: f64 = 1e-12;

/// A minimum of a function of the inclination.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Minimum {
    /// Where it is taken, theta in `[0, pi]` (rad).
    pub theta: f64,
    /// The value (J).
    pub value: f64,
}

impl TippeTopAnalysis {
    /// The threshold `sqrt(m g R^3 I3 alpha)(1 + alpha)^2 / sqrt(1 + alpha - gamma)`
    /// (kg m^3/s): for `|lambda|` above it, only the inverted spinning position
    /// `theta = pi` is stable. An error when `1 + alpha - gamma <= 0`, and when
    /// `alpha = 0` (the paper's model has `0 < alpha < 1`: without eccentricity
    /// the two spinning positions are mirror images, equally stable at every
    /// `lambda`, and the formula's 0 would claim the opposite).
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let l = top.lambda_threshold().unwrap();
    /// let t = top.top();
    /// let expected = (t.m * t.g * t.R.powi(3) * t.I3 * 0.3).sqrt() * 1.3f64.powi(2) / 0.36f64.sqrt();
    /// assert!((l - expected).abs() < 1e-12 * expected);
    /// let mut flat = top.top();
    /// flat.I1 = 1.4 * flat.I3;           // gamma = 1.4 > 1 + alpha
    /// assert!(TippeTopAnalysis::new(&flat).unwrap().lambda_threshold().is_err());
    /// let mut centred = top.top();
    /// centred.alpha = 0.0;
    /// assert!(TippeTopAnalysis::new(&centred).unwrap().lambda_threshold().is_err());
    /// ```
    pub fn lambda_threshold(&self) -> Result<f64, AnalysisError> {
        if self.alpha == 0.0 {
            return Err(AnalysisError::NoEccentricity);
        }
        let room = 1.0 + self.alpha - self.gamma();
        if room.is_nan() || room <= 0.0 {
            return Err(AnalysisError::NoThreshold {
                gamma: self.gamma(),
                alpha: self.alpha,
            });
        }
        let scale = (self.m * self.g * self.R.powi(3) * self.I3 * self.alpha).sqrt();
        Ok(scale * (1.0 + self.alpha).powi(2) / room.sqrt())
    }

    /// `E_lambda(theta) = lambda^2 / (2 R^2 (I1 sin^2 theta + I3 (alpha - cos theta)^2))
    /// + m g R (1 - alpha cos theta)` (J): the energy of the steady motions
    /// (`theta_dot = 0`, `omega3 + phi_dot (alpha - cos theta) = 0`) with Jellett
    /// integral `lambda`. Defined on all of `[0, pi]` (and beyond, periodically);
    /// `None` for non-finite arguments.
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let t = top.top();
    /// let lambda = 1e-6;
    /// let at_pi = top.e_lambda(std::f64::consts::PI, lambda).unwrap();
    /// let expected = lambda * lambda / (2.0 * t.R * t.R * t.I3 * 1.3 * 1.3) + t.m * t.g * t.R * 1.3;
    /// assert!((at_pi - expected).abs() < 1e-12 * expected);
    /// ```
    pub fn e_lambda(&self, theta: f64, lambda: f64) -> Option<f64> {
        if !(theta.is_finite() && lambda.is_finite()) {
            return None;
        }
        let (s, c) = theta.sin_cos();
        let h = self.I1 * s * s + self.I3 * (self.alpha - c).powi(2);
        let value = lambda * lambda / (2.0 * self.R * self.R * h)
            + self.m * self.g * self.R * (1.0 - self.alpha * c);
        value.is_finite().then_some(value)
    }

    /// The minimum of [`TippeTopAnalysis::e_lambda`] over theta in `[0, pi]` (a
    /// grid of 2000 cells, then golden section to 1e-12 rad); `None` for
    /// non-finite `lambda`.
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let threshold = top.lambda_threshold().unwrap();
    /// // spun fast enough, the inverted position is the stable one
    /// let fast = top.e_lambda_minimum(1.5 * threshold).unwrap();
    /// assert!((fast.theta - std::f64::consts::PI).abs() < 1e-6);
    /// // slower, a tumbling inclination inside (0, pi)
    /// let slow = top.e_lambda_minimum(0.9 * threshold).unwrap();
    /// assert!(slow.theta > 0.1 && slow.theta < std::f64::consts::PI - 0.1);
    /// ```
    pub fn e_lambda_minimum(&self, lambda: f64) -> Option<Minimum> {
        if !lambda.is_finite() {
            return None;
        }
        let f = |theta: f64| self.e_lambda(theta, lambda).unwrap_or(f64::INFINITY);
        let (theta, value) = minimize(f, 0.0, PI, GRID, TOLERANCE)?;
        Some(Minimum { theta, value })
    }
}
