//! `tt equations --body NAME [--format text|latex] [--form euler|vector]`: the
//! equations of motion the macro derived for a built-in body, as it stored
//! them on the body (`EQUATIONS_TEXT`, `EQUATIONS_LATEX`, and the vector
//! form's `VECTOR_EQUATIONS_TEXT`, `VECTOR_EQUATIONS_LATEX`).

use tt_model::{
    EccentricCylinder, EulerDisk, EulerDiskGliding, GlidingHst, RollingTippeTop, SpinningEgg,
    TippeTop,
};

use crate::bodies::BodyName;
use crate::cli::{EquationFormat, EquationsArgs, FormName};

/// The body's derived equations as text and as LaTeX.
pub fn texts(body: BodyName) -> (&'static str, &'static str) {
    match body {
        BodyName::TippeTop => (TippeTop::EQUATIONS_TEXT, TippeTop::EQUATIONS_LATEX),
        BodyName::GlidingHst => (GlidingHst::EQUATIONS_TEXT, GlidingHst::EQUATIONS_LATEX),
        BodyName::EccentricCylinder => (
            EccentricCylinder::EQUATIONS_TEXT,
            EccentricCylinder::EQUATIONS_LATEX,
        ),
        BodyName::RollingTippeTop => (
            RollingTippeTop::EQUATIONS_TEXT,
            RollingTippeTop::EQUATIONS_LATEX,
        ),
        BodyName::SpinningEgg => (SpinningEgg::EQUATIONS_TEXT, SpinningEgg::EQUATIONS_LATEX),
        BodyName::EulerDisk => (EulerDisk::EQUATIONS_TEXT, EulerDisk::EQUATIONS_LATEX),
        BodyName::EulerDiskGliding => (
            EulerDiskGliding::EQUATIONS_TEXT,
            EulerDiskGliding::EQUATIONS_LATEX,
        ),
    }
}

/// The body's vector form as text and as LaTeX, where it has one.
pub fn vector_texts(body: BodyName) -> Option<(&'static str, &'static str)> {
    Some(match body {
        BodyName::TippeTop => (
            TippeTop::VECTOR_EQUATIONS_TEXT,
            TippeTop::VECTOR_EQUATIONS_LATEX,
        ),
        BodyName::GlidingHst => (
            GlidingHst::VECTOR_EQUATIONS_TEXT,
            GlidingHst::VECTOR_EQUATIONS_LATEX,
        ),
        BodyName::EccentricCylinder => return None,
        BodyName::RollingTippeTop => (
            RollingTippeTop::VECTOR_EQUATIONS_TEXT,
            RollingTippeTop::VECTOR_EQUATIONS_LATEX,
        ),
        BodyName::SpinningEgg => (
            SpinningEgg::VECTOR_EQUATIONS_TEXT,
            SpinningEgg::VECTOR_EQUATIONS_LATEX,
        ),
        BodyName::EulerDisk => (
            EulerDisk::VECTOR_EQUATIONS_TEXT,
            EulerDisk::VECTOR_EQUATIONS_LATEX,
        ),
        BodyName::EulerDiskGliding => (
            EulerDiskGliding::VECTOR_EQUATIONS_TEXT,
            EulerDiskGliding::VECTOR_EQUATIONS_LATEX,
        ),
    })
}

/// `tt equations`: the text to print, or why there is none.
pub fn equations(args: &EquationsArgs) -> Result<&'static str, String> {
    // clap requires --body where there is no --body-file (crate::body_file)
    let body = args.body.unwrap_or(BodyName::TippeTop);
    let (text, latex) = match args.form {
        FormName::Euler => texts(body),
        FormName::Vector => vector_texts(body).ok_or_else(|| {
            format!(
                "the {} has no vector form (a planar body); use --form euler",
                body.name()
            )
        })?,
    };
    Ok(match args.format {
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
