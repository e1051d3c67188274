//! The expansion: input -> description -> engine -> generated items, with
//! every error mapped back to the user's tokens.

use crate::codegen;
use crate::convert::{self, Locations};
use crate::parse;
use proc_macro2::TokenStream;
use syn::DeriveInput;
use tt_symbolic::description::Entry;
use tt_symbolic::{Derivation, Description, VectorForm};

fn to_syn(err: &tt_symbolic::Error, locs: &Locations, whole: &syn::Attribute) -> syn::Error {
    match err.loc.and_then(|l| locs.tokens(l)) {
        Some(tokens) => syn::Error::new_spanned(tokens, &err.message),
        None => syn::Error::new_spanned(whole, &err.message),
    }
}

fn combine(errors: impl IntoIterator<Item = syn::Error>) -> Option<syn::Error> {
    errors.into_iter().reduce(|mut a, b| {
        a.combine(b);
        a
    })
}

/// Expands `#[derive(ContactBody)]`.
pub fn derive(input: &DeriveInput) -> syn::Result<TokenStream> {
    let body = parse::body_input(input)?;
    let mut locs = Locations::default();
    let whole = locs.add(body.attr);
    let mut entries = Vec::new();
    let mut errors = Vec::new();
    for entry in &body.entries {
        let key_loc = locs.add(&entry.key);
        match convert::expr(&entry.value, &mut locs) {
            Ok(value) => entries.push(Entry {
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
    let params: Vec<String> = body.fields.iter().map(|f| f.to_string()).collect();
    let description = Description::from_entries(&body.ident.to_string(), params, entries, whole)
        .map_err(|errs| combine(errs.iter().map(|e| to_syn(e, &locs, body.attr))))
        .map_err(|e| {
            e.unwrap_or_else(|| syn::Error::new_spanned(body.attr, "invalid description"))
        })?;
    let model = description
        .check()
        .map_err(|errs| combine(errs.iter().map(|e| to_syn(e, &locs, body.attr))))
        .map_err(|e| {
            e.unwrap_or_else(|| syn::Error::new_spanned(body.attr, "invalid description"))
        })?;
    let mut derivation = Derivation::new(model).map_err(|e| to_syn(&e, &locs, body.attr))?;
    let quantities = derivation
        .quantities(&description)
        .map_err(|errs| combine(errs.iter().map(|e| to_syn(e, &locs, body.attr))))
        .map_err(|e| {
            e.unwrap_or_else(|| syn::Error::new_spanned(body.attr, "invalid quantities"))
        })?;
    let vector = VectorForm::new(&derivation.model).map_err(|e| to_syn(&e, &locs, body.attr))?;
    let mut items = codegen::body(&body, &description, &derivation);
    items.extend(codegen::quantities(&body, &derivation, &quantities));
    items.extend(codegen::equations(
        &body,
        &derivation,
        &quantities,
        vector.as_ref(),
    ));
    if let Some(vector) = &vector {
        items.extend(codegen::vector_form(&body, &derivation, vector));
    }
    Ok(items)
}
