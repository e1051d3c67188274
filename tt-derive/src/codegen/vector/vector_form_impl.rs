//! `impl VectorForm for Body`: the vector form's slice-based evaluations and
//! the maps between the forms, for `tt_model`'s solvers.

use super::VectorContext;
use proc_macro2::TokenStream;
use quote::quote;

/// `impl VectorForm`, delegating to the body's vector-form methods.
pub(crate) fn vector_form_impl(ctx: &VectorContext<'_>) -> TokenStream {
    let (ident, prepared) = (ctx.ident, &ctx.prepared);
    let (state_ty, _) = crate::codegen::context::state_types(ctx.d);
    quote! {
        impl ::tt_model::VectorForm for #ident {
            type VectorPrepared = #prepared;

            fn prepare_vector(&self) -> #prepared {
                #ident::prepare_vector(self)
            }

            fn vector_rhs(&self, y: &[f64], dydt: &mut [f64]) {
                let r = self.vector_rates(&::tt_model::VectorState::from_slice(y));
                dydt.copy_from_slice(&r.to_array());
            }

            fn vector_jacobian(&self, y: &[f64], jac: &mut [f64]) {
                jac.copy_from_slice(&#ident::vector_jacobian(self, &::tt_model::VectorState::from_slice(y)));
            }

            fn vector_normal_force(&self, y: &[f64]) -> f64 {
                self.vector_g_n(&::tt_model::VectorState::from_slice(y))
            }

            fn vector_normal_force_denominator(&self, y: &[f64]) -> f64 {
                self.vector_g_n_denominator(&::tt_model::VectorState::from_slice(y))
            }

            fn vector_normal_force_and_denominator(&self, y: &[f64]) -> (f64, f64) {
                self.vector_g_n_and_denominator(&::tt_model::VectorState::from_slice(y))
            }

            fn vector_total_energy(&self, y: &[f64]) -> f64 {
                self.vector_energy(&::tt_model::VectorState::from_slice(y))
            }

            fn vector_jellett_integral(&self, y: &[f64]) -> f64 {
                self.vector_jellett(&::tt_model::VectorState::from_slice(y))
            }

            fn euler_to_vector(&self, euler: &[f64]) -> [f64; 8] {
                // the body's own state; a longer Euler state (a rolling body's
                // with nu_x = nu_y = 0 appended) is cut to it
                let n = <#state_ty>::DIM.min(euler.len());
                self.to_vector_state(&<#state_ty>::from_slice(&euler[..n])).to_array()
            }

            fn vector_to_euler(&self, y: &[f64]) -> [f64; 6] {
                self.to_euler_state(&::tt_model::VectorState::from_slice(y)).to_array()
            }

            fn vector_domain(&self, y: &[f64], out: &mut [f64]) {
                out.copy_from_slice(&#ident::vector_domain(self, &::tt_model::VectorState::from_slice(y)));
            }
        }
    }
}
