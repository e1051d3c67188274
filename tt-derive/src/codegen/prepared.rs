//! The prepared body `<Body>Prepared`: the parameter-only subexpressions of the
//! rates stored by `prepare()`, its own `rates` and `impl PreparedBody`.

use super::context::BodyContext;
use super::emitter::hoist;
use super::rates::write_rhs;
use proc_macro2::TokenStream;
use quote::quote;

/// The prepared type, `Body::prepare`, the prepared `rates` and `impl PreparedBody`.
pub(crate) fn prepared_items(ctx: &BodyContext<'_>) -> TokenStream {
    let (ident, vis, prepared) = (ctx.ident, ctx.vis, &ctx.prepared);
    let (state_ty, rates_ty) = (&ctx.state_ty, &ctx.rates_ty);
    let unknown_idents = ctx.unknown_idents();
    let h = hoist(&ctx.rates, &ctx.unknown_refs());
    let (n_values, values_body, values) = (h.n_values, &h.values_body, &h.values);
    let (prepared_body, prepared_outs) = (&h.prepared_body, &h.prepared_outs);
    let prepared_doc = format!(
        "[`{ident}`] prepared for many evaluations: the {n_values} parameter-only subexpressions \
         of its equations of motion computed once (by [`{ident}::prepare`]), so that each \
         evaluation of the rates does only the work that depends on the state."
    );
    let write_rhs = write_rhs(ctx);
    // the state's length (not the number of unknowns: a rolling body solves
    // for F_x and F_y besides its rates)
    let dim = ctx.dim();
    quote! {
        #[doc = #prepared_doc]
        #[derive(Debug, Clone, Copy, PartialEq)]
        #vis struct #prepared {
            values: [f64; #n_values],
        }

        impl #ident {
            /// Computes the parameter-only subexpressions of the equations of motion once,
            /// for integrators and other loops that evaluate the rates many times.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn prepare(&self) -> #prepared {
                #values_body
                #prepared { values: [#(#values),*] }
            }
        }

        impl #prepared {
            /// The same as the body's `rates`, with the parameter-only work done beforehand.
            #[allow(non_snake_case, unused_variables, clippy::all)]
            #[inline]
            pub fn rates(&self, state: &#state_ty) -> #rates_ty {
                #prepared_body
                #rates_ty { #( #unknown_idents: #prepared_outs ),* }
            }
        }

        impl ::tt_model::PreparedBody for #prepared {
            const DIM: usize = #dim;

            fn run_model<M: ::tt_model::simulate::Dynamics + ?Sized>(
                model: &M,
                y0: &[f64],
                options: &::tt_model::simulate::Options,
                observer: &mut dyn ::tt_model::simulate::Observer,
            ) -> ::core::result::Result<::tt_model::simulate::Outcome, ::tt_model::simulate::InputError> {
                // the solver for the dimension of this body's state alone
                ::tt_model::simulate::run_with_dimension::<M, #dim>(model, y0, options, observer)
            }

            #[inline]
            fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
                #write_rhs
            }

            fn rhs_batch(
                &self,
                states: &[f64],
                rates: &mut [f64],
            ) -> ::core::result::Result<usize, ::tt_model::batch::BatchError> {
                ::tt_model::batch::columns::<#dim>(states, rates, |y, dydt| {
                    ::tt_model::PreparedBody::rhs(self, y, dydt)
                })
            }
        }
    }
}
