//! What the two forms of a generated body ([`crate::simulate::EulerEquations`],
//! [`crate::simulate::VectorEquations`]) share: the rule a body breaks and
//! its declared quantities, and a state in the body's own coordinates.

use crate::simulate::InputError;
use crate::simulate::initial_state::coordinates;
use crate::{ContactBody, EulerState};

/// The rule of `body`'s description that its parameters break, if any (a
/// struct literal skips [`crate::ContactBody::from_parameters`]' check).
pub(crate) fn broken_rule<B: crate::ContactBody>(body: &B) -> Option<String> {
    B::from_parameters(&body.parameters())
        .err()
        .map(|e| e.to_string())
}

/// The indices in `B::OUTPUTS` of `B`'s declared quantities (those after
/// `energy` and `jellett`), and their names.
pub(crate) fn declared_quantities<B: crate::ContactBody>() -> (Vec<usize>, Vec<&'static str>) {
    let after = B::OUTPUTS
        .iter()
        .position(|name| *name == "energy")
        .map_or(B::OUTPUTS.len(), |i| i + 1);
    B::OUTPUTS
        .iter()
        .enumerate()
        .skip(after)
        .filter(|(_, name)| **name != "jellett")
        .map(|(i, name)| (i, *name))
        .unzip()
}

/// `state` in the coordinates of `B::STATE` (its Euler coordinates by name:
/// a planar body's `theta, theta_dot, nu_x`, a rolling body's `theta,
/// theta_dot, phi_dot, omega3`); an error if a coordinate that `B`'s state
/// does not have is not 0.
pub(crate) fn body_coordinates<B: ContactBody>(state: &EulerState) -> Result<Vec<f64>, InputError> {
    coordinates(B::STATE, state)
}
