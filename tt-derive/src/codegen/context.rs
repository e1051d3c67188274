//! What the emitters of a body's items share: its names, its state and rates
//! types, and the programs of its derivation, built once.

use crate::parse::BodyInput;
use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};
use tt_symbolic::dag::Program;
use tt_symbolic::{Derivation, Description, Motion, Poly};

/// The `tt_model` state type of a derivation's bodies, and its rates type.
pub(crate) fn state_types(d: &Derivation) -> (TokenStream, TokenStream) {
    match (d.model.motion == Motion::Planar, d.model.rolling) {
        (true, _) => (
            quote!(::tt_model::PlanarState),
            quote!(::tt_model::PlanarRates),
        ),
        (false, true) => (
            quote!(::tt_model::RollingState),
            quote!(::tt_model::RollingRates),
        ),
        (false, false) => (
            quote!(::tt_model::EulerState),
            quote!(::tt_model::EulerRates),
        ),
    }
}

/// A body and its derivation, as every emitter of its items reads them.
pub(crate) struct BodyContext<'a> {
    /// The struct's name.
    pub(crate) ident: &'a Ident,
    /// The struct's visibility, which the prepared type shares.
    pub(crate) vis: &'a syn::Visibility,
    /// The parameter fields, in order.
    pub(crate) fields: &'a [&'a Ident],
    /// The description the body was derived from.
    pub(crate) description: &'a Description,
    /// The derivation.
    pub(crate) d: &'a Derivation,
    /// The body's state type.
    pub(crate) state_ty: TokenStream,
    /// The body's rates type.
    pub(crate) rates_ty: TokenStream,
    /// The program of the unknowns (the rates, g_n, ...) and `g_n_denominator`.
    pub(crate) rates: Program,
    /// The program of the energy and, if the body has one, the Jellett integral.
    pub(crate) functions: Program,
    /// The rates of the state's velocity coordinates (not g_n, nor a rolling
    /// body's contact force).
    pub(crate) coordinate_rates: Vec<&'static str>,
    /// The fields of the rates type: the outputs of the rates program but
    /// `g_n_denominator`.
    pub(crate) unknown_names: Vec<String>,
    /// The prepared type, `<Body>Prepared`.
    pub(crate) prepared: Ident,
}

impl<'a> BodyContext<'a> {
    /// Builds the programs of the derivation `d` of the body `input`.
    pub(crate) fn new(
        input: &'a BodyInput<'_>,
        description: &'a Description,
        d: &'a Derivation,
    ) -> Self {
        let rates = Program::rates(d);
        let mut functions: Vec<(&str, &Poly)> = vec![("energy", &d.energy)];
        if let Some(j) = &d.jellett {
            functions.push(("jellett", j));
        }
        let functions = Program::functions(d, &functions);
        let (state_ty, rates_ty) = state_types(d);
        let coordinate_rates = d.coords.iter().map(|c| c.rate_name()).collect();
        let unknown_names = rates
            .outputs
            .iter()
            .map(|(n, _)| n.clone())
            .filter(|n| n != "g_n_denominator")
            .collect();
        BodyContext {
            ident: input.ident,
            vis: input.vis,
            fields: &input.fields,
            description,
            d,
            state_ty,
            rates_ty,
            rates,
            functions,
            coordinate_rates,
            unknown_names,
            prepared: format_ident!("{}Prepared", input.ident),
        }
    }

    /// Whether the description declares a quantity `name`, which then replaces
    /// the generated function of that name.
    pub(crate) fn declared(&self, name: &str) -> bool {
        self.description.quantities.iter().any(|q| q.name == name)
    }

    /// The fields of the rates type, as the names of the program's outputs.
    pub(crate) fn unknown_refs(&self) -> Vec<&str> {
        self.unknown_names.iter().map(String::as_str).collect()
    }

    /// The fields of the rates type, as identifiers.
    pub(crate) fn unknown_idents(&self) -> Vec<Ident> {
        self.unknown_names
            .iter()
            .map(|n| format_ident!("{}", n))
            .collect()
    }

    /// The length of the state.
    pub(crate) fn dim(&self) -> usize {
        self.d.state_names().len()
    }
}
