//! The vector form's functions of the state: `vector_energy`, `vector_jellett`
//! and `vector_domain`.

use super::VectorContext;
use crate::codegen::emitter::Emitter;
use proc_macro2::TokenStream;
use quote::quote;

/// `vector_energy(&self, state)` and `vector_jellett(&self, state)`.
pub(crate) fn function_methods(ctx: &VectorContext<'_>) -> TokenStream {
    let fe = Emitter::new(&ctx.functions);
    let (energy_body, energy_out) = fe.emit_one("energy");
    let (jellett_body, jellett_out) = fe.emit_one("jellett");
    let n = ctx.v.domain.len();
    let names = crate::codegen::domain::output_names(n);
    let functions: Vec<(&str, &tt_symbolic::Poly)> = names
        .iter()
        .map(String::as_str)
        .zip(ctx.v.domain.iter())
        .collect();
    let program = tt_symbolic::dag::Program::vector_functions(ctx.v, &functions);
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let (domain_body, domain_outs) = Emitter::new(&program).emit(&refs);
    quote! {
        /// The total energy at a vector state.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn vector_energy(&self, state: &::tt_model::VectorState) -> f64 {
            #energy_body
            #energy_out
        }

        /// The Jellett integral -L . a at a vector state.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn vector_jellett(&self, state: &::tt_model::VectorState) -> f64 {
            #jellett_body
            #jellett_out
        }

        /// The values of the conditions of the description's domain
        /// (`ContactBody::DOMAIN`) at a vector state, each positive inside it.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn vector_domain(&self, state: &::tt_model::VectorState) -> [f64; #n] {
            #domain_body
            [#(#domain_outs),*]
        }
    }
}
