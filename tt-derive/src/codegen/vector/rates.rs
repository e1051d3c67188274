//! The vector form's equations of motion: `vector_rates`, `vector_jacobian`,
//! `vector_g_n`, `vector_g_n_denominator` and both at once.

use super::VectorContext;
use crate::codegen::emitter::{Emitter, jacobian};
use proc_macro2::TokenStream;
use quote::quote;
use tt_symbolic::{Var, VecCoord};

/// The five methods of the body on a vector state.
pub(crate) fn rates_methods(ctx: &VectorContext<'_>) -> TokenStream {
    let with_g_n = ctx.with_g_n();
    let rate_idents = ctx.rate_idents();
    let plain = Emitter::new(&ctx.rates);
    let (rates_body, rates_outs) = plain.emit(&with_g_n);
    let (gn_body, gn_out) = plain.emit_one("g_n");
    let (den_body, den_out) = plain.emit_one("g_n_denominator");
    let (both_body, both_outs) = plain.emit(&["g_n", "g_n_denominator"]);
    let inputs: Vec<Var> = VecCoord::ALL.iter().map(|&c| Var::Vector(c)).collect();
    let (jacobian_body, jacobian_outs) = jacobian(&ctx.rates, &ctx.rate_names, &inputs);
    quote! {
        /// The vector form's right-hand side: dL/dt = a x F, de3/dt = omega x e3,
        /// m r'' = F (horizontal), and g_n, derived at compile time. No coordinate singularity.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        #[inline]
        pub fn vector_rates(&self, state: &::tt_model::VectorState) -> ::tt_model::VectorRates {
            #rates_body
            ::tt_model::VectorRates { #( #rate_idents: #rates_outs ),* }
        }

        /// The Jacobian of the vector form's right-hand side, row-major 8 x 8.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn vector_jacobian(&self, state: &::tt_model::VectorState) -> [f64; 64] {
            #jacobian_body
            [#(#jacobian_outs),*]
        }

        /// g_n at a vector state.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn vector_g_n(&self, state: &::tt_model::VectorState) -> f64 {
            #gn_body
            #gn_out
        }

        /// The denominator of g_n at a vector state: where it vanishes the model is not defined.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn vector_g_n_denominator(&self, state: &::tt_model::VectorState) -> f64 {
            #den_body
            #den_out
        }

        /// g_n and its denominator at a vector state, their common terms computed once.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn vector_g_n_and_denominator(&self, state: &::tt_model::VectorState) -> (f64, f64) {
            #both_body
            (#(#both_outs),*)
        }
    }
}
