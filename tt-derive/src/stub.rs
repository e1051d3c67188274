//! Stub items for a description that failed: the compile errors come with
//! items of the signatures the derive would have generated, so that code using
//! the body (`TippeTop::rates`, `impl ContactBody`, ...) gives no follow-on
//! errors that bury the real one. The stubs never run: the crate does not
//! compile while the errors stand.

use crate::parse::{AttrEntry, attr_entries};
use proc_macro2::TokenStream;
use quote::{format_ident, quote};
use syn::{DeriveInput, Expr};

/// The kind of state the failed description most likely has, read from its raw entries.
#[derive(Clone, Copy, PartialEq)]
enum StateKind {
    Spatial,
    Planar,
    Rolling,
}

fn is_call_or_path(expr: &Expr, name: &str) -> bool {
    match expr {
        Expr::Path(p) => p.path.is_ident(name),
        Expr::Call(c) => matches!(&*c.func, Expr::Path(p) if p.path.is_ident(name)),
        _ => false,
    }
}

fn state_kind(entries: &[AttrEntry]) -> StateKind {
    let value = |key: &str| entries.iter().find(|e| e.key == key).map(|e| &e.value);
    if value("motion").is_some_and(|v| is_call_or_path(v, "planar")) {
        StateKind::Planar
    } else if value("friction").is_some_and(|v| is_call_or_path(v, "rolling")) {
        StateKind::Rolling
    } else {
        StateKind::Spatial
    }
}

/// The names declared in `quantities = (...)` and `conserved = (...)`.
fn declared_names(entries: &[AttrEntry]) -> Vec<syn::Ident> {
    let mut names = Vec::new();
    for entry in entries
        .iter()
        .filter(|e| e.key == "quantities" || e.key == "conserved")
    {
        let items: Vec<&Expr> = match &entry.value {
            Expr::Tuple(t) => t.elems.iter().collect(),
            Expr::Paren(p) => vec![&*p.expr],
            other => vec![other],
        };
        for item in items {
            if let Expr::Assign(a) = item
                && let Expr::Path(p) = &*a.left
                && let Some(id) = p.path.get_ident()
            {
                names.push(id.clone());
            }
        }
    }
    names
}

/// The entries of the first `#[body(...)]` attribute, or none where it does not parse.
fn raw_entries(input: &DeriveInput) -> Vec<AttrEntry> {
    input
        .attrs
        .iter()
        .find(|a| a.path().is_ident("body"))
        .and_then(|a| attr_entries(a).ok())
        .unwrap_or_default()
}

