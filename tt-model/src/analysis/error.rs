//! Why an analysis cannot be made.

use std::fmt;

/// Parameters for which a statement of the analysis has no value.
#[derive(Debug, Clone, PartialEq)]
pub enum AnalysisError {
    /// A parameter outside the model's range (the tippe top needs finite
    /// `m, g, R, I1, I3 > 0` and `0 <= alpha < 1`).
    InvalidParameter {
        /// The parameter's name, as in [`crate::TippeTop`].
        name: &'static str,
        /// Its value.
        value: f64,
        /// What it must satisfy.
        requirement: &'static str,
    },
    /// The threshold `sqrt(m g R^3 I3 alpha)(1 + alpha)^2 / sqrt(1 + alpha - gamma)`
    /// does not exist because `1 + alpha - gamma <= 0`.
    NoThreshold {
        /// `gamma = I1 / I3`.
        gamma: f64,
        /// `alpha`.
        alpha: f64,
    },
    /// The threshold does not exist because `alpha = 0`: with the centre of
    /// mass at the centre of the sphere, the upright and the inverted spinning
    /// positions are mirror images of each other (`theta -> pi - theta`), so
    /// no spin makes the inverted one the only stable one (the formula gives 0).
    NoEccentricity,
}

impl fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AnalysisError::InvalidParameter {
                name,
                value,
                requirement,
            } => write!(f, "parameter {name} = {value} must be {requirement}"),
            AnalysisError::NoThreshold { gamma, alpha } => write!(
                f,
                "no threshold of lambda: 1 + alpha - gamma = {} <= 0 (gamma = I1/I3 = {gamma}, alpha = {alpha})",
                1.0 + alpha - gamma
            ),
            AnalysisError::NoEccentricity => f.write_str(
                "no threshold of lambda: alpha = 0 puts the centre of mass at the centre of the sphere, \
                 where the upright and the inverted spinning positions are mirror images \
                 and no spin makes the inverted one the only stable one",
            ),
        }
    }
}

impl std::error::Error for AnalysisError {}
