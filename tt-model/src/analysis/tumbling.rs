//! The tumbling solutions (om_phi_equs): rolling with vertical reaction force
//! at a constant inclination, `omega3 + phi_dot (alpha - cos theta) = 0`,
//! `I3 phi_dot omega3 - I1 phi_dot^2 cos theta = -m R alpha g`.

use super::TippeTopAnalysis;
use crate::EulerState;

/// A tumbling solution at an inclination: the branch with `phi_dot > 0` (the
/// other branch is its negation, [`Tumbling::reversed`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tumbling {
    /// The inclination (rad).
    pub theta: f64,
    /// The precession rate (rad/s).
    pub phi_dot: f64,
    /// The spin about e3 (rad/s).
    pub omega3: f64,
}

impl Tumbling {
    /// The other branch: `phi_dot` and `omega3` negated.
    pub fn reversed(&self) -> Tumbling {
        Tumbling {
            theta: self.theta,
            phi_dot: -self.phi_dot,
            omega3: -self.omega3,
        }
    }

    /// The state: `theta`, `phi_dot`, `omega3`, everything else zero.
    pub fn state(&self) -> EulerState {
        EulerState {
            theta: self.theta,
            phi_dot: self.phi_dot,
            omega3: self.omega3,
            ..Default::default()
        }
    }
}

impl TippeTopAnalysis {
    /// The tumbling solution at `theta`: `phi_dot = sqrt(m R alpha g / (I3 (alpha - cos theta)
    /// + I1 cos theta))`, `omega3 = -(alpha - cos theta) phi_dot`; `None` where the root
    /// is not real (or not finite), or for `theta` not finite.
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let t = top.top();
    /// let s = top.tumbling(1.0).unwrap();
    /// let c = 1.0f64.cos();
    /// assert!((s.omega3 + s.phi_dot * (t.alpha - c)).abs() < 1e-12);
    /// let lhs = t.I3 * s.phi_dot * s.omega3 - t.I1 * s.phi_dot * s.phi_dot * c;
    /// assert!((lhs + t.m * t.R * t.alpha * t.g).abs() < 1e-15);
    /// // gamma = 0.5 < 1 - alpha: none near theta = 0
    /// let mut thin = t;
    /// thin.I1 = 0.5 * thin.I3;
    /// assert!(TippeTopAnalysis::new(&thin).unwrap().tumbling(0.1).is_none());
    /// ```
    pub fn tumbling(&self, theta: f64) -> Option<Tumbling> {
        if !theta.is_finite() {
            return None;
        }
        let c = theta.cos();
        let denominator = self.I3 * (self.alpha - c) + self.I1 * c;
        if denominator.is_nan() || denominator <= 0.0 {
            return None;
        }
        let phi_dot = (self.m * self.R * self.alpha * self.g / denominator).sqrt();
        let omega3 = -(self.alpha - c) * phi_dot;
        (phi_dot.is_finite() && omega3.is_finite()).then_some(Tumbling {
            theta,
            phi_dot,
            omega3,
        })
    }

    /// Whether tumbling solutions exist at every `cos theta` in `(-1, 1)` by
    /// the paper's condition (gamma_interval) `1 - alpha < gamma < 1 + alpha`.
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// assert!(top.tumbling_at_every_inclination()); // gamma = 0.94, alpha = 0.3
    /// ```
    pub fn tumbling_at_every_inclination(&self) -> bool {
        let g = self.gamma();
        1.0 - self.alpha < g && g < 1.0 + self.alpha
    }
}
