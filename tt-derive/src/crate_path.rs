//! The path of `tt-model` in the crate using the derive.
//!
//! The emitters write every runtime path from the root `::tt_model`; the
//! expansion resolves that root once, here, and [`rebase`] puts the resolved
//! path in its place. The root is, in order:
//!
//! - the attribute's `crate = path` (for a crate that reaches `tt-model`
//!   through a re-export of its own);
//! - the name under which the crate's `Cargo.toml` depends on `tt-model`
//!   (`tt = { package = "tt-model", ... }` gives `::tt`);
//! - `::tt_model` otherwise: inside `tt-model` itself (which declares
//!   `extern crate self as tt_model`, so its own bodies, doctests and examples
//!   resolve it), or where the manifest cannot be read.

use proc_macro_crate::{FoundCrate, crate_name};
use proc_macro2::{Group, Spacing, TokenStream, TokenTree};
use quote::{ToTokens, format_ident, quote};
use syn::DeriveInput;

use tt_description::{AttrEntry, attr_entries};

/// The key of the override, `#[body(crate = path)]`.
pub use tt_description::CRATE_KEY as KEY;

/// The path an override entry gives, or an error at its value.
pub fn override_path(entry: &AttrEntry) -> syn::Result<syn::Path> {
    match &entry.value {
        syn::Expr::Path(p) if p.qself.is_none() => Ok(p.path.clone()),
        other => Err(syn::Error::new_spanned(
            other,
            "`crate = ...` takes the path under which tt-model is reachable, e.g. crate = ::tt or crate = my_crate::tt_model",
        )),
    }
}

/// The root that stands for `::tt_model` in the generated items for this input.
pub fn root(input: &DeriveInput) -> TokenStream {
    let given = input
        .attrs
        .iter()
        .filter(|a| a.path().is_ident("body"))
        .filter_map(|a| attr_entries(a).ok())
        .flatten()
        .find(|e| e.key == KEY)
        .and_then(|e| override_path(&e).ok());
    if let Some(path) = given {
        return path.into_token_stream();
    }
    match crate_name("tt-model") {
        Ok(FoundCrate::Name(name)) => {
            let name = format_ident!("{name}");
            quote!(::#name)
        }
        Ok(FoundCrate::Itself) | Err(_) => quote!(::tt_model),
    }
}

/// `tokens` with every `::tt_model` replaced by `root`, inside groups too.
pub fn rebase(tokens: TokenStream, root: &TokenStream) -> TokenStream {
    let trees: Vec<TokenTree> = tokens.into_iter().collect();
    let mut out = TokenStream::new();
    let mut i = 0;
    while i < trees.len() {
        if is_root_at(&trees, i) {
            out.extend(root.clone());
            i += 3;
            continue;
        }
        match &trees[i] {
            TokenTree::Group(g) => {
                let mut group = Group::new(g.delimiter(), rebase(g.stream(), root));
                group.set_span(g.span());
                out.extend([TokenTree::Group(group)]);
            }
            other => out.extend([other.clone()]),
        }
        i += 1;
    }
    out
}

/// Whether `trees[i..]` starts with `::tt_model` (the emitters write no path
/// that has `tt_model` as a later segment).
fn is_root_at(trees: &[TokenTree], i: usize) -> bool {
    let colon = |t: Option<&TokenTree>, spacing: Spacing| matches!(t, Some(TokenTree::Punct(p)) if p.as_char() == ':' && p.spacing() == spacing);
    colon(trees.get(i), Spacing::Joint)
        && colon(trees.get(i + 1), Spacing::Alone)
        && matches!(trees.get(i + 2), Some(TokenTree::Ident(id)) if id == "tt_model")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_root_is_replaced_everywhere() {
        let root = quote!(::tt);
        let tokens = quote! {
            impl ::tt_model::ContactBody for X {
                fn f(s: &::tt_model::EulerState) -> [f64; 6] { ::tt_model::f(<X as ::tt_model::B>::g()) }
            }
        };
        let got = rebase(tokens, &root).to_string();
        let want = quote! {
            impl ::tt::ContactBody for X {
                fn f(s: &::tt::EulerState) -> [f64; 6] { ::tt::f(<X as ::tt::B>::g()) }
            }
        }
        .to_string();
        assert_eq!(got, want);
    }

    #[test]
    fn a_crate_entry_overrides_the_manifest() {
        let input: DeriveInput = syn::parse_quote! {
            #[body(crate = my::reexport, contact = R * ez)]
            struct X { R: f64 }
        };
        assert_eq!(root(&input).to_string(), quote!(my::reexport).to_string());
    }
}
