//! The equations of motion as methods of the body: `rates`, its `jacobian`,
//! `g_n` and `g_n_denominator`, and the first-order right-hand side built on `rates`.

use super::context::BodyContext;
use super::emitter::{Emitter, jacobian};
use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};
use tt_symbolic::Var;

/// `rates(&self, state)`: the highest derivatives and the normal force, with
/// the order of the solved blocks and the operation count in its doc.
pub(crate) fn rates_method(ctx: &BodyContext<'_>) -> TokenStream {
    let (state_ty, rates_ty) = (&ctx.state_ty, &ctx.rates_ty);
    let d = ctx.d;
    let unknown_refs = ctx.unknown_refs();
    let unknown_idents = ctx.unknown_idents();
    let (rates_body, rates_outs) = Emitter::new(&ctx.rates).emit(&unknown_refs);
    let ops = ctx.rates.operation_count(&unknown_refs);
    let blocks: Vec<String> = d
        .solution
        .blocks
        .iter()
        .map(|b| {
            let us: Vec<String> = b
                .unknowns
                .iter()
                .map(|&u| d.solution.unknowns[u].to_string())
                .collect();
            format!("({})", us.join(", "))
        })
        .collect();
    let rates_doc = format!(
        "The highest derivatives and the normal force at `state`, derived at compile time from the \
         Newton-Euler equations: solved block by block in the order {}, {ops} arithmetic operations \
         after common subexpressions are shared. In the Euler-angle form the result is singular where \
         sin(theta) = 0.",
        blocks.join(" -> ")
    );
    quote! {
        #[doc = #rates_doc]
        #[allow(non_snake_case, unused_variables, clippy::all)]
        #[inline]
        pub fn rates(&self, state: &#state_ty) -> #rates_ty {
            #rates_body
            #rates_ty { #( #unknown_idents: #rates_outs ),* }
        }
    }
}

/// `jacobian(&self, state)`: the Jacobian of the first-order right-hand side,
/// by differentiating the rates program.
pub(crate) fn jacobian_method(ctx: &BodyContext<'_>) -> TokenStream {
    let state_ty = &ctx.state_ty;
    let inputs: Vec<Var> = std::iter::once(Var::Theta)
        .chain(ctx.d.coords.iter().map(|&c| Var::State(c)))
        .collect();
    let (jacobian_body, jacobian_outs) = jacobian(&ctx.rates, &ctx.coordinate_rates, &inputs);
    let n_state = inputs.len();
    let jacobian_len = n_state * n_state;
    // row 0 is d(theta)/dt = theta_dot
    let jacobian_slots = n_state..jacobian_len;
    quote! {
        /// The Jacobian of the first-order right-hand side at `state`, row-major
        /// (`[i * n + j]` = d(dy_i/dt)/dy_j), derived by differentiating the generated
        /// program (forward mode on its shared subexpressions).
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn jacobian(&self, state: &#state_ty) -> [f64; #jacobian_len] {
            #jacobian_body
            let mut jac = [0.0f64; #jacobian_len];
            jac[1] = 1.0;
            #( jac[#jacobian_slots] = #jacobian_outs; )*
            jac
        }
    }
}

/// `g_n(&self, state)`, `g_n_denominator(&self, state)` and both at once.
pub(crate) fn normal_force_methods(ctx: &BodyContext<'_>) -> TokenStream {
    let state_ty = &ctx.state_ty;
    let emitter = Emitter::new(&ctx.rates);
    let (gn_body, gn_out) = emitter.emit_one("g_n");
    let (den_body, den_out) = emitter.emit_one("g_n_denominator");
    let (both_body, both_outs) = emitter.emit(&["g_n", "g_n_denominator"]);
    quote! {
        /// The normal force `g_n` at `state`, from the contact constraint
        /// `ez . (s + a) = 0` differentiated twice.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        #[inline]
        pub fn g_n(&self, state: &#state_ty) -> f64 {
            #gn_body
            #gn_out
        }

        /// The denominator of `g_n` (the determinant of the block of the linear system
        /// that determines it): where it vanishes the model is not defined.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        #[inline]
        pub fn g_n_denominator(&self, state: &#state_ty) -> f64 {
            #den_body
            #den_out
        }

        /// `g_n` and its denominator at `state`, their common terms computed once.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        #[inline]
        pub fn g_n_and_denominator(&self, state: &#state_ty) -> (f64, f64) {
            #both_body
            (#(#both_outs),*)
        }
    }
}

/// The body of an `rhs(&self, y, dydt)`: the first-order right-hand side
/// written out of `self.rates`, the same for the body and its prepared form.
pub(crate) fn write_rhs(ctx: &BodyContext<'_>) -> TokenStream {
    let state_ty = &ctx.state_ty;
    let dim = ctx.dim();
    let derivative_idents: Vec<Ident> = ctx
        .coordinate_rates
        .iter()
        .map(|n| format_ident!("{}", n))
        .collect();
    let derivative_slots = 1..(1 + derivative_idents.len());
    quote! {
        let state = <#state_ty>::from_slice(y);
        let r = self.rates(&state);
        let dydt: &mut [f64; #dim] = match dydt.try_into() {
            ::core::result::Result::Ok(d) => d,
            ::core::result::Result::Err(_) => {
                panic!("dydt has {} entries; this body's state has {}", dydt.len(), #dim)
            }
        };
        dydt[0] = state.theta_dot;
        #( dydt[#derivative_slots] = r.#derivative_idents; )*
    }
}
