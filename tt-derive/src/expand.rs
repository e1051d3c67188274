//! The expansion: input -> description -> engine -> generated items, with
//! every error mapped back to the user's tokens (the derivation itself is
//! `tt_description::derive`, which body files share).

use crate::codegen;
use crate::parse;
use proc_macro2::TokenStream;
use syn::DeriveInput;

/// Expands `#[derive(ContactBody)]`.
pub fn derive(input: &DeriveInput) -> syn::Result<TokenStream> {
    let body = parse::body_input(input)?;
    let derived = tt_description::derive(
        &body.ident.to_string(),
        &body.fields,
        &body.entries,
        body.attr,
    )?;
    let (description, derivation) = (&derived.description, &derived.derivation);
    let quantities = &derived.quantities;
    let mut items = codegen::body(&body, description, derivation);
    items.extend(codegen::quantities(&body, derivation, quantities));
    items.extend(codegen::equations(
        &body,
        derivation,
        quantities,
        derived.vector.as_ref(),
    ));
    if let Some(vector) = &derived.vector {
        items.extend(codegen::vector_form(&body, derivation, vector));
    }
    Ok(items)
}
