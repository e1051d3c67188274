//! The paper's bodies, each defined by its description alone: the macro
//! derives their equations of motion at compile time.
#![allow(non_snake_case)]

use crate::ContactBody;

/// The tippe top: a sphere of radius R whose centre of mass lies alpha R from
/// its centre on the symmetry axis, gliding with viscous friction.
#[derive(ContactBody, Debug, Clone, Copy, PartialEq)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
    requires = (alpha >= 0, alpha < 1),
    conserved = (jellett = -dot(L, a)),
    quantities = (
        rolling_energy = 0.5 * m * dot(cross(omega, a), cross(omega, a)) + 0.5 * dot(omega, L) + m * g * dot(s, ez),
        routh = omega3 * sqrt(I1 * I3 + m * R.powi(2) * I3 * (alpha - cos(theta)).powi(2) + m * R.powi(2) * I1 * sin(theta).powi(2)),
    ),
)]
pub struct TippeTop {
    /// Mass (kg).
    pub m: f64,
    /// Gravitational acceleration (m/s^2).
    pub g: f64,
    /// Radius of the spherical part (m).
    pub R: f64,
    /// Eccentricity of the centre of mass, 0 <= alpha < 1.
    pub alpha: f64,
    /// Moment of inertia about the axes perpendicular to e3 (kg m^2).
    pub I1: f64,
    /// Moment of inertia about the symmetry axis e3 (kg m^2).
    pub I3: f64,
    /// Viscous friction coefficient (s/m).
    pub mu: f64,
}

/// The gliding heavy symmetric top: a top of length l from its centre of mass
/// to its tip, which glides on the plane with viscous friction.
#[derive(ContactBody, Debug, Clone, Copy, PartialEq)]
#[body(
    contact = -l * e3,
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
    conserved = (l3 = I3 * omega3),
    quantities = (lz = (I1 + m * l.powi(2)) * phi_dot * sin(theta).powi(2) + I3 * omega3 * cos(theta)),
)]
pub struct GlidingHst {
    /// Mass (kg).
    pub m: f64,
    /// Gravitational acceleration (m/s^2).
    pub g: f64,
    /// Distance from the centre of mass to the tip (m).
    pub l: f64,
    /// Moment of inertia about the axes perpendicular to e3 (kg m^2).
    pub I1: f64,
    /// Moment of inertia about the symmetry axis e3 (kg m^2).
    pub I3: f64,
    /// Viscous friction coefficient (s/m).
    pub mu: f64,
}

/// The eccentric cylinder: a long cylinder of radius R whose centre of mass is
/// alpha R off its axis, rolling and gliding along x (the tippe top's planar
/// reduction phi_dot = omega3 = nu_y = 0).
#[derive(ContactBody, Debug, Clone, Copy, PartialEq)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = planar(I),
    friction = viscous(mu),
    motion = planar,
    requires = (alpha >= 0, alpha < 1),
)]
pub struct EccentricCylinder {
    /// Mass (kg).
    pub m: f64,
    /// Gravitational acceleration (m/s^2).
    pub g: f64,
    /// Radius (m).
    pub R: f64,
    /// Eccentricity of the centre of mass, 0 <= alpha < 1.
    pub alpha: f64,
    /// Moment of inertia about the axis through the centre of mass parallel to the cylinder's axis (kg m^2).
    pub I: f64,
    /// Viscous friction coefficient (s/m).
    pub mu: f64,
}

