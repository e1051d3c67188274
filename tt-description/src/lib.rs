//! The reader of tt's body descriptions, shared by the derive and the `tt`
//! command so that there is one parser and one derivation.
//!
//! A description is a list of `key = value` entries whose values are Rust
//! expressions (`contact = R * (alpha * e3 - ez)`, `friction = viscous(mu)`,
//! ...). It reaches this crate in two ways:
//!
//! - inside `#[derive(ContactBody)]`, as the tokens of the `#[body(...)]`
//!   attribute, whose entries [`AttrEntry`] reads;
//! - at run time, as a body file ([`file`](mod@file): the same entries, plus the
//!   parameters with their defaults and units and, optionally, a default
//!   initial state `init = (...)`), tokenized by `proc-macro2`
//!   with its `span-locations` feature, so that every token knows its line
//!   and column.
//!
//! Either way [`derive`](fn@derive) converts the entries' expressions for the symbolic
//! engine ([`convert`]) and runs its whole derivation
//! ([`tt_symbolic::DerivedBody::derive`]), mapping each of the engine's errors
//! back to the token it is about: a body file is refused exactly where the
//! macro would refuse the same attribute, with the same message. [`text`]
//! writes a description back as a body file. [`limits`] bounds a
//! description's size and nesting before anything parses it, and the
//! derivation runs within a budget of work (`budget = N`, docs/engine.md).
//!
//! ```
//! let source = "parameters = (m = 0.05 [kg], g = 9.81 [m/s^2], a = 0.02, b = 0.03, I1 = 1.1e-5, I3 = 8e-6, mu = 0.3)\n\
//!               shape = spheroid(a, b), inertia = axisymmetric(I1, I3), friction = viscous(mu)\n";
//! let egg = tt_description::file::parse(source, "egg.body", "egg").unwrap();
//! assert_eq!(egg.parameters[0].unit.as_deref(), Some("kg"));
//! assert!(egg.body.vector.is_some());
//! // a mistake is reported at its token, as rustc would
//! let bad = tt_description::file::parse(
//!     "parameters = (m, g, I1, I3)\nshape = sphere(R), inertia = axisymmetric(I1, I3), friction = none",
//!     "bad.body", "bad").unwrap_err();
//! assert_eq!((bad.errors[0].line, bad.errors[0].column), (2, 16));
//! ```
#![warn(missing_docs)]

pub mod convert;
mod derive;
mod entry;
pub mod file;
pub mod limits;
pub mod text;

pub use derive::{BUDGET_KEY, combine, derive, derive_counted};
pub use entry::{AttrEntry, CRATE_KEY, RESERVED, attr_entries, reserved_name};
