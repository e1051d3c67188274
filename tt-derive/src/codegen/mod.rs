//! Code generation: the engine's programs become plain `f64` Rust. This module
//! never reads attributes; it sees only the derivation.
//!
//! Each group of generated items has its own emitter: [`rates`] (the equations
//! of motion), [`functions`] (energy and Jellett integral), [`validation`]
//! (`validate`), [`prepared`] (the prepared type), [`contact_body_impl`]
//! (`impl ContactBody`), [`domain`] (the conditions of validity), [`quantities`] (declared quantities) and [`vector`]
//! (the vector form). They share [`emitter`], which writes a program as
//! straight-line statements, and a [`context::BodyContext`]. The entry points
//! here only concatenate the emitters' items.

mod contact_body_impl;
mod context;
mod domain;
mod emitter;
mod equations;
mod functions;
mod prepared;
mod quantities;
mod rates;
mod validation;
mod vector;

use crate::parse::BodyInput;
use context::BodyContext;
use proc_macro2::TokenStream;
use quote::quote;
use tt_symbolic::DerivedQuantity;
use tt_symbolic::{Derivation, Description};
use vector::VectorContext;

/// All generated items for a body.
pub fn body(input: &BodyInput<'_>, description: &Description, d: &Derivation) -> TokenStream {
    let ctx = BodyContext::new(input, description, d);
    let energy = match functions::energy_methods(&ctx) {
        Ok(methods) => methods,
        Err(error) => return error,
    };
    let ident = ctx.ident;
    let rates = rates::rates_method(&ctx);
    let jacobian = rates::jacobian_method(&ctx);
    let validate = validation::validate_method(&ctx);
    let normal_force = rates::normal_force_methods(&ctx);
    let jellett = functions::jellett_method(&ctx);
    let domain = domain::domain_method(&ctx);
    let prepared = prepared::prepared_items(&ctx);
    let contact_body = contact_body_impl::contact_body_impl(&ctx);
    quote! {
        impl #ident {
            #rates

            #jacobian

            #validate

            #normal_force

            #energy

            #jellett

            #domain
        }

        #prepared

        #contact_body
    }
}

/// The vector form's items: typed functions, the maps between the forms, a
/// prepared type and `impl VectorForm`.
pub fn vector_form(
    input: &BodyInput<'_>,
    d: &Derivation,
    v: &tt_symbolic::VectorForm,
) -> TokenStream {
    let ctx = VectorContext::new(input, d, v);
    let ident = ctx.ident;
    let hoisted = vector::prepared::hoisted(&ctx);
    let rates = vector::rates::rates_methods(&ctx);
    let functions = vector::functions::function_methods(&ctx);
    let conversions = vector::conversions::conversion_methods(&ctx);
    let prepare = vector::prepared::prepare_method(&ctx, &hoisted);
    let prepared = vector::prepared::prepared_items(&ctx, &hoisted);
    let vector_form = vector::vector_form_impl::vector_form_impl(&ctx);
    quote! {
        impl #ident {
            #rates

            #functions

            #conversions

            #prepare
        }

        #prepared

        #vector_form
    }
}

/// The declared quantities: `name(&self, state)` and `name_rate(&self, state)`,
/// the value and its time derivative along the derived flow.
pub fn quantities(
    input: &BodyInput<'_>,
    d: &Derivation,
    quantities: &[DerivedQuantity],
) -> TokenStream {
    if quantities.is_empty() {
        return quote!();
    }
    let ident = input.ident;
    let items = quantities::quantity_methods(d, quantities);
    quote! {
        impl #ident {
            #items
        }
    }
}

/// The derived equations as text and LaTeX: `EQUATIONS_TEXT`,
/// `EQUATIONS_LATEX` and the body's documentation.
pub fn equations(
    input: &BodyInput<'_>,
    d: &Derivation,
    quantities: &[DerivedQuantity],
    vector: Option<&tt_symbolic::VectorForm>,
) -> TokenStream {
    equations::equations_items(input.ident, d, quantities, vector)
}
