//! The domain of the description: `domain(&self, state)`, the values of the
//! conditions under which the derived equations describe the body (positive
//! inside), and the conditions themselves for `impl ContactBody`.

use super::context::BodyContext;
use super::emitter::Emitter;
use proc_macro2::TokenStream;
use quote::quote;
use tt_symbolic::Condition;
use tt_symbolic::dag::Program;

/// The names of the conditions' outputs in a program.
pub(crate) fn output_names(n: usize) -> Vec<String> {
    (0..n).map(|i| format!("domain{i}")).collect()
}

/// `[DomainCondition { .. }, ...]` for the conditions of `d`.
pub(crate) fn conditions(conditions: &[Condition]) -> TokenStream {
    let items = conditions.iter().map(|c| {
        let (text, failure, strict) = (&c.text, &c.failure, c.strict);
        quote!(::tt_model::DomainCondition { text: #text, failure: #failure, strict: #strict })
    });
    quote!(&[#(#items),*])
}

/// `domain(&self, state) -> [f64; N]`.
pub(crate) fn domain_method(ctx: &BodyContext<'_>) -> TokenStream {
    let conditions = &ctx.d.model.domain;
    let n = conditions.len();
    let names = output_names(n);
    let functions: Vec<(&str, &tt_symbolic::Poly)> = names
        .iter()
        .map(String::as_str)
        .zip(conditions.iter().map(|c| &c.value))
        .collect();
    let program = Program::functions(ctx.d, &functions);
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let (body, outs) = Emitter::new(&program).emit(&refs);
    let state_ty = &ctx.state_ty;
    let texts: Vec<String> = conditions
        .iter()
        .map(|c| format!("- `{}`: else {}", c.text, c.failure))
        .collect();
    let doc = if texts.is_empty() {
        "The values of the conditions of the description's domain: this body has none.".to_string()
    } else {
        format!(
            "The values of the conditions of the description's domain, each positive inside it:\n\n{}",
            texts.join("\n")
        )
    };
    quote! {
        #[doc = #doc]
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn domain(&self, state: &#state_ty) -> [f64; #n] {
            #body
            [#(#outs),*]
        }
    }
}
