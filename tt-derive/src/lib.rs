//! `#[derive(ContactBody)]`: the equations of motion of a rigid body touching
//! a horizontal plane, derived at compile time from a declarative description.
//!
//! ```ignore
//! use tt_model::ContactBody;
//!
//! #[derive(ContactBody)]
//! #[body(
//!     contact = R * (alpha * e3 - ez),
//!     inertia = axisymmetric(I1, I3),
//!     friction = viscous(mu),
//! )]
//! pub struct TippeTop { pub m: f64, pub g: f64, pub R: f64, pub alpha: f64, pub I1: f64, pub I3: f64, pub mu: f64 }
//! ```
//!
//! The macro reads the struct (its module `parse`) and hands the description's
//! entries to `tt-description`, the one reader of descriptions (body files
//! use it too), which converts their expressions for the symbolic engine
//! `tt-symbolic`; the engine checks the description and derives and solves the
//! Newton-Euler equations, and the macro emits plain `f64` Rust (`codegen`). Every mistake is a compile error at the offending token. The
//! syntax is documented in `docs/description.md` of the workspace.
#![warn(missing_docs)]

mod codegen;
mod crate_path;
#[cfg(test)]
mod diagnostics_tests;
mod expand;
mod parse;
mod stub;

/// Derives the equations of motion of the body the `#[body(...)]` attribute describes.
#[proc_macro_derive(ContactBody, attributes(body))]
pub fn derive_contact_body(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    let input = syn::parse_macro_input!(input as syn::DeriveInput);
    let items = match expand::derive(&input) {
        Ok(items) => items,
        // the errors, and stub items so that code using the body adds no errors of its own
        Err(e) => {
            let mut out = e.into_compile_error();
            out.extend(stub::items(&input));
            out
        }
    };
    // the items name the runtime as `::tt_model`: put the crate's own path for it
    crate_path::rebase(items, &crate_path::root(&input)).into()
}
