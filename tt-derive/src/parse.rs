//! Reading the struct and its `#[body(...)]` attribute into the macro's own
//! input type, keeping the syntax for spans. The entries themselves are read
//! by `tt-description`, which body files share.

use syn::spanned::Spanned;
use syn::{Data, DeriveInput, Fields, Ident};
pub use tt_description::{AttrEntry, attr_entries};

/// The struct the derive is on: its parameters and its description.
pub struct BodyInput<'a> {
    /// The struct's name.
    pub ident: &'a Ident,
    /// The struct's visibility, which the generated prepared type shares.
    pub vis: &'a syn::Visibility,
    /// The parameter fields, in order.
    pub fields: Vec<&'a Ident>,
    /// The `#[body(...)]` attribute, for errors about the description as a whole.
    pub attr: &'a syn::Attribute,
    /// The entries of the attribute that describe the body (all but `crate = path`).
    pub entries: Vec<AttrEntry>,
}

/// Reads the input, collecting every error.
pub fn body_input(input: &DeriveInput) -> syn::Result<BodyInput<'_>> {
    let mut errors: Vec<syn::Error> = Vec::new();
    let named = match &input.data {
        Data::Struct(s) => match &s.fields {
            Fields::Named(f) => Some(f),
            Fields::Unnamed(_) | Fields::Unit => {
                errors.push(syn::Error::new_spanned(
                    &input.ident,
                    "a body is a struct with named f64 fields, its parameters (such as `pub m: f64`); \
                     tuple and unit structs have no names to use in the description",
                ));
                None
            }
        },
        Data::Enum(e) => {
            errors.push(syn::Error::new(
                e.enum_token.span(),
                "ContactBody derives on a struct with named f64 fields, not on an enum",
            ));
            None
        }
        Data::Union(u) => {
            errors.push(syn::Error::new(
                u.union_token.span(),
                "ContactBody derives on a struct with named f64 fields, not on a union",
            ));
            None
        }
    };
    if !input.generics.params.is_empty() {
        errors.push(syn::Error::new_spanned(
            &input.generics,
            "a body's parameters are f64 fields: generic bodies are not supported",
        ));
    }
    let mut fields = Vec::new();
    if let Some(named) = named {
        for f in &named.named {
            let Some(ident) = &f.ident else { continue };
            let is_f64 =
                matches!(&f.ty, syn::Type::Path(p) if p.qself.is_none() && p.path.is_ident("f64"));
            if !is_f64 {
                errors.push(syn::Error::new_spanned(
                    &f.ty,
                    format!("the parameter `{ident}` must be an f64 (SI units)"),
                ));
            }
            // the names' rule is checked where the description is derived
            fields.push(ident);
        }
    }
    let attrs: Vec<&syn::Attribute> = input
        .attrs
        .iter()
        .filter(|a| a.path().is_ident("body"))
        .collect();
    let attr = match attrs.as_slice() {
        [] => {
            errors.push(syn::Error::new_spanned(
                &input.ident,
                "missing #[body(...)]: describe the body, e.g. \
                 #[body(contact = R * (alpha * e3 - ez), inertia = axisymmetric(I1, I3), friction = viscous(mu))]",
            ));
            None
        }
        [one] => Some(*one),
        [_, second, ..] => {
            errors.push(syn::Error::new_spanned(
                second,
                "a struct has one body description: merge the #[body(...)] attributes into one",
            ));
            None
        }
    };
    let mut entries = Vec::new();
    if let Some(attr) = attr {
        match attr_entries(attr) {
            Ok(list) => {
                let (krate, body): (Vec<_>, Vec<_>) = list
                    .into_iter()
                    .partition(|e| e.key == crate::crate_path::KEY);
                for (n, entry) in krate.iter().enumerate() {
                    if n > 0 {
                        errors.push(syn::Error::new_spanned(
                            &entry.key,
                            "`crate` is given twice",
                        ));
                    } else if let Err(e) = crate::crate_path::override_path(entry) {
                        errors.push(e);
                    }
                }
                entries = body;
            }
            Err(e) => errors.push(e),
        }
    }
    match (
        errors.into_iter().reduce(|mut a, b| {
            a.combine(b);
            a
        }),
        attr,
    ) {
        (Some(e), _) => Err(e),
        (None, Some(attr)) => Ok(BodyInput {
            ident: &input.ident,
            vis: &input.vis,
            fields,
            attr,
            entries,
        }),
        (None, None) => Err(syn::Error::new_spanned(
            &input.ident,
            "missing #[body(...)]",
        )),
    }
}