/// The tippe top rolling without gliding (v_A = 0): the paper's rolling TT,
/// for which the energy, the Jellett integral and Routh's function are integrals.
#[derive(ContactBody, Debug, Clone, Copy, PartialEq)]
#[body(
    contact = R * (alpha * e3 - ez),
    inertia = axisymmetric(I1, I3),
    friction = rolling,
    requires = (alpha >= 0, alpha < 1),
    conserved = (
        energy = 0.5 * m * dot(cross(omega, a), cross(omega, a)) + 0.5 * dot(omega, L) + m * g * dot(s, ez),
        jellett = -dot(L, a),
        routh = omega3 * sqrt(I1 * I3 + m * R.powi(2) * I3 * (alpha - cos(theta)).powi(2) + m * R.powi(2) * I1 * sin(theta).powi(2)),
    ),
)]
pub struct RollingTippeTop {
    /// Mass (kg).
    pub m: f64,
    /// Gravitational acceleration (m/s^2).
    pub g: f64,
    /// Radius of the spherical part (m).
    pub R: f64,
    /// Eccentricity of the centre of mass, 0 <= alpha < 1.
    pub alpha: f64,
    /// Moment of inertia about the axes perpendicular to e3 (kg m^2).
    pub I1: f64,
    /// Moment of inertia about the symmetry axis e3 (kg m^2).
    pub I3: f64,
}

/// The spinning egg: a prolate spheroid with equatorial semi-axis a and polar
/// semi-axis b >= a, its centre of mass h along e3 from its centre, gliding
/// with viscous friction. Spun fast enough on its side, it rises to spin on
/// its end (Moffatt and Shimomura, Nature 416 (2002) 385).
#[derive(ContactBody, Debug, Clone, Copy, PartialEq)]
#[body(
    shape = spheroid(a, b),
    centre_of_mass = h * e3,
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
    requires = (a <= b, h >= 0, h < a),
)]
pub struct SpinningEgg {
    /// Mass (kg).
    pub m: f64,
    /// Gravitational acceleration (m/s^2).
    pub g: f64,
    /// Equatorial semi-axis (m).
    pub a: f64,
    /// Polar semi-axis, along the symmetry axis e3 (m).
    pub b: f64,
    /// Offset of the centre of mass from the centre along e3 (m).
    pub h: f64,
    /// Moment of inertia about the axes perpendicular to e3 (kg m^2).
    pub I1: f64,
    /// Moment of inertia about the symmetry axis e3 (kg m^2).
    pub I3: f64,
    /// Viscous friction coefficient (s/m).
    pub mu: f64,
}

/// Euler's disk: a thin disk of radius R rolling on its rim without gliding,
/// the centre of mass at its centre. The energy is conserved; the disk is
/// described for 0 < theta < pi and lands flat at theta = 0.
#[derive(ContactBody, Debug, Clone, Copy, PartialEq)]
#[body(
    shape = disk(R),
    inertia = axisymmetric(I1, I3),
    friction = rolling,
    conserved = (
        energy = 0.5 * m * dot(cross(omega, a), cross(omega, a)) + 0.5 * dot(omega, L) + m * g * dot(s, ez),
    ),
)]
pub struct EulerDisk {
    /// Mass (kg).
    pub m: f64,
    /// Gravitational acceleration (m/s^2).
    pub g: f64,
    /// Radius (m).
    pub R: f64,
    /// Moment of inertia about a diameter (kg m^2); m R^2 / 4 for a uniform disk.
    pub I1: f64,
    /// Moment of inertia about the symmetry axis (kg m^2); m R^2 / 2 for a uniform disk.
    pub I3: f64,
}

/// A thin disk of radius R on its rim, gliding with viscous friction.
#[derive(ContactBody, Debug, Clone, Copy, PartialEq)]
#[body(
    shape = disk(R),
    inertia = axisymmetric(I1, I3),
    friction = viscous(mu),
)]
pub struct EulerDiskGliding {
    /// Mass (kg).
    pub m: f64,
    /// Gravitational acceleration (m/s^2).
    pub g: f64,
    /// Radius (m).
    pub R: f64,
    /// Moment of inertia about a diameter (kg m^2); m R^2 / 4 for a uniform disk.
    pub I1: f64,
    /// Moment of inertia about the symmetry axis (kg m^2); m R^2 / 2 for a uniform disk.
    pub I3: f64,
    /// Viscous friction coefficient (s/m).
    pub mu: f64,
}
