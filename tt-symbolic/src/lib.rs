//! The exact symbolic engine of tt.
//!
//! It turns a body description (contact vector, inertia, friction law) into
//! the Newton-Euler equations of a rigid body touching a horizontal plane,
//! solves them for the highest derivatives and the normal force, and emits a
//! shared-subexpression program for code generation. Plain Rust, no proc-macro
//! types: `tt-derive` uses it at compile time, tests and tools at run time.
//!
//! * [`Poly`]: polynomials over Q in the state, the parameters and
//!   sin/cos(theta), in an exact normal form modulo `sin^2 + cos^2 = 1`;
//! * [`Vec3`]: vectors in the body frame (e1, e2, e3);
//! * [`Description`] / [`Model`]: what the user writes, and its checked meaning;
//! * [`Derivation`]: the equations of motion, the solution, the energy, the Jellett integral;
//! * [`solve`]: block-triangular exact linear solve;
//! * [`limit`]: scaling limits such as alpha R = -l, R -> 0;
//! * [`dag`]: hash-consed expression DAG and the program the macro emits;
//! * [`DerivedBody`]: the whole derivation of a description, which the macro and the body files share;
//! * [`tape`]: the programs compiled to register instructions, for bodies derived at run time.
//!
//! ```
//! use tt_symbolic::{Description, Derivation};
//! let d = Description::parse(
//!     "name = TippeTop; params = m, g, R, alpha, I1, I3, mu; contact = R*(alpha*e3 - ez); \
//!      inertia = axisymmetric(I1, I3); friction = viscous(mu)",
//! ).unwrap();
//! let derivation = Derivation::new(d.check().unwrap()).unwrap();
//! // theta'' and g_n form one 2 x 2 block; the other four unknowns follow one by one.
//! let sizes: Vec<usize> = derivation.solution.blocks.iter().map(|b| b.unknowns.len()).collect();
//! assert_eq!(sizes.iter().filter(|&&n| n == 2).count(), 1);
//! assert_eq!(sizes.len(), 5);
//! assert!(derivation.jellett.is_some());
//! ```
#![warn(missing_docs)]

mod aux;
mod body;
pub mod budget;
pub mod coeff;
pub mod dag;
mod description;
mod error;
pub mod expr;
mod friction;
mod inertia;
mod inertial;
pub mod limit;
mod lowest;
mod mechanics;
mod model;
pub mod poly;
mod precision;
pub mod print;
mod rational;
pub mod reduction;
mod sample;
mod shape;
pub mod solve;
pub mod tape;
mod value;
mod var;
mod vector;
mod vector_form;

// The public surface: what the macro, the body files, the model crate and
// users need; the modules behind these are the engine's own.
pub use aux::is_zero;
pub use body::DerivedBody;
pub use description::{Description, Entry, Model, Motion};
pub use error::{Error, Loc, did_you_mean};
pub use expr::Expr;
pub use mechanics::{Derivation, DerivedQuantity, time_derivative};
pub use model::Condition;
pub use poly::Poly;
pub use rational::RationalFn;
pub use value::{Scope, Value};
pub use var::{Coord, Var, VecCoord};
pub use vector::Vec3;
pub use vector_form::VectorForm;
