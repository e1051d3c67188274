//! The minimal surface `F(D, lambda) = min over z in (-1, 1) of V(z, D, lambda)`
//! (Fig. 3 of the paper) and its spinning lines.

use std::f64::consts::PI;

use super::TippeTopAnalysis;
use super::minimize::minimize;
use super::stability::TOLERANCE;

/// The grid of the minimisation over theta: `V` has a single well in
/// `(0, pi)`, so a modest grid brackets it.
const SURFACE_GRID: usize = 400;

/// A point of the minimal surface: the smallest value of `V(., D, lambda)` and
/// where it is taken.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// `F(D, lambda)`, the smallest value (J).
    pub value: f64,
    /// The minimiser `theta` in `[0, pi]` (rad); at the ends only in the limit,
    /// on the spinning lines.
    pub theta: f64,
    /// The minimiser `z = cos theta`.
    pub z: f64,
}

/// The spinning lines of the minimal surface at one `lambda`: the values of
/// `D` at which the minimiser of `V` sits at `z = 1` (`theta = 0`) and at
/// `z = -1` (`theta = pi`), `D / lambda = -sqrt(d(+-1)) / (R (alpha -+ 1))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpinningLines {
    /// `D` of the upright spinning top, `theta = 0`.
    pub upright: f64,
    /// `D` of the inverted spinning top, `theta = pi`.
    pub inverted: f64,
}

impl TippeTopAnalysis {
    /// `F(D, lambda)` and its minimiser: `V(cos theta, D, lambda)` minimised
    /// over theta in `(0, pi)` (a grid of 400 cells, then golden section to
    /// 1e-12 rad). `None` for non-finite arguments.
    ///
    /// ```
    /// # use tt_model::analysis::TippeTopAnalysis;
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// let lambda = 10.0 * top.lambda_threshold().unwrap();
    /// let lines = top.spinning_lines(lambda).unwrap();
    /// let middle = top.minimal_surface(0.5 * (lines.upright + lines.inverted), lambda).unwrap();
    /// assert!(middle.z > -1.0 && middle.z < 1.0);
    /// // the minimum of V is below V everywhere else
    /// for z in [-0.9, -0.3, 0.2, 0.8] {
    ///     let v = top.potential(z, 0.5 * (lines.upright + lines.inverted), lambda).unwrap();
    ///     assert!(middle.value <= v);
    /// }
    /// // on the line theta = pi, the minimiser is at z = -1
    /// assert!(top.minimal_surface(lines.inverted, lambda).unwrap().z < -0.999);
    /// ```
    pub fn minimal_surface(&self, big_d: f64, lambda: f64) -> Option<SurfacePoint> {
        if !(big_d.is_finite() && lambda.is_finite()) {
            return None;
        }
        let f = |theta: f64| {
            let z = theta.cos();
            if z > -1.0 && z < 1.0 {
                self.potential_unchecked(z, big_d, lambda)
            } else {
                f64::INFINITY
            }
        };
        let (theta, value) = minimize(f, 0.0, PI, SURFACE_GRID, TOLERANCE)?;
        Some(SurfacePoint {
            value,
            theta,
            z: theta.cos(),
        })
    }

    /// The spinning lines at `lambda`: `D = lambda sqrt(d(1)) / (R (1 - alpha))`
    /// for `theta = 0` and `D = -lambda sqrt(d(-1)) / (R (1 + alpha))` for
    /// `theta = pi`. `None` for non-finite `lambda`.
    ///
    /// ```
    /// # use tt_model::{analysis::TippeTopAnalysis, EulerState};
    /// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
    /// // a top spinning upright lies on the line theta = 0
    /// let upright = EulerState { theta: 0.0, omega3: 155.0, ..Default::default() };
    /// let lines = top.spinning_lines(top.jellett(&upright)).unwrap();
    /// assert!((lines.upright - top.routh(&upright)).abs() < 1e-12 * lines.upright);
    /// ```
    pub fn spinning_lines(&self, lambda: f64) -> Option<SpinningLines> {
        if !lambda.is_finite() {
            return None;
        }
        let a = self.alpha;
        Some(SpinningLines {
            upright: -lambda * self.d_unchecked(1.0).sqrt() / (self.R * (a - 1.0)),
            inverted: -lambda * self.d_unchecked(-1.0).sqrt() / (self.R * (a + 1.0)),
        })
    }
}
