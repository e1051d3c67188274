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

/// A variable of a polynomial.
///
/// `sin(theta)` and `cos(theta)` are variables of their own, bound by
/// `sin^2 + cos^2 = 1`, which [`crate::Poly`] keeps in a normal form.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Var {
    /// A velocity coordinate of the state.
    State(Coord),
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
    /// A parameter of the body, by its field name.
    Param(Arc<str>),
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

    /// Whether this variable is an unknown of the equations of motion.
    pub fn is_unknown(&self) -> bool {
        matches!(self, Var::Rate(_) | Var::NormalForce)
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
            Var::Param(p) => f.write_str(p),
            Var::Aux(i) => write!(f, "aux{i}"),
            Var::Inverse(k) => write!(f, "inverse{k}"),
        }
    }
}
