//! [`Sample`]: the state and the monitored quantities at one time.

use crate::EulerState;

/// The state and the monitored quantities at one time.
///
/// Serialized (feature `serde`) with its fields as they are named; a NaN
/// (a coordinate or quantity not defined) is written by `serde_json` as `null`.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Sample {
    /// The time (s).
    pub t: f64,
    /// The model's state vector.
    pub y: Vec<f64>,
    /// The state in Euler coordinates, [`crate::simulate::Dynamics::euler_state`]
    /// (a planar body's `phi_dot`, `omega3`, `nu_y` are 0, a rolling body's
    /// `nu_x`, `nu_y`); a coordinate that is not defined at this state
    /// (`phi_dot` on the symmetry axis in the vector form, where the Euler
    /// angles are singular) is NaN: [`Sample::euler_coordinate`] gives it as
    /// `None`.
    pub euler_state: EulerState,
    /// The normal force `g_n` (N).
    pub g_n: f64,
    /// The denominator of `g_n`.
    pub g_n_denominator: f64,
    /// The total energy (J).
    pub energy: f64,
    /// The Jellett integral, if the model has one.
    pub jellett: Option<f64>,
    /// `|e3|`, if the model's state carries `e3`.
    pub axis_norm: Option<f64>,
    /// The model's declared quantities
    /// ([`crate::simulate::Dynamics::quantity_names`]; NaN where not defined).
    pub quantities: Vec<f64>,
}

impl Sample {
    /// Euler coordinate `i` (`theta, theta_dot, phi_dot, omega3, nu_x,
    /// nu_y`), `None` where it is not defined at this state.
    ///
    /// ```
    /// use tt_model::simulate::{simulate, Options, VectorEquations};
    /// use tt_model::{EulerState, TippeTop};
    /// let top = TippeTop { m: 0.02, g: 9.81, R: 0.02, alpha: 0.3, I1: 3.008e-6, I3: 3.2e-6, mu: 0.3 };
    /// // upright: phi_dot is not defined
    /// let upright = EulerState { omega3: 155.0, ..EulerState::default() };
    /// let options = Options { t_end: 0.01, ..Options::default() };
    /// let first = simulate(&VectorEquations::new(top), upright, &options)?.first;
    /// assert!(first.euler_state.phi_dot.is_nan());
    /// assert_eq!(first.euler_coordinate(2), None);
    /// assert!((first.euler_coordinate(3).unwrap() - 155.0).abs() < 1e-9);
    /// # Ok::<(), tt_model::simulate::InputError>(())
    /// ```
    pub fn euler_coordinate(&self, i: usize) -> Option<f64> {
        self.euler_state
            .to_array()
            .get(i)
            .copied()
            .filter(|v| v.is_finite())
    }

    /// The nutation angle `theta` (rad).
    pub fn theta(&self) -> f64 {
        self.euler_state.theta
    }

    /// The spin `omega3` (rad/s).
    pub fn omega3(&self) -> f64 {
        self.euler_state.omega3
    }
}
