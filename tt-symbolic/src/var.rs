//! The variables polynomials are written in.

use std::fmt;
use std::sync::Arc;

/// A generalised velocity of the Euler-angle state: the coordinates whose
/// time derivatives are unknowns of the equations of motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Coord {
    /// `theta_dot`, the nutation rate.
    ThetaDot,
    /// `phi_dot`, the precession rate.
    PhiDot,
    /// `omega3`, the spin about the symmetry axis e3.
    Omega3,
    /// `nu_x`, the gliding velocity of the contact point along x.
    NuX,
    /// `nu_y`, the gliding velocity of the contact point along y.
    NuY,
}

impl Coord {
    /// All coordinates, in state order.
    pub const ALL: [Coord; 5] = [
        Coord::ThetaDot,
        Coord::PhiDot,
        Coord::Omega3,
        Coord::NuX,
        Coord::NuY,
    ];

    /// The paper's name of the coordinate (`theta_dot`, `phi_dot`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Coord::ThetaDot => "theta_dot",
            Coord::PhiDot => "phi_dot",
            Coord::Omega3 => "omega3",
            Coord::NuX => "nu_x",
            Coord::NuY => "nu_y",
        }
    }

    /// The name of its time derivative (`theta_ddot`, `phi_ddot`, `omega3_dot`, ...).
    pub fn rate_name(self) -> &'static str {
        match self {
            Coord::ThetaDot => "theta_ddot",
            Coord::PhiDot => "phi_ddot",
            Coord::Omega3 => "omega3_dot",
            Coord::NuX => "nu_x_dot",
            Coord::NuY => "nu_y_dot",
        }
    }
}

/// A coordinate of the vector form's state, in the inertial frame (X, Y
/// horizontal, Z vertical): the angular momentum L about the centre of mass,
/// the symmetry axis e3 and the horizontal velocity r' of the centre of mass.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum VecCoord {
    /// L_x
    LX,
    /// L_y
    LY,
    /// L_z
    LZ,
    /// e3_x
    E3X,
    /// e3_y
    E3Y,
    /// e3_z = cos(theta)
    E3Z,
    /// r'_x
    VX,
    /// r'_y
    VY,
}

impl VecCoord {
    /// All coordinates, in state order.
    pub const ALL: [VecCoord; 8] = [
        VecCoord::LX,
        VecCoord::LY,
        VecCoord::LZ,
        VecCoord::E3X,
        VecCoord::E3Y,
        VecCoord::E3Z,
        VecCoord::VX,
        VecCoord::VY,
    ];

    /// The coordinate's name (`L_x`, ..., `e3_z`, `r_dot_x`, `r_dot_y`).
    pub fn name(self) -> &'static str {
        match self {
            VecCoord::LX => "L_x",
            VecCoord::LY => "L_y",
            VecCoord::LZ => "L_z",
            VecCoord::E3X => "e3_x",
            VecCoord::E3Y => "e3_y",
            VecCoord::E3Z => "e3_z",
            VecCoord::VX => "r_dot_x",
            VecCoord::VY => "r_dot_y",
        }
    }

    /// The name of its time derivative.
    pub fn rate_name(self) -> &'static str {
        match self {
            VecCoord::LX => "L_x_dot",
            VecCoord::LY => "L_y_dot",
            VecCoord::LZ => "L_z_dot",
            VecCoord::E3X => "e3_x_dot",
            VecCoord::E3Y => "e3_y_dot",
            VecCoord::E3Z => "e3_z_dot",
            VecCoord::VX => "r_ddot_x",
            VecCoord::VY => "r_ddot_y",
        }
    }
}

/// A variable of a polynomial.
///
/// `sin(theta)` and `cos(theta)` are variables of their own, bound by
/// `sin^2 + cos^2 = 1`, which [`crate::Poly`] keeps in a normal form.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Var {
    /// A velocity coordinate of the state.
    State(Coord),
    /// A coordinate of the vector form's state.
    Vector(VecCoord),
    /// `sin(theta)`.
    Sin,
    /// `cos(theta)`.
    Cos,
    /// The nutation angle `theta` itself (rare: only where a description uses it outside sin/cos).
    Theta,
    /// The time derivative of a velocity coordinate: an unknown of the equations of motion.
    Rate(Coord),
    /// The normal force `g_n`: an unknown of the equations of motion.
    NormalForce,
    /// A horizontal component of the contact force of a rolling body (0: along
    /// x, 1: along y): an unknown of the equations of motion.
    ContactForce(u8),
    /// A parameter of the body, by its field name.
    Param(Arc<str>),
    /// The reciprocal of a parameter (parameters that divide are positive),
    /// cancelled against the parameter in the normal form.
    Reciprocal(Arc<str>),
    /// An auxiliary quantity defined elsewhere (such as a regularised `1/|v_A|`), by index.
    Aux(u16),
    /// The reciprocal of the determinant of block `k` of a solution, as code
    /// generation binds it.
    Inverse(u16),
}

impl Var {
    /// A parameter variable.
    pub fn param(name: &str) -> Var {
        Var::Param(Arc::from(name))
    }

    /// Whether this variable is a parameter or a parameter's reciprocal.
    pub fn is_parameter(&self) -> bool {
        matches!(self, Var::Param(_) | Var::Reciprocal(_))
    }

    /// Whether this variable is an unknown of the equations of motion.
    pub fn is_unknown(&self) -> bool {
        matches!(self, Var::Rate(_) | Var::NormalForce | Var::ContactForce(_))
    }
}

impl fmt::Display for Var {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Var::State(c) => f.write_str(c.name()),
            Var::Sin => f.write_str("sin(theta)"),
            Var::Cos => f.write_str("cos(theta)"),
            Var::Theta => f.write_str("theta"),
            Var::Rate(c) => f.write_str(c.rate_name()),
            Var::NormalForce => f.write_str("g_n"),
            Var::ContactForce(0) => f.write_str("F_x"),
            Var::ContactForce(_) => f.write_str("F_y"),
            Var::Param(p) => f.write_str(p),
            Var::Reciprocal(p) => write!(f, "(1/{p})"),
            Var::Vector(c) => f.write_str(c.name()),
            Var::Aux(i) => write!(f, "aux{i}"),
            Var::Inverse(k) => write!(f, "inverse{k}"),
        }
    }
}
