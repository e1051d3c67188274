//! Entries to a derived body: the entries' expressions converted for the
//! engine, the description assembled and derived ([`tt_symbolic::DerivedBody`]),
//! every error of the engine mapped back to the token it is about.

use crate::convert::{self, Locations};
use crate::entry::AttrEntry;
use quote::ToTokens;
use syn::Ident;
use tt_symbolic::Entry;
use tt_symbolic::{DerivedBody, Description};

/// All the errors as one (syn's errors carry several).
pub fn combine(errors: impl IntoIterator<Item = syn::Error>) -> Option<syn::Error> {
    errors.into_iter().reduce(|mut a, b| {
        a.combine(b);
        a
    })
}

/// The key of the derivation's budget, `budget = N` (docs/engine.md).
pub const BUDGET_KEY: &str = "budget";

/// The budget an entry `budget = N` gives: a whole number of units, at least 1.
fn budget(entry: &AttrEntry) -> syn::Result<u64> {
    let bad = || {
        syn::Error::new_spanned(
            &entry.value,
            format!(
                "the budget is a whole number of units of work, such as budget = 500_000_000 \
                 (the default is {}; docs/engine.md)",
                tt_symbolic::budget::DEFAULT
            ),
        )
    };
    let syn::Expr::Lit(syn::ExprLit { lit, .. }) = &entry.value else {
        return Err(bad());
    };
    let value = match lit {
        syn::Lit::Int(i) => i.base10_parse::<u64>().ok(),
        syn::Lit::Float(f) => f
            .base10_parse::<f64>()
            .ok()
            .filter(|x| x.fract() == 0.0 && *x < 1e19)
            .map(|x| x as u64),
        _ => None,
    };
    value.filter(|n| *n >= 1).ok_or_else(bad)
}

/// The engine's errors at the tokens they are about; those about the whole
/// description at `whole`.
fn to_syn(errors: &[tt_symbolic::Error], locs: &Locations, whole: &dyn ToTokens) -> syn::Error {
    combine(
        errors
            .iter()
            .map(|err| match err.loc.and_then(|l| locs.tokens(l)) {
                Some(tokens) => syn::Error::new_spanned(tokens, &err.message),
                None => syn::Error::new_spanned(whole, &err.message),
            }),
    )
    .unwrap_or_else(|| syn::Error::new_spanned(whole, "invalid description"))
}

/// The error for an entry of body files only (`init`, `parameters`), which
/// reaches the derivation only from `#[body(...)]`: a body file reads them
/// itself.
fn file_only(entry: &AttrEntry) -> Option<syn::Error> {
    let message = match entry.key.to_string().as_str() {
        "init" => {
            "`init` belongs to body files (docs/body-files.md), not to #[body(...)]: \
             a compiled body's initial state is given when it is run \
             (`tt simulate --init theta=1.4`, or the state passed to the integrator)"
        }
        "parameters" => {
            "`parameters` belongs to body files (docs/body-files.md), not to #[body(...)]: \
             a derived body's parameters are the struct's f64 fields"
        }
        _ => return None,
    };
    Some(syn::Error::new_spanned(&entry.key, message))
}

/// Derives the body `name` with the parameters `params` from `entries`, the
/// one path of both the derive and body files. `whole` is what errors about
/// the description as a whole point at. The derivation runs within the
/// budget of the entry `budget = N`, or [`tt_symbolic::budget::DEFAULT`].
pub fn derive(
    name: &str,
    params: &[&Ident],
    entries: &[AttrEntry],
    whole: &dyn ToTokens,
) -> syn::Result<DerivedBody> {
    derive_counted(name, params, entries, whole).map(|(body, _)| body)
}

/// [`derive()`], with the units of the budget the derivation used.
pub fn derive_counted(
    name: &str,
    params: &[&Ident],
    entries: &[AttrEntry],
    whole: &dyn ToTokens,
) -> syn::Result<(DerivedBody, u64)> {
    let mut errors: Vec<syn::Error> = params
        .iter()
        .filter_map(|p| crate::reserved_name(p))
        .collect();
    let mut locs = Locations::default();
    let whole_loc = locs.add(whole);
    let mut converted = Vec::new();
    let mut budget_entry: Option<&AttrEntry> = None;
    let mut limit = tt_symbolic::budget::DEFAULT;
    for entry in entries {
        if let Some(e) = file_only(entry) {
            errors.push(e);
            continue;
        }
        if entry.key == BUDGET_KEY {
            if let Some(first) = budget_entry {
                let mut e = syn::Error::new_spanned(&entry.key, "`budget` is given twice");
                e.combine(syn::Error::new_spanned(&first.key, "first given here"));
                errors.push(e);
            }
            budget_entry = Some(entry);
            match budget(entry) {
                Ok(n) => limit = n,
                Err(e) => errors.push(e),
            }
            continue;
        }
        let key_loc = locs.add(&entry.key);
        match convert::expr(&entry.value, &mut locs) {
            Ok(value) => converted.push(Entry {
                key: entry.key.to_string(),
                key_loc,
                value,
            }),
            Err(e) => errors.push(e),
        }
    }
    if let Some(e) = combine(errors) {
        return Err(e);
    }
    let params: Vec<String> = params.iter().map(|f| f.to_string()).collect();
    let description = Description::from_entries(name, params, converted, whole_loc)
        .map_err(|errs| to_syn(&errs, &locs, whole))?;
    DerivedBody::derive_within(description, limit).map_err(|errs| to_syn(&errs, &locs, whole))
}
