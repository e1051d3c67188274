//! The vector form's functions of the state: `vector_energy` and `vector_jellett`.

use super::VectorContext;
use crate::codegen::emitter::Emitter;
use proc_macro2::TokenStream;
use quote::quote;

/// `vector_energy(&self, state)` and `vector_jellett(&self, state)`.
pub(crate) fn function_methods(ctx: &VectorContext<'_>) -> TokenStream {
    let fe = Emitter::new(&ctx.functions);
    let (energy_body, energy_out) = fe.emit_one("energy");
    let (jellett_body, jellett_out) = fe.emit_one("jellett");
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
    }
}
