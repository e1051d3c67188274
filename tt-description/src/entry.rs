//! The entries of a description, `key = value` with a Rust expression as the
//! value, and the rule on the names of parameters.

use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
use syn::{Ident, Token};

/// The key of the derive's crate-path override, `#[body(crate = path)]`.
pub const CRATE_KEY: &str = "crate";

/// One `key = value` entry of a description.
pub struct AttrEntry {
    /// The key.
    pub key: Ident,
    /// The value, as Rust syntax.
    pub value: syn::Expr,
}

impl Parse for AttrEntry {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        // `crate` is a keyword: read it as the key of the crate-path override
        let key: Ident = if input.peek(Token![crate]) {
            let token: Token![crate] = input.parse()?;
            Ident::new(CRATE_KEY, token.span)
        } else {
            input.parse()?
        };
        input.parse::<Token![=]>().map_err(|e| {
            syn::Error::new(
                e.span(),
                format!("expected `=` after `{key}`: each entry of a description is `key = value`, e.g. friction = viscous(mu)"),
            )
        })?;
        let value: syn::Expr = input.parse()?;
        Ok(AttrEntry { key, value })
    }
}

/// The `key = value` entries of a `#[body(...)]` attribute.
pub fn attr_entries(attr: &syn::Attribute) -> syn::Result<Vec<AttrEntry>> {
    // sizes and nesting first: syn's parser recurses through them
    if let syn::Meta::List(list) = &attr.meta {
        crate::limits::check_tokens(list.tokens.clone())?;
    }
    attr.parse_args_with(Punctuated::<AttrEntry, Token![,]>::parse_terminated)
        .map(|list| list.into_iter().collect())
}

/// Names a parameter may not have: they mean something in descriptions
/// (the frame vectors and the angle, the state's coordinates and their
/// rates, the solved forces, the kinematic vectors of declared quantities).
/// `a` is not among them (the semi-axis of a spheroid is called so): a
/// declared quantity of a body with a parameter `a` may not use the name.
pub const RESERVED: [&str; 25] = [
    "e1",
    "e2",
    "e3",
    "ez",
    "x",
    "y",
    "theta",
    "none",
    "theta_dot",
    "phi_dot",
    "omega3",
    "nu_x",
    "nu_y",
    "theta_ddot",
    "phi_ddot",
    "omega3_dot",
    "nu_x_dot",
    "nu_y_dot",
    "g_n",
    "F_x",
    "F_y",
    "L",
    "omega",
    "v_A",
    "s",
];

/// What a reserved name means in a description.
fn meaning(name: &str) -> &'static str {
    match name {
        "e1" | "e2" | "e3" | "ez" | "x" | "y" => "a frame vector",
        "theta" => "the angle between ez and e3",
        "none" => "the friction law without friction",
        "theta_dot" | "phi_dot" | "omega3" | "nu_x" | "nu_y" => "a coordinate of the state",
        "theta_ddot" | "phi_ddot" | "omega3_dot" | "nu_x_dot" | "nu_y_dot" => {
            "the rate of a coordinate of the state"
        }
        "g_n" => "the normal force",
        "F_x" | "F_y" => "a component of the horizontal contact force",
        "L" => "the angular momentum about the centre of mass",
        "omega" => "the angular velocity",
        "v_A" => "the velocity of the contact point",
        _ => "the centre of mass's height as a vector",
    }
}

/// The error for a parameter named like something a description already
/// gives a meaning (a frame vector, the angle, a coordinate of the state, ...),
/// if `name` is one.
pub fn reserved_name(name: &Ident) -> Option<syn::Error> {
    let text = name.to_string();
    RESERVED.contains(&text.as_str()).then(|| {
        syn::Error::new_spanned(
            name,
            format!(
                "a parameter may not be called `{text}`: in a description that name means {} ({text}); \
                 give the parameter another name",
                meaning(&text)
            ),
        )
    })
}
