//! [`InitialState`]: what [`crate::simulate::simulate`] starts a run from —
//! an [`EulerState`] for either form of a body, a [`VectorState`] for the
//! vector form, or the model's own coordinates as a slice.

use std::borrow::Cow;

use crate::simulate::{Dynamics, InputError};
use crate::{EulerState, PlanarState, RollingState, VectorState};

/// The names of the six Euler coordinates, in the order of
/// [`EulerState::to_array`].
pub(crate) const EULER_NAMES: [&str; 6] =
    ["theta", "theta_dot", "phi_dot", "omega3", "nu_x", "nu_y"];

/// An initial state of a run: anything that gives a model's state vector.
///
/// - [`EulerState`] (or `&EulerState`): the state in Euler coordinates, for
///   any model that maps them to its own ([`Dynamics::state_from_euler`]:
///   both forms of a generated body, [`crate::simulate::EulerEquations`] and
///   [`crate::simulate::VectorEquations`]);
/// - [`RollingState`], [`PlanarState`]: a rolling or a planar body's state,
///   as the [`EulerState`] with the other coordinates 0 (so for either form);
/// - [`VectorState`] (or `&VectorState`): the vector form's coordinates;
/// - `&[f64]`, `&[f64; N]`, `&Vec<f64>`: the model's own coordinates, as
///   they are ([`Dynamics::state_names`] gives their order).
///
/// ```
/// use tt_model::simulate::{simulate, Options, VectorEquations};
/// use tt_model::{EulerState, TippeTop, VectorForm};
/// let top = TippeTop { m: 0.02, g: 9.81, R: 0.02, alpha: 0.3, I1: 3.008e-6, I3: 3.2e-6, mu: 0.3 };
/// let start = EulerState { theta: 0.1, omega3: 155.0, ..EulerState::default() };
/// let options = Options { t_end: 0.05, ..Options::default() };
/// let form = VectorEquations::new(top);
/// let typed = simulate(&form, start, &options)?;
/// let sliced = simulate(&form, &top.euler_to_vector(&start.to_array()), &options)?;
/// assert_eq!(typed.samples, sliced.samples);
/// # Ok::<(), tt_model::simulate::InputError>(())
/// ```
pub trait InitialState {
    /// The state vector of `model` for this initial state; an error if the
    /// model cannot take it (an Euler coordinate the model's state does not
    /// have is not 0, or the model has no map from Euler coordinates).
    fn state_vector<M: Dynamics + ?Sized>(&self, model: &M) -> Result<Cow<'_, [f64]>, InputError>;
}

impl InitialState for EulerState {
    fn state_vector<M: Dynamics + ?Sized>(&self, model: &M) -> Result<Cow<'_, [f64]>, InputError> {
        model.state_from_euler(self).map(Cow::Owned)
    }
}

impl InitialState for &EulerState {
    fn state_vector<M: Dynamics + ?Sized>(&self, model: &M) -> Result<Cow<'_, [f64]>, InputError> {
        model.state_from_euler(self).map(Cow::Owned)
    }
}

impl InitialState for RollingState {
    fn state_vector<M: Dynamics + ?Sized>(&self, model: &M) -> Result<Cow<'_, [f64]>, InputError> {
        let euler = EulerState {
            theta: self.theta,
            theta_dot: self.theta_dot,
            phi_dot: self.phi_dot,
            omega3: self.omega3,
            ..EulerState::default()
        };
        model.state_from_euler(&euler).map(Cow::Owned)
    }
}

impl InitialState for PlanarState {
    fn state_vector<M: Dynamics + ?Sized>(&self, model: &M) -> Result<Cow<'_, [f64]>, InputError> {
        let euler = EulerState {
            theta: self.theta,
            theta_dot: self.theta_dot,
            nu_x: self.nu_x,
            ..EulerState::default()
        };
        model.state_from_euler(&euler).map(Cow::Owned)
    }
}

impl InitialState for VectorState {
    fn state_vector<M: Dynamics + ?Sized>(&self, _model: &M) -> Result<Cow<'_, [f64]>, InputError> {
        Ok(Cow::Owned(self.to_array().to_vec()))
    }
}

