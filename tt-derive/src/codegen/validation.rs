//! `validate(&self)`: every parameter finite, and the rules on the parameter
//! values, each failure a `tt_model::ParameterError`.

use super::context::BodyContext;
use super::emitter::Emitter;
use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use tt_symbolic::Poly;
use tt_symbolic::dag::Program;
use tt_symbolic::expr::CmpOp;

/// One block per rule of the model: its two sides computed from the
/// parameters, and a `ParameterError::Invalid` return where it does not hold.
fn rule_checks(ctx: &BodyContext<'_>) -> TokenStream {
    let d = ctx.d;
    let rule_polys: Vec<(String, &Poly)> = d
        .model
        .rules
        .iter()
        .enumerate()
        .flat_map(|(i, r)| [(format!("l{i}"), &r.lhs), (format!("r{i}"), &r.rhs)])
        .collect();
    let rule_refs: Vec<(&str, &Poly)> = rule_polys.iter().map(|(n, p)| (n.as_str(), *p)).collect();
    let rule_program = Program::functions(d, &rule_refs);
    let rule_emitter = Emitter::new(&rule_program);
    let mut checks = TokenStream::new();
    for (i, r) in d.model.rules.iter().enumerate() {
        let (body, outs) = rule_emitter.emit(&[format!("l{i}").as_str(), format!("r{i}").as_str()]);
        let (l, rr) = (&outs[0], &outs[1]);
        let holds = match r.op {
            CmpOp::Lt => quote!(#l < #rr),
            CmpOp::Le => quote!(#l <= #rr),
            CmpOp::Gt => quote!(#l > #rr),
            CmpOp::Ge => quote!(#l >= #rr),
        };
        let subject = &r.subject;
        let value = if d.model.params.contains(subject) {
            let id = format_ident!("{}", subject);
            quote!(self.#id)
        } else {
            quote!(::core::f64::NAN)
        };
        let rule = &r.text;
        checks.extend(quote! {
            {
                #body
                if !(#holds) {
                    return ::core::result::Result::Err(::tt_model::ParameterError::Invalid {
                        parameter: #subject,
                        value: #value,
                        rule: #rule,
                    });
                }
            }
        });
    }
    checks
}

/// `validate(&self)`, which `from_parameters` calls.
pub(crate) fn validate_method(ctx: &BodyContext<'_>) -> TokenStream {
    let fields = ctx.fields;
    let field_names: Vec<String> = fields.iter().map(|f| f.to_string()).collect();
    let rule_checks = rule_checks(ctx);
    quote! {
        /// Checks the parameter values: every one finite, and the rules the physics
        /// implies or the description requires (positive mass, gravity and moments of
        /// inertia, I3 <= 2 I1, non-negative friction, ...). `from_parameters` calls it.
        #[allow(non_snake_case, unused_variables, clippy::all)]
        pub fn validate(&self) -> ::core::result::Result<(), ::tt_model::ParameterError> {
            #( if !self.#fields.is_finite() {
                return ::core::result::Result::Err(::tt_model::ParameterError::NotFinite {
                    parameter: #field_names,
                    value: self.#fields,
                });
            } )*
            #rule_checks
            ::core::result::Result::Ok(())
        }
    }
}
