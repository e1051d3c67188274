//! The derived equations, printed for people: text in the description
//! language (which [`crate::Expr::parse`] reads back) and LaTeX with the
//! paper's symbols.
//!
//! [`Equations::new`] takes a [`crate::Derivation`] and writes, in the order
//! the block-triangular solve found them, each unknown solved: the forces of a
//! block (g_n, a rolling body's F_x, F_y) by Cramer's rule as one fraction,
//! the highest derivatives of the same block from the block's simplest
//! equation in terms of them, and each later unknown in terms of the earlier
//! ones, as the paper writes theta'' with g_n. Then the energy, the Jellett
//! integral and the declared quantities. Square roots and quotients of the
//! description are named definitions (`w1 = sqrt(...)`), as is a
//! determinant shared by several unknowns (`Delta1`); a block whose solution
//! would be thousands of terms is written as its linear system
//! ([`system`]). Every polynomial is
//! written by [`factor`]: common factors out, grouped by the velocities,
//! sin(theta) and cos(theta) collected.
//!
//! ```
//! use tt_symbolic::{print::Equations, Derivation, Description};
//! let d = Description::parse(
//!     "name = TippeTop; params = m, g, R, alpha, I1, I3, mu; contact = R*(alpha*e3 - ez); \
//!      inertia = axisymmetric(I1, I3); friction = viscous(mu)",
//! ).unwrap();
//! let derivation = Derivation::new(d.check().unwrap()).unwrap();
//! let equations = Equations::new(&derivation, &[]);
//! let text = equations.text();
//! assert!(text.contains("omega3_dot = -R*mu*g_n*nu_y*sin(theta)/I3"), "{text}");
//! assert!(equations.latex().contains("\\dot{\\omega}_{3} &= -\\frac{R \\mu g_{n} \\nu_{y} \\sin\\theta}{I_{3}}"));
//! ```

mod equations;
pub mod factor;
pub mod latex;
pub mod names;
pub mod system;
pub mod text;
pub mod tree;

pub use equations::Equations;
pub use tree::Line;