/// The stub items for `input`.
pub fn items(input: &DeriveInput) -> TokenStream {
    let entries = &raw_entries(input);
    if !input.generics.params.is_empty() {
        // a generic body is itself the error; stubs would need its bounds
        return TokenStream::new();
    }
    let ident = &input.ident;
    let vis = &input.vis;
    let kind = state_kind(entries);
    let (state_ty, rates_ty, n_state) = match kind {
        StateKind::Planar => (
            quote!(::tt_model::PlanarState),
            quote!(::tt_model::PlanarRates),
            3usize,
        ),
        StateKind::Rolling => (
            quote!(::tt_model::RollingState),
            quote!(::tt_model::RollingRates),
            4,
        ),
        StateKind::Spatial => (
            quote!(::tt_model::EulerState),
            quote!(::tt_model::EulerRates),
            6,
        ),
    };
    let jacobian_len = n_state * n_state;
    let prepared = format_ident!("{}Prepared", ident);
    let never = quote!(::core::unreachable!(
        "a stub of a body whose description has errors"
    ));
    let generated = ["energy", "energy_rate", "jellett", "g_n", "g_n_denominator"];
    let mut scalar_fns: Vec<syn::Ident> =
        generated.iter().map(|n| format_ident!("{}", n)).collect();
    // the other stub methods: a declared quantity that takes one of their names is
    // an error already reported, and must not make a duplicate definition
    let fixed = [
        "rates",
        "jacobian",
        "validate",
        "prepare",
        "vector_rates",
        "vector_jacobian",
        "vector_g_n",
        "vector_g_n_denominator",
        "vector_g_n_and_denominator",
        "g_n_and_denominator",
        "vector_energy",
        "vector_jellett",
        "to_vector_state",
        "to_euler_state",
        "prepare_vector",
        "domain",
        "vector_domain",
    ];
    for name in declared_names(entries) {
        let rate = format_ident!("{}_rate", name);
        for id in [name, rate] {
            if !scalar_fns.contains(&id) && !fixed.iter().any(|f| id == f) {
                scalar_fns.push(id);
            }
        }
    }
    let vector = if kind != StateKind::Planar {
        let vector_prepared = format_ident!("{}VectorPrepared", ident);
        quote! {
            #[doc(hidden)]
            #[allow(missing_docs, dead_code)]
            #vis struct #vector_prepared;

            #[allow(missing_docs, dead_code, unused_variables, clippy::all)]
            impl #vector_prepared {
                pub fn vector_rates(&self, state: &::tt_model::VectorState) -> ::tt_model::VectorRates { #never }
            }

            #[allow(unused_variables)]
            impl ::tt_model::PreparedBody for #vector_prepared {
                const DIM: usize = 8;
                fn rhs(&self, y: &[f64], dydt: &mut [f64]) { #never }
            }

            #[allow(missing_docs, dead_code, unused_variables, clippy::all)]
            impl #ident {
                pub fn vector_rates(&self, state: &::tt_model::VectorState) -> ::tt_model::VectorRates { #never }
                pub fn vector_jacobian(&self, state: &::tt_model::VectorState) -> [f64; 64] { #never }
                pub fn vector_g_n(&self, state: &::tt_model::VectorState) -> f64 { #never }
                pub fn vector_g_n_denominator(&self, state: &::tt_model::VectorState) -> f64 { #never }
                pub fn vector_energy(&self, state: &::tt_model::VectorState) -> f64 { #never }
                pub fn vector_jellett(&self, state: &::tt_model::VectorState) -> f64 { #never }
                pub fn to_vector_state(&self, state: &#state_ty) -> ::tt_model::VectorState { #never }
                pub fn to_euler_state(&self, state: &::tt_model::VectorState) -> ::tt_model::EulerState { #never }
                pub fn prepare_vector(&self) -> #vector_prepared { #never }
                pub fn vector_domain(&self, state: &::tt_model::VectorState) -> ::std::vec::Vec<f64> { #never }
            }

            #[allow(unused_variables)]
            impl ::tt_model::VectorForm for #ident {
                type VectorPrepared = #vector_prepared;
                fn prepare_vector(&self) -> #vector_prepared { #never }
                fn vector_rhs(&self, y: &[f64], dydt: &mut [f64]) { #never }
                fn vector_jacobian(&self, y: &[f64], jac: &mut [f64]) { #never }
                fn vector_normal_force(&self, y: &[f64]) -> f64 { #never }
                fn vector_normal_force_denominator(&self, y: &[f64]) -> f64 { #never }
                fn vector_total_energy(&self, y: &[f64]) -> f64 { #never }
                fn vector_jellett_integral(&self, y: &[f64]) -> f64 { #never }
                fn euler_to_vector(&self, euler: &[f64]) -> [f64; 8] { #never }
                fn vector_to_euler(&self, y: &[f64]) -> [f64; 6] { #never }
            }
        }
    } else {
        TokenStream::new()
    };
    quote! {
        #[doc(hidden)]
        #[allow(missing_docs, dead_code)]
        #vis struct #prepared;

        #[allow(missing_docs, dead_code, unused_variables, clippy::all)]
        impl #prepared {
            pub fn rates(&self, state: &#state_ty) -> #rates_ty { #never }
        }

        #[allow(unused_variables)]
        impl ::tt_model::PreparedBody for #prepared {
            const DIM: usize = 0;
            fn rhs(&self, y: &[f64], dydt: &mut [f64]) { #never }
        }

        #[allow(missing_docs, dead_code, unused_variables, clippy::all)]
        impl #ident {
            pub fn rates(&self, state: &#state_ty) -> #rates_ty { #never }
            pub fn jacobian(&self, state: &#state_ty) -> [f64; #jacobian_len] { #never }
            pub fn validate(&self) -> ::core::result::Result<(), ::tt_model::ParameterError> { #never }
            pub fn domain(&self, state: &#state_ty) -> ::std::vec::Vec<f64> { #never }
            pub fn prepare(&self) -> #prepared { #never }
            #( pub fn #scalar_fns(&self, state: &#state_ty) -> f64 { #never } )*
        }

        #[allow(unused_variables)]
        impl ::tt_model::ContactBody for #ident {
            type Prepared = #prepared;
            const PARAMETERS: &'static [&'static str] = &[];
            const STATE: &'static [&'static str] = &[];
            const RATES: &'static [&'static str] = &[];
            const OUTPUTS: &'static [&'static str] = &[];
            fn from_parameters(values: &[f64]) -> ::core::result::Result<Self, ::tt_model::ParameterError> { #never }
            fn from_parameters_unchecked(values: &[f64]) -> ::core::result::Result<Self, ::tt_model::ParameterError> { #never }
            fn parameters(&self) -> ::std::vec::Vec<f64> { #never }
            fn prepare(&self) -> #prepared { #never }
            fn rhs(&self, y: &[f64], dydt: &mut [f64]) { #never }
            fn outputs(&self, y: &[f64], out: &mut [f64]) { #never }
            fn normal_force(&self, y: &[f64]) -> f64 { #never }
            fn normal_force_denominator(&self, y: &[f64]) -> f64 { #never }
            fn total_energy(&self, y: &[f64]) -> f64 { #never }
            fn description() -> &'static str { #never }
        }

        #vector
    }
}
