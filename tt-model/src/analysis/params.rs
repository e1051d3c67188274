//! The analysed body: a tippe top's parameters and the paper's ratios
//! `sigma = m R^2 / I3` and `gamma = I1 / I3`.
#![allow(non_snake_case)]

use super::AnalysisError;
use crate::TippeTop;

/// The paper's analysis of a tippe top (sections 1.3 and 2): built once from
/// checked parameters, then every function of the analysis is a method.
///
/// ```
/// use tt_model::analysis::TippeTopAnalysis;
/// let top = TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap();
/// assert!((top.gamma() - 0.94).abs() < 1e-12);   // (235/625) / (2/5)
/// assert!((top.sigma() - 2.5).abs() < 1e-12);    // m R^2 / (2/5 m R^2)
/// let mut bad = TippeTopAnalysis::paper_top();
/// bad.alpha = 1.5;
/// assert!(TippeTopAnalysis::new(&bad).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TippeTopAnalysis {
    pub(super) m: f64,
    pub(super) g: f64,
    pub(super) R: f64,
    pub(super) alpha: f64,
    pub(super) I1: f64,
    pub(super) I3: f64,
}

/// The paper's I1 as a fraction of m R^2 (235/625).
pub const PAPER_I1_FRACTION: f64 = 235.0 / 625.0;

/// The paper's I3 as a fraction of m R^2 (2/5, a uniform sphere).
pub const PAPER_I3_FRACTION: f64 = 0.4;

impl TippeTopAnalysis {
    /// Checks the parameters of `top` (finite `m, g, R, I1, I3 > 0`,
    /// `0 <= alpha < 1`; `mu` is not used) and makes the analysis.
    pub fn new(top: &TippeTop) -> Result<Self, AnalysisError> {
        for (name, value) in [
            ("m", top.m),
            ("g", top.g),
            ("R", top.R),
            ("I1", top.I1),
            ("I3", top.I3),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(AnalysisError::InvalidParameter {
                    name,
                    value,
                    requirement: "a finite number > 0",
                });
            }
        }
        if !(top.alpha.is_finite() && (0.0..1.0).contains(&top.alpha)) {
            return Err(AnalysisError::InvalidParameter {
                name: "alpha",
                value: top.alpha,
                requirement: "in [0, 1)",
            });
        }
        Ok(TippeTopAnalysis {
            m: top.m,
            g: top.g,
            R: top.R,
            alpha: top.alpha,
            I1: top.I1,
            I3: top.I3,
        })
    }

    /// The tippe top of the paper's figures: m = 0.02 kg, R = 0.02 m,
    /// alpha = 0.3, I1 = 235/625 m R^2, I3 = 2/5 m R^2, g = 9.81 m/s^2
    /// (and mu = 0.3, which the analysis does not use): the one place the
    /// paper's values are written (`tt simulate`'s defaults come from here).
    pub fn paper_top() -> TippeTop {
        let (m, R) = (0.02, 0.02);
        TippeTop {
            m,
            g: 9.81,
            R,
            alpha: 0.3,
            I1: PAPER_I1_FRACTION * m * R * R,
            I3: PAPER_I3_FRACTION * m * R * R,
            mu: 0.3,
        }
    }

    /// The parameters as a [`TippeTop`] (with `mu = 0`).
    pub fn top(&self) -> TippeTop {
        TippeTop {
            m: self.m,
            g: self.g,
            R: self.R,
            alpha: self.alpha,
            I1: self.I1,
            I3: self.I3,
            mu: 0.0,
        }
    }

    /// `sigma = m R^2 / I3`.
    pub fn sigma(&self) -> f64 {
        self.m * self.R * self.R / self.I3
    }

    /// `gamma = I1 / I3`.
    pub fn gamma(&self) -> f64 {
        self.I1 / self.I3
    }
}
