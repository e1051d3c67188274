//! The derived equations as text and LaTeX (`tt_symbolic::print`): the
//! constants `EQUATIONS_TEXT` and `EQUATIONS_LATEX` (and the vector form's
//! `VECTOR_EQUATIONS_TEXT`, `VECTOR_EQUATIONS_LATEX`), and the LaTeX in the
//! body's documentation.

use proc_macro2::TokenStream;
use quote::quote;
use tt_symbolic::DerivedQuantity;
use tt_symbolic::print::Equations;
use tt_symbolic::{Derivation, VectorForm};

/// An inherent `impl` with the two constants, documented with the LaTeX.
pub(crate) fn equations_items(
    ident: &syn::Ident,
    d: &Derivation,
    quantities: &[DerivedQuantity],
    vector: Option<&VectorForm>,
) -> TokenStream {
    let equations = Equations::new(d, quantities);
    let text = equations.text();
    let latex = equations.latex();
    let doc = format!(
        "The equations of motion of `{ident}` as the engine derived them: each unknown \
         solved (the forces by Cramer's rule, the other unknowns in terms of those before \
         them), then the energy and the body's functions. `{ident}::EQUATIONS_TEXT` has \
         the same in the description language.\n\n```text\n{latex}```"
    );
    let vector = vector.map(|v| {
        let equations = Equations::vector(d, v);
        let (text, latex) = (equations.text(), equations.latex());
        quote! {
            /// The vector form's equations (the state L, e3, r' in the inertial
            /// frame) as text: g_n, omega, a and F by components, the eight rates
            /// (a x F, omega x e3, F_h / m), the energy and the Jellett integral.
            pub const VECTOR_EQUATIONS_TEXT: &'static str = #text;
            /// The vector form's equations in LaTeX.
            pub const VECTOR_EQUATIONS_LATEX: &'static str = #latex;
        }
    });
    quote! {
        #[doc = #doc]
        impl #ident {
            /// The derived equations, one `name = expression` a line in the
            /// description language (`Expr::parse` of tt-symbolic reads each
            /// right-hand side): the definitions, the unknowns, the functions.
            pub const EQUATIONS_TEXT: &'static str = #text;
            /// The derived equations in LaTeX with the paper's symbols, an
            /// `align*` environment with one equation a line.
            pub const EQUATIONS_LATEX: &'static str = #latex;

            #vector
        }
    }
}
