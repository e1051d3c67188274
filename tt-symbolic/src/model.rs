//! The checked meaning of a description: the types the interpreters of its
//! entries ([`crate::inertia`], [`crate::friction`], [`crate::value`]) produce
//! and [`crate::description`] assembles, below all of them.

use crate::aux::Aux;
use crate::error::Loc;
use crate::poly::Poly;
use crate::var::Var;
use crate::vector::Vec3;

/// The parameter a rule on `p` is about, named in its error: the first
/// parameter `p` contains (empty if none).
pub fn subject_of(p: &Poly) -> String {
    p.vars()
        .into_iter()
        .find_map(|v| match v {
            Var::Param(n) => Some(n.to_string()),
            _ => None,
        })
        .unwrap_or_default()
}

/// A rule on the parameter values, checked when a body is constructed.
#[derive(Debug, Clone, PartialEq)]
pub struct Rule {
    /// The left side.
    pub lhs: Poly,
    /// The comparison.
    pub op: crate::expr::CmpOp,
    /// The right side.
    pub rhs: Poly,
    /// The rule as a physicist reads it (`m > 0`, `I3 <= 2*I1`, `alpha < 1`).
    pub text: String,
    /// The parameter the rule is about, named in the error.
    pub subject: String,
}

/// Spatial motion, or the planar reduction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Motion {
    /// The full motion: state (theta, theta_dot, phi_dot, omega3, nu_x, nu_y).
    Spatial,
    /// The planar reduction phi_dot = omega3 = nu_y = 0: state (theta, theta_dot, nu_x).
    Planar,
}

/// A condition of validity on the state: `value > 0` (or `>= 0`), checked at run time.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    /// The function of the state (theta and the parameters) that must stay positive.
    pub value: Poly,
    /// Whether 0 itself is outside the domain.
    pub strict: bool,
    /// The condition as a physicist reads it (`-a . ez > 0`).
    pub text: String,
    /// What it means when it fails ("the centre of mass reaches the plane").
    pub failure: String,
}

/// The principal moments of inertia about the centre of mass.
#[derive(Debug, Clone, PartialEq)]
pub struct Inertia {
    /// I1 = I2, about the axes perpendicular to the symmetry axis.
    pub i1: Poly,
    /// I3, about the symmetry axis e3.
    pub i3: Poly,
}

/// One term of the friction law.
#[derive(Debug, Clone, PartialEq)]
pub enum FrictionTerm {
    /// `F_f = -mu g_n v_A`.
    Viscous {
        /// The coefficient mu.
        mu: Poly,
    },
    /// `F_f = -mu_c g_n v_A w`, with `w = (|v_A|^2 + eps^2)^(-1/2)` the
    /// regularised `1/|v_A|` held in the auxiliary variable `aux`.
    Coulomb {
        /// The coefficient mu_c.
        mu_c: Poly,
        /// The index of the auxiliary variable `w`.
        aux: u16,
    },
}

/// A checked description, interpreted: the input of the derivation.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// The body's name.
    pub name: String,
    /// The parameters, in field order.
    pub params: Vec<String>,
    /// The contact vector a, in the frame (e1, e2, e3).
    pub contact: Vec3,
    /// Where the contact vector (or the shape) was written.
    pub contact_loc: Loc,
    /// The shape's name, where the body gives one.
    pub shape: Option<String>,
    /// The support height H(theta) of the shape's reference point, where the body gives a shape.
    pub support: Option<Poly>,
    /// Where the description holds: functions of theta that must stay
    /// positive, derived (by the lowest-point check) and declared (`domain = (...)`).
    pub domain: Vec<Condition>,
    /// The inertia.
    pub inertia: Inertia,
    /// The friction law (empty: frictionless, or rolling).
    pub friction: Vec<FrictionTerm>,
    /// Rolling without gliding: v_A = 0, the horizontal contact force whatever keeps it so.
    pub rolling: bool,
    /// Where the friction law was written.
    pub friction_loc: Loc,
    /// The mass.
    pub mass: Poly,
    /// The gravitational acceleration.
    pub gravity: Poly,
    /// Spatial or planar motion.
    pub motion: Motion,
    /// Auxiliary quantities the friction law introduced.
    pub aux: Vec<Aux>,
    /// The rules on the parameter values: those the physics implies (positive
    /// mass, gravity and moments of inertia, the triangle inequality
    /// I3 <= 2 I1, non-negative friction coefficients, a positive length scale
    /// of the contact vector) and the description's `requires`.
    pub rules: Vec<Rule>,
}