impl InitialState for &VectorState {
    fn state_vector<M: Dynamics + ?Sized>(&self, _model: &M) -> Result<Cow<'_, [f64]>, InputError> {
        Ok(Cow::Owned(self.to_array().to_vec()))
    }
}

impl InitialState for &[f64] {
    fn state_vector<M: Dynamics + ?Sized>(&self, _model: &M) -> Result<Cow<'_, [f64]>, InputError> {
        Ok(Cow::Borrowed(self))
    }
}

impl<const N: usize> InitialState for &[f64; N] {
    fn state_vector<M: Dynamics + ?Sized>(&self, _model: &M) -> Result<Cow<'_, [f64]>, InputError> {
        Ok(Cow::Borrowed(&self[..]))
    }
}

impl InitialState for &Vec<f64> {
    fn state_vector<M: Dynamics + ?Sized>(&self, _model: &M) -> Result<Cow<'_, [f64]>, InputError> {
        Ok(Cow::Borrowed(self))
    }
}

/// `state` in the coordinates `names`, by their Euler names; an error if a
/// coordinate that `names` does not have is not 0.
pub(crate) fn coordinates(
    names: &'static [&'static str],
    state: &EulerState,
) -> Result<Vec<f64>, InputError> {
    let euler = state.to_array();
    for (name, value) in EULER_NAMES.iter().zip(euler) {
        if value != 0.0 && !names.contains(name) {
            return Err(InputError::NotInState {
                name,
                value,
                state: names,
            });
        }
    }
    Ok(names
        .iter()
        .map(|name| {
            EULER_NAMES
                .iter()
                .position(|n| n == name)
                .map_or(0.0, |i| euler[i])
        })
        .collect())
}

/// The Euler state of `y`, a state in the coordinates of `state_names`
/// (the Euler coordinates among them by name, zeros elsewhere).
pub(crate) fn euler_from_coordinates(state_names: &[&str], y: &[f64]) -> EulerState {
    let mut euler = [0.0; 6];
    for (name, value) in state_names.iter().zip(y) {
        if let Some(i) = EULER_NAMES.iter().position(|n| n == name) {
            euler[i] = *value;
        }
    }
    EulerState::from_array(euler)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulate::body_forms::body_coordinates;
    use crate::{EccentricCylinder, RollingTippeTop, TippeTop};

    #[test]
    fn euler_coordinates_go_to_the_body_state_by_name() {
        let s = EulerState {
            theta: 0.5,
            theta_dot: 1.0,
            phi_dot: 2.0,
            omega3: 3.0,
            nu_x: 4.0,
            nu_y: 5.0,
        };
        assert_eq!(body_coordinates::<TippeTop>(&s), Ok(s.to_array().to_vec()));
        let planar = EulerState {
            phi_dot: 0.0,
            omega3: 0.0,
            nu_y: 0.0,
            ..s
        };
        assert_eq!(
            body_coordinates::<EccentricCylinder>(&planar),
            Ok(vec![0.5, 1.0, 4.0])
        );
        let rolling = EulerState {
            nu_x: 0.0,
            nu_y: 0.0,
            ..s
        };
        assert_eq!(
            body_coordinates::<RollingTippeTop>(&rolling),
            Ok(vec![0.5, 1.0, 2.0, 3.0])
        );
    }

    #[test]
    fn a_coordinate_the_body_lacks_must_be_zero() {
        let s = EulerState {
            theta: 0.5,
            nu_x: 0.1,
            ..EulerState::default()
        };
        let error = body_coordinates::<RollingTippeTop>(&s).unwrap_err();
        assert!(
            matches!(error, InputError::NotInState { name: "nu_x", .. }),
            "{error}"
        );
        assert!(error.to_string().contains("nu_x"), "{error}");
    }

    #[test]
    fn euler_state_of_coordinates() {
        let s = euler_from_coordinates(&["theta", "theta_dot", "nu_x"], &[0.5, 1.0, 0.1]);
        assert_eq!(
            s,
            EulerState {
                theta: 0.5,
                theta_dot: 1.0,
                nu_x: 0.1,
                ..EulerState::default()
            }
        );
    }
}
