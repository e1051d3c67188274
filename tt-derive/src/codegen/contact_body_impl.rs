//! `impl ContactBody for Body`: the names of the parameters, state, rates and
//! outputs, construction from parameter values, the slice-based evaluations
//! and the description text, with a compile-time check of the state's length.

use super::context::BodyContext;
use super::rates::write_rhs;
use proc_macro2::TokenStream;
use quote::quote;

/// `impl ContactBody` and the assertion that the state type has the body's length.
pub(crate) fn contact_body_impl(ctx: &BodyContext<'_>) -> TokenStream {
    let (ident, prepared, state_ty) = (ctx.ident, &ctx.prepared, &ctx.state_ty);
    let d = ctx.d;
    let fields = ctx.fields;
    let field_names: Vec<String> = fields.iter().map(|f| f.to_string()).collect();
    let n_params = fields.len();
    let indices: Vec<usize> = (0..n_params).collect();
    let state_names = d.state_names();
    let dim = state_names.len();
    let rate_names: Vec<String> = std::iter::once("theta_dot".to_string())
        .chain(ctx.coordinate_rates.iter().map(|n| n.to_string()))
        .collect();
    let mut output_names: Vec<String> = ctx.unknown_names.clone();
    output_names.push("energy".into());
    if d.jellett.is_some() {
        output_names.push("jellett".into());
    }
    // the declared quantities (the tippe top's Routh function and rolling
    // energy), after the unknowns, the energy and the Jellett integral
    let quantity_names: Vec<String> = ctx
        .description
        .quantities
        .iter()
        .map(|q| q.name.clone())
        .filter(|name| !output_names.contains(name))
        .collect();
    let quantity_slots = output_names.len()..output_names.len() + quantity_names.len();
    let quantity_idents: Vec<proc_macro2::Ident> = quantity_names
        .iter()
        .map(|n| quote::format_ident!("{}", n))
        .collect();
    output_names.extend(quantity_names);
    let output_count = output_names.len();
    let unknown_idents = ctx.unknown_idents();
    let output_slots = 0..unknown_idents.len();
    let energy_slot = unknown_idents.len();
    let jellett_out = if d.jellett.is_some() {
        let slot = energy_slot + 1;
        quote!(out[#slot] = self.jellett(&state);)
    } else {
        quote!()
    };
    let write_rhs = write_rhs(ctx);
    let text = ctx.description.to_string();
    let domain = super::domain::conditions(&d.model.domain);
    quote! {
        impl ::tt_model::ContactBody for #ident {
            type Prepared = #prepared;

            fn prepare(&self) -> #prepared {
                #ident::prepare(self)
            }

            const PARAMETERS: &'static [&'static str] = &[#(#field_names),*];
            const STATE: &'static [&'static str] = &[#(#state_names),*];
            const RATES: &'static [&'static str] = &[#(#rate_names),*];
            const OUTPUTS: &'static [&'static str] = &[#(#output_names),*];

            fn from_parameters(values: &[f64]) -> ::core::result::Result<Self, ::tt_model::ParameterError> {
                if values.len() != #n_params {
                    return ::core::result::Result::Err(::tt_model::ParameterError::WrongCount {
                        expected: #n_params,
                        got: values.len(),
                    });
                }
                let body = Self { #( #fields: values[#indices] ),* };
                body.validate()?;
                ::core::result::Result::Ok(body)
            }

            fn from_parameters_unchecked(values: &[f64]) -> ::core::result::Result<Self, ::tt_model::ParameterError> {
                if values.len() != #n_params {
                    return ::core::result::Result::Err(::tt_model::ParameterError::WrongCount {
                        expected: #n_params,
                        got: values.len(),
                    });
                }
                ::core::result::Result::Ok(Self { #( #fields: values[#indices] ),* })
            }

            fn parameters(&self) -> ::std::vec::Vec<f64> {
                ::std::vec![#( self.#fields ),*]
            }

            #[inline]
            fn rhs(&self, y: &[f64], dydt: &mut [f64]) {
                #write_rhs
            }

            fn jacobian(&self, y: &[f64], jac: &mut [f64]) -> bool {
                let j = #ident::jacobian(self, &<#state_ty>::from_slice(y));
                jac.copy_from_slice(&j);
                true
            }

            fn outputs(&self, y: &[f64], out: &mut [f64]) {
                debug_assert_eq!(out.len(), #output_count);
                let state = <#state_ty>::from_slice(y);
                let r = self.rates(&state);
                #( out[#output_slots] = r.#unknown_idents; )*
                out[#energy_slot] = self.energy(&state);
                #jellett_out
                #( out[#quantity_slots] = self.#quantity_idents(&state); )*
            }

            #[inline]
            fn normal_force(&self, y: &[f64]) -> f64 {
                self.g_n(&<#state_ty>::from_slice(y))
            }

            #[inline]
            fn normal_force_denominator(&self, y: &[f64]) -> f64 {
                self.g_n_denominator(&<#state_ty>::from_slice(y))
            }

            #[inline]
            fn normal_force_and_denominator(&self, y: &[f64]) -> (f64, f64) {
                self.g_n_and_denominator(&<#state_ty>::from_slice(y))
            }

            #[inline]
            fn total_energy(&self, y: &[f64]) -> f64 {
                self.energy(&<#state_ty>::from_slice(y))
            }

            fn description() -> &'static str {
                #text
            }

            const DOMAIN: &'static [::tt_model::DomainCondition] = #domain;

            fn domain(&self, y: &[f64], out: &mut [f64]) {
                out.copy_from_slice(&#ident::domain(self, &<#state_ty>::from_slice(y)));
            }
        }

        const _: () = {
            // the state has as many coordinates as the body's state type
            assert!(<#state_ty>::DIM == #dim);
        };
    }
}
