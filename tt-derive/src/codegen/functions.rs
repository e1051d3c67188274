//! The body's functions of the state: `energy`, its time derivative
//! `energy_rate`, and the Jellett integral `jellett`.

use super::context::BodyContext;
use super::emitter::Emitter;
use proc_macro2::TokenStream;
use quote::quote;
use tt_symbolic::dag::Program;

/// `energy_rate(&self, state)` and `energy(&self, state)`, or nothing where the
/// description declares a quantity `energy`. The error is a `compile_error!`
/// where the engine cannot differentiate the energy along the flow.
pub(crate) fn energy_methods(ctx: &BodyContext<'_>) -> Result<TokenStream, TokenStream> {
    if ctx.declared("energy") {
        return Ok(quote!());
    }
    let d = ctx.d;
    let state_ty = &ctx.state_ty;
    let rate = match tt_symbolic::time_derivative(&d.energy, &d.model) {
        Ok(rate) => rate,
        Err(e) => {
            let message = e.message;
            return Err(quote!(::core::compile_error!(#message);));
        }
    };
    let rate_program = Program::rates_of(d, &[("energy_rate", &rate)]);
    let (rate_body, rate_out) = Emitter::new(&rate_program).emit_one("energy_rate");
    let (energy_body, energy_out) = Emitter::new(&ctx.functions).emit_one("energy");
    Ok(quote! {
        /// The time derivative of the total energy along the derived flow (for a
        /// friction law F_f it is F_f . v_A).
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn energy_rate(&self, state: &#state_ty) -> f64 {
            #rate_body
            #rate_out
        }

        /// The total energy `E = 1/2 m |s'|^2 + 1/2 omega . L + m g s . ez`, with the
        /// height of the centre of mass `s . ez = -a . ez` from the contact constraint.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        #[inline]
        pub fn energy(&self, state: &#state_ty) -> f64 {
            #energy_body
            #energy_out
        }
    })
}

/// `jellett(&self, state)`, where the body has a Jellett integral and the
/// description declares no quantity `jellett`.
pub(crate) fn jellett_method(ctx: &BodyContext<'_>) -> TokenStream {
    if ctx.d.jellett.is_none() || ctx.declared("jellett") {
        return quote!();
    }
    let state_ty = &ctx.state_ty;
    let (jb, jo) = Emitter::new(&ctx.functions).emit_one("jellett");
    quote! {
        /// The Jellett integral `lambda = -L . a`, conserved along the motion (the
        /// macro proved `d lambda/dt = 0` along the derived flow at compile time).
        #[allow(non_snake_case, unused_variables, clippy::all)]
        #[inline]
        pub fn jellett(&self, state: &#state_ty) -> f64 {
            #jb
            #jo
        }
    }
}
