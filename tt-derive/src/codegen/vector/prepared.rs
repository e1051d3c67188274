//! The vector form's prepared type `<Body>VectorPrepared`: `prepare_vector()`,
//! its own `vector_rates` and `impl PreparedBody`.

use super::VectorContext;
use crate::codegen::emitter::{Hoisted, hoist};
use proc_macro2::TokenStream;
use quote::quote;

/// The prepared parts of the vector form's rates and g_n, which both
/// `prepare_method` and `prepared_items` read.
pub(crate) fn hoisted(ctx: &VectorContext<'_>) -> Hoisted {
    hoist(&ctx.rates, &ctx.with_g_n())
}

/// `prepare_vector(&self)`, a method of the body.
pub(crate) fn prepare_method(ctx: &VectorContext<'_>, h: &Hoisted) -> TokenStream {
    let prepared = &ctx.prepared;
    let (values_body, values) = (&h.values_body, &h.values);
    quote! {
        /// Computes the vector form's parameter-only subexpressions once.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn prepare_vector(&self) -> #prepared {
            #values_body
            #prepared { values: [#(#values),*] }
        }
    }
}

/// The prepared type, its `vector_rates` and `impl PreparedBody`.
pub(crate) fn prepared_items(ctx: &VectorContext<'_>, h: &Hoisted) -> TokenStream {
    let (ident, vis, prepared) = (ctx.ident, ctx.vis, &ctx.prepared);
    let rate_idents = ctx.rate_idents();
    let n_values = h.n_values;
    let (prepared_body, prepared_outs) = (&h.prepared_body, &h.prepared_outs);
    let prepared_doc = format!(
        "The vector form of [`{ident}`] prepared for many evaluations: {n_values} parameter-only \
         subexpressions computed once by [`{ident}::prepare_vector`]."
    );
    quote! {
        #[doc = #prepared_doc]
        #[derive(Debug, Clone, Copy, PartialEq)]
        #vis struct #prepared {
            values: [f64; #n_values],
        }

        impl #prepared {
            /// The same as the body's `vector_rates`, with the parameter-only work done beforehand.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            #[inline]
            pub fn vector_rates(&self, state: &::tt_model::VectorState) -> ::tt_model::VectorRates {
                #prepared_body
                ::tt_model::VectorRates { #( #rate_idents: #prepared_outs ),* }
            }
        }

        impl ::tt_model::PreparedBody for #prepared {
            const DIM: usize = 8;

            fn run_model<M: ::tt_model::simulate::Dynamics + ?Sized>(
                model: &M,
                y0: &[f64],
                options: &::tt_model::simulate::Options,
                observer: &mut dyn ::tt_model::simulate::Observer,
            ) -> ::core::result::Result<::tt_model::simulate::Outcome, ::tt_model::simulate::InputError> {
                // the solver for the vector form's 8 coordinates alone
                ::tt_model::simulate::run_with_dimension::<M, 8>(model, y0, options, observer)
            }

            #[inline]
            fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
                let r = self.vector_rates(&::tt_model::VectorState::from_slice(y));
                dydt.copy_from_slice(&r.to_array());
            }

            fn rhs_batch(
                &self,
                states: &[f64],
                rates: &mut [f64],
            ) -> ::core::result::Result<usize, ::tt_model::batch::BatchError> {
                ::tt_model::batch::columns::<8>(states, rates, |y, dydt| {
                    *dydt = self.vector_rates(&::tt_model::VectorState::from_slice(y)).to_array();
                })
            }
        }
    }
}
