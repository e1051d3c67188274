//! The Jellett integral, the Routh function and the rolling energy of a state,
//! and the recovery of `omega3` and `phi_dot` from `(lambda, D)` (TT_reduction).

use super::TippeTopAnalysis;
use super::main_equation::closed;
use crate::EulerState;

impl TippeTopAnalysis {
    /// The Jellett integral `lambda = -L . a = R I1 phi_dot sin^2 theta - R I3 omega3 (alpha - cos theta)`
    /// of a state (kg m^3/s).
    ///
    /// ```
    /// # use tt_model::{analysis::TippeTopAnalysis, EulerState};
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let t = top.top();
    /// let upright = EulerState { theta: 0.0, omega3: 155.0, ..Default::default() };
    /// let l = top.jellett(&upright);
    /// assert!((l - t.R * t.I3 * 155.0 * (1.0 - t.alpha)).abs() < 1e-15);
    /// ```
    pub fn jellett(&self, state: &EulerState) -> f64 {
        let (s, c) = state.theta.sin_cos();
        self.R * self.I1 * state.phi_dot * s * s
            - self.R * self.I3 * state.omega3 * (self.alpha - c)
    }

    /// The Routh function `D = I3 omega3 sqrt(d(cos theta))` of a state (kg m^2/s).
    ///
    /// ```
    /// # use tt_model::{analysis::TippeTopAnalysis, EulerState};
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let state = EulerState { theta: 1.0, omega3: 20.0, ..Default::default() };
    /// let d = top.d(1.0f64.cos()).unwrap();
    /// assert!((top.routh(&state) - top.top().I3 * 20.0 * d.sqrt()).abs() < 1e-15);
    /// ```
    pub fn routh(&self, state: &EulerState) -> f64 {
        self.I3 * state.omega3 * self.d_unchecked(state.theta.cos()).sqrt()
    }

    /// The rolling energy `E~ = 1/2 m |omega x a|^2 + 1/2 omega . L + m g s . ez`
    /// of a state (J), the energy without the gliding velocity; (METT) says it
    /// equals `g(cos theta) theta_dot^2 + V(cos theta, D, lambda)`.
    ///
    /// ```
    /// # use tt_model::{analysis::TippeTopAnalysis, EulerState};
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let state = EulerState { theta: 1.2, theta_dot: 0.7, phi_dot: 3.0, omega3: 40.0, ..Default::default() };
    /// let z = state.theta.cos();
    /// let mett = top.g(z).unwrap() * 0.49
    ///     + top.potential(z, top.routh(&state), top.jellett(&state)).unwrap();
    /// assert!((top.rolling_energy(&state) - mett).abs() < 1e-12 * mett);
    /// ```
    pub fn rolling_energy(&self, state: &EulerState) -> f64 {
        let (s, c) = state.theta.sin_cos();
        // omega and a in the frame (e1, e2, e3)
        let w = [-state.phi_dot * s, state.theta_dot, state.omega3];
        let a = [self.R * s, 0.0, self.R * (self.alpha - c)];
        let wxa = [
            w[1] * a[2] - w[2] * a[1],
            w[2] * a[0] - w[0] * a[2],
            w[0] * a[1] - w[1] * a[0],
        ];
        let wxa2 = wxa.iter().map(|x| x * x).sum::<f64>();
        let wl = self.I1 * (w[0] * w[0] + w[1] * w[1]) + self.I3 * w[2] * w[2];
        0.5 * self.m * wxa2 + 0.5 * wl + self.m * self.g * self.R * (1.0 - self.alpha * c)
    }

    /// `omega3 = D / (I3 sqrt(d(cos theta)))` (TT_reduction); `None` for
    /// non-finite arguments.
    ///
    /// ```
    /// # use tt_model::{analysis::TippeTopAnalysis, EulerState};
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let state = EulerState { theta: 2.0, omega3: -30.0, ..Default::default() };
    /// let w = top.omega3(2.0, top.routh(&state)).unwrap();
    /// assert!((w + 30.0).abs() < 1e-12);
    /// ```
    pub fn omega3(&self, theta: f64, big_d: f64) -> Option<f64> {
        if !(theta.is_finite() && big_d.is_finite()) {
            return None;
        }
        let d = self.d_unchecked(closed(theta.cos())?);
        Some(big_d / (self.I3 * d.sqrt()))
    }

    /// `phi_dot = (lambda sqrt(d) + R (alpha - cos theta) D) / (R I1 sqrt(d) sin^2 theta)`
    /// (TT_reduction with the factor R of ERRATA item 4); `None` where
    /// `sin theta = 0` (to rounding: `|sin theta| <= 4 eps`, which takes in the
    /// `f64` nearest to pi) or for non-finite arguments.
    ///
    /// ```
    /// # use tt_model::{analysis::TippeTopAnalysis, EulerState};
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let state = EulerState { theta: 0.8, phi_dot: 7.0, omega3: 50.0, ..Default::default() };
    /// let p = top.phi_dot(0.8, top.jellett(&state), top.routh(&state)).unwrap();
    /// assert!((p - 7.0).abs() < 1e-9);
    /// assert_eq!(top.phi_dot(0.0, 1e-6, 1e-4), None);
    /// assert_eq!(top.phi_dot(std::f64::consts::PI, 1e-6, 1e-4), None);
    /// ```
    pub fn phi_dot(&self, theta: f64, lambda: f64, big_d: f64) -> Option<f64> {
        if !(theta.is_finite() && lambda.is_finite() && big_d.is_finite()) {
            return None;
        }
        let (s, c) = theta.sin_cos();
        if s.abs() <= 4.0 * f64::EPSILON {
            return None;
        }
        let sqrt_d = self.d_unchecked(closed(c)?).sqrt();
        let denominator = self.R * self.I1 * sqrt_d * s * s;
        let value = (lambda * sqrt_d + self.R * (self.alpha - c) * big_d) / denominator;
        (denominator != 0.0 && value.is_finite()).then_some(value)
    }
}
