//! `tt equations --body NAME [--format text|latex]`: the equations of motion
//! the macro derived for a built-in body, as it stored them on the body
//! (`EQUATIONS_TEXT`, `EQUATIONS_LATEX`).

use tt_model::{
    EccentricCylinder, EulerDisk, EulerDiskGliding, GlidingHst, RollingTippeTop, SpinningEgg,
    TippeTop,
};

use crate::bodies::BodyName;
use crate::cli::EquationFormat;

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

/// `tt equations`: the text to print.
pub fn equations(body: BodyName, format: EquationFormat) -> &'static str {
    let (text, latex) = texts(body);
    match format {
        EquationFormat::Text => text,
        EquationFormat::Latex => latex,
    }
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
