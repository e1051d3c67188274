//! `tt equations --body NAME [--format text|latex] [--form euler|vector]`: the
//! equations of motion the macro derived for a built-in body, as it stored
//! them on the body (`EQUATIONS_TEXT`, `EQUATIONS_LATEX`, and the vector
//! form's `VECTOR_EQUATIONS_TEXT`, `VECTOR_EQUATIONS_LATEX`), which the
//! body's [`registry`](crate::registry) entry holds.

use crate::Error;
use crate::body_file;
use crate::registry::BodyName;
use crate::requests::{BodyRef, EquationFormat, EquationsRequest, FormName};

/// The body's derived equations as text and as LaTeX.
pub fn texts(body: BodyName) -> (&'static str, &'static str) {
    let euler = body.entry().euler;
    (euler.text, euler.latex)
}

/// The body's vector form as text and as LaTeX, where it has one.
pub fn vector_texts(body: BodyName) -> Option<(&'static str, &'static str)> {
    body.entry()
        .vector
        .map(|vector| (vector.text, vector.latex))
}

/// `tt equations`: the text to print, or why there is none.
pub fn equations(request: &EquationsRequest) -> Result<String, Error> {
    let (form, format) = (request.form, request.format);
    match &request.body {
        BodyRef::Builtin(body) => builtin(*body, form, format)
            .map(str::to_string)
            .map_err(Error::Usage),
        BodyRef::File(path) => {
            let file = body_file::load(path)
                .map_err(|diagnostic| Error::BodyFile(diagnostic.to_string()))?;
            body_file::equations(&file, form, format).map_err(Error::Usage)
        }
        BodyRef::Loaded(loaded) => {
            body_file::equations(&loaded.file, form, format).map_err(Error::Usage)
        }
    }
}

/// A built-in body's equations in `form`, as `format`.
pub fn builtin(
    body: BodyName,
    form: FormName,
    format: EquationFormat,
) -> Result<&'static str, String> {
    let (text, latex) = match form {
        FormName::Euler => texts(body),
        FormName::Vector => vector_texts(body).ok_or_else(|| {
            format!(
                "the {} has no vector form (a planar body); use --form euler",
                body.name()
            )
        })?,
    };
    Ok(match format {
        EquationFormat::Text => text,
        EquationFormat::Latex => latex,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_body_has_one_line_per_rate_in_both_formats() {
        for body in BodyName::ALL {
            let (text, latex) = texts(body);
            for rate in ["g_n = ", "theta_ddot = "] {
                assert_eq!(
                    text.matches(&format!("\n{rate}")).count()
                        + usize::from(text.starts_with(rate)),
                    1,
                    "{rate} in {text}"
                );
            }
            assert!(latex.contains("\\ddot{\\theta} &= "), "{latex}");
            assert!(latex.starts_with("\\begin{align*}"), "{latex}");
        }
    }
}
