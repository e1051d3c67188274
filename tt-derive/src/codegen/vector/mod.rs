//! The vector form's items (state `L`, `e3`, `r'`, no coordinate singularity):
//! what their emitters share, and one emitter per group of items.

pub(crate) mod conversions;
pub(crate) mod functions;
pub(crate) mod prepared;
pub(crate) mod rates;
pub(crate) mod vector_form_impl;

use crate::parse::BodyInput;
use proc_macro2::Ident;
use quote::format_ident;
use tt_symbolic::dag::Program;
use tt_symbolic::{Derivation, VectorForm};

/// A body's vector form, as every emitter of its items reads it.
pub(crate) struct VectorContext<'a> {
    /// The struct's name.
    pub(crate) ident: &'a Ident,
    /// The struct's visibility, which the prepared type shares.
    pub(crate) vis: &'a syn::Visibility,
    /// The body's derivation (for the map from the Euler state).
    pub(crate) d: &'a Derivation,
    /// The vector form.
    pub(crate) v: &'a VectorForm,
    /// The program of the vector form's rates, g_n and `g_n_denominator`.
    pub(crate) rates: Program,
    /// The rates of the vector state's coordinates.
    pub(crate) rate_names: Vec<&'static str>,
    /// The program of the energy, the Jellett integral, omega x a and the inertia.
    pub(crate) functions: Program,
    /// The prepared type, `<Body>VectorPrepared`.
    pub(crate) prepared: Ident,
}

impl<'a> VectorContext<'a> {
    /// Builds the programs of the vector form `v` of the body `input`.
    pub(crate) fn new(input: &'a BodyInput<'_>, d: &'a Derivation, v: &'a VectorForm) -> Self {
        let rates = Program::vector_rates(v);
        let rate_names = v.rates.iter().map(|(c, _)| c.rate_name()).collect();
        let (i1, i3) = (&v.inertia.0, &v.inertia.1);
        let functions = Program::vector_functions(
            v,
            &[
                ("energy", &v.energy),
                ("jellett", &v.jellett),
                ("wxa_x", v.omega_cross_a.component(0)),
                ("wxa_y", v.omega_cross_a.component(1)),
                ("I1", i1),
                ("I3", i3),
            ],
        );
        VectorContext {
            ident: input.ident,
            vis: input.vis,
            d,
            v,
            rates,
            rate_names,
            functions,
            prepared: format_ident!("{}VectorPrepared", input.ident),
        }
    }

    /// The fields of `VectorRates`: the rates and `g_n`.
    pub(crate) fn with_g_n(&self) -> Vec<&'static str> {
        let mut names = self.rate_names.clone();
        names.push("g_n");
        names
    }

    /// The fields of `VectorRates`, as identifiers.
    pub(crate) fn rate_idents(&self) -> Vec<Ident> {
        self.with_g_n()
            .iter()
            .map(|n| format_ident!("{}", n))
            .collect()
    }
}
