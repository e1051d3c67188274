//! Bodies derived in a crate that depends on `tt-model` under the name `tt`
//! (`tt = { package = "tt-model", ... }`): nothing named `tt_model` exists
//! here, so this crate compiles only if the derive uses the crate's own name.
#![warn(missing_docs)]

use tt::ContactBody;

/// The tippe top, gliding: both the Euler and the vector form are generated.
#[derive(ContactBody)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
)]
#[allow(non_snake_case)]
pub struct Top {
    /// mass
    pub m: f64,
    /// gravity
    pub g: f64,
    /// radius
    pub R: f64,
    /// centre of mass offset over R
    pub alpha: f64,
    /// transverse moment of inertia
    pub I1: f64,
    /// axial moment of inertia
    pub I3: f64,
    /// viscous friction
    pub mu: f64,
}

/// A planar body, given the path explicitly (`crate = ...`).
#[derive(ContactBody)]
#[body(
    crate = crate::runtime,
    contact = R * (alpha * e3 - ez),
    inertia = planar(I),
    friction = viscous(mu),
    motion = planar,
)]
#[allow(non_snake_case)]
pub struct Cylinder {
    /// mass
    pub m: f64,
    /// gravity
    pub g: f64,
    /// radius
    pub R: f64,
    /// centre of mass offset over R
    pub alpha: f64,
    /// moment of inertia about the axis
    pub I: f64,
    /// viscous friction
    pub mu: f64,
}

/// The runtime under a path of this crate, for [`Cylinder`]'s `crate = ...`.
pub use tt as runtime;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bodies_simulate() {
        let top = Top {
            m: 0.02,
            g: 9.81,
            R: 0.02,
            alpha: 0.3,
            I1: 3.008e-6,
            I3: 3.2e-6,
            mu: 0.3,
        };
        let state = tt::EulerState {
            theta: 0.1,
            omega3: 155.0,
            ..Default::default()
        };
        assert!(top.rates(&state).g_n > 0.0);
        let cylinder = Cylinder {
            m: 0.1,
            g: 9.81,
            R: 0.04,
            alpha: 0.3,
            I: 8e-5,
            mu: 0.3,
        };
        let state = tt::PlanarState {
            theta: 0.5,
            theta_dot: 0.0,
            nu_x: 0.0,
        };
        assert!(cylinder.rates(&state).g_n > 0.0);
    }
}
