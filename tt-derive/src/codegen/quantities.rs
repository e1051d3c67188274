//! The declared quantities: `name(&self, state)` and `name_rate(&self, state)`,
//! the value and its time derivative along the derived flow.

use super::context::state_types;
use super::emitter::Emitter;
use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use tt_symbolic::DerivedQuantity;
use tt_symbolic::dag::Program;
use tt_symbolic::{Derivation, Poly};

/// The doc of a quantity's value function and of its rate function.
fn docs(q: &DerivedQuantity) -> (String, String) {
    if q.conserved {
        (
            format!(
                "The declared quantity `{}`, proven conserved at compile time.",
                q.name
            ),
            format!(
                "The time derivative of `{}` along the flow: identically zero (kept for checks).",
                q.name
            ),
        )
    } else {
        (
            format!("The declared quantity `{}`.", q.name),
            format!(
                "The time derivative of `{}` along the derived flow.",
                q.name
            ),
        )
    }
}

/// The two methods of each quantity, in the order of `quantities`.
pub(crate) fn quantity_methods(d: &Derivation, quantities: &[DerivedQuantity]) -> TokenStream {
    let (state_ty, _) = state_types(d);
    let values: Vec<(&str, &Poly)> = quantities
        .iter()
        .map(|q| (q.name.as_str(), &q.value))
        .collect();
    let rates: Vec<(&str, &Poly)> = quantities
        .iter()
        .map(|q| (q.name.as_str(), &q.rate))
        .collect();
    let value_program = Program::functions(d, &values);
    let rate_program = Program::rates_of(d, &rates);
    let ve = Emitter::new(&value_program);
    let re = Emitter::new(&rate_program);
    let mut items = TokenStream::new();
    for q in quantities {
        let (vb, vo) = ve.emit_one(q.name.as_str());
        let (rb, ro) = re.emit_one(q.name.as_str());
        let name = format_ident!("{}", q.name);
        let rate_name = format_ident!("{}_rate", q.name);
        let (doc, rate_doc) = docs(q);
        items.extend(quote! {
            #[doc = #doc]
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn #name(&self, state: &#state_ty) -> f64 {
                #vb
                #vo
            }

            #[doc = #rate_doc]
            #[allow(non_snake_case, unused_variables, clippy::all)]
            pub fn #rate_name(&self, state: &#state_ty) -> f64 {
                #rb
                #ro
            }
        });
    }
    items
}
