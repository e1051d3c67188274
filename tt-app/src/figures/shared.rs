//! What `tt surface` and `tt potential` share: the tippe top from `--param`
//! (checked by the body's own validation, as `tt simulate` checks it), the
//! Jellett integral from `--lambda`, what the paper's analysis says of the
//! inversion, the output file, errors and exit codes, the colour map.
//!
//! The rules, in the order they are applied:
//!
//! 1. the parameters must make a tippe top: the rules of [`TippeTop::validate`]
//!    (`m, g, R, I1, I3 > 0`, `0 <= alpha < 1`, `I3 <= 2 I1`, `mu >= 0`), or a
//!    usage error (exit status 2);
//! 2. a top outside the paper's (gamma_interval) `1 - alpha < gamma < 1 + alpha`
//!    cannot invert ([`cannot_invert`]; `alpha = 0` makes the interval empty):
//!    `tt potential`, whose figure is the potential along an inversion, refuses
//!    it; `tt surface` draws the surface without an inversion and says so;
//! 3. without `--lambda`, the figures' Jellett integral is 10 `lambda_thres`,
//!    a usage error where the threshold does not exist (`gamma >= 1 + alpha`,
//!    `alpha = 0`) or is not a usable number ([`jellett`]);
//! 4. a `--lambda` not above `lambda_thres` is drawn, with a note that the spin
//!    does not force the inversion ([`below_threshold`]);
//! 5. the output must end in `.svg` or `.png` (exit status 2, naming the
//!    extension: [`crate::figures::plot::backend::image_format`]) and be writable: it
//!    is opened before anything is computed ([`create_output`], exit status
//!    1), and written whole or not at all ([`crate::atomic_file`]);
//! 6. a `--trajectory` must be a tippe top's run of the same parameters
//!    ([`crate::figures::plot::trajectory`], exit status 2).

use std::fmt;
use std::io::{self, Write};
use std::path::Path;

use plotters::prelude::{ColorMap, ViridisRGB};
use plotters::style::RGBColor;
use tt_model::analysis::TippeTopAnalysis;
use tt_model::{ContactBody, ParameterError, TippeTop};

use crate::Error;
use crate::atomic_file::AtomicFile;
use crate::defaults::values;
use crate::registry::BodyName;

/// A figure written: the summary line and the notes on what it shows.
#[derive(Debug, Clone, PartialEq)]
pub struct Written {
    /// The summary line (stdout).
    pub summary: String,
    /// What the reader of the figure should know: where it shows less than
    /// the paper's figure, or something that does not happen (stderr, each
    /// as `tt NAME: note: ...`).
    pub notes: Vec<String>,
}

/// The tippe top of `--param KEY=VALUE` flags: the paper's top where a key
/// is not given, with I1 = 235/625 m R^2 and I3 = 2/5 m R^2 following the
/// given m and R. The last value of a repeated key wins. The top is checked
/// by [`TippeTop::validate`], the body's generated validation (the one
/// `tt simulate` runs through `TippeTop::from_parameters`): a broken rule is a
/// usage error that names it, and says so where the parameter was not given
/// but defaulted.
///
/// ```
/// let top = tt_app::figures::tippe_top(&[("m".into(), 0.1)]).unwrap();
/// assert_eq!(top.m, 0.1);
/// assert!((top.I3 - 0.4 * 0.1 * 0.02 * 0.02).abs() < 1e-18);
/// assert!(tt_app::figures::tippe_top(&[("mass".into(), 0.1)]).is_err());
/// // I3 <= 2 I1: the moments of inertia of a rigid body
/// assert!(tt_app::figures::tippe_top(&[("I3".into(), 1.0)]).is_err());
/// assert!(tt_app::figures::tippe_top(&[("mu".into(), -0.1)]).is_err());
/// ```
pub fn tippe_top(params: &[(String, f64)]) -> Result<TippeTop, Error> {
    // the defaults of tt simulate, the paper's top
    let body = BodyName::TippeTop;
    let values = values(
        TippeTop::PARAMETERS,
        params,
        "param",
        body.name(),
        &|name, given| body.entry().default_parameter(name, given),
    )
    .map_err(|e| Error::Usage(e.to_string()))?;
    let numbers: Vec<f64> = values.iter().map(|(_, v)| *v).collect();
    let top = TippeTop::from_parameters_unchecked(&numbers)
        .map_err(|e| Error::Usage(format!("bad parameters: {e}")))?;
    let given = |name: &str| {
        params
            .iter()
            .rev()
            .find(|(k, _)| k == name)
            .map(|(_, v)| *v)
    };
    top.validate().map_err(|e| {
        // The moments of inertia are the defaults that follow other
        // parameters (m, R): say so where one of them breaks a rule.
        let defaulted = match &e {
            ParameterError::Invalid { parameter, .. }
            | ParameterError::NotFinite { parameter, .. }
                if given(parameter).is_none() =>
            {
                match *parameter {
                    "I1" => " (I1 was not given: it defaults to 235/625 m R^2)",
                    "I3" => " (I3 was not given: it defaults to 2/5 m R^2)",
                    _ => "",
                }
            }
            _ => "",
        };
        Error::Usage(format!("bad parameters: {e}{defaulted}"))
    })?;
    Ok(top)
}

/// The analysis of the `--param` top, or a usage error naming the bad parameter.
pub fn analysis(params: &[(String, f64)]) -> Result<TippeTopAnalysis, Error> {
    let top = tippe_top(params)?;
    TippeTopAnalysis::new(&top).map_err(|e| Error::Usage(format!("bad parameters: {e}")))
}

/// Why the top cannot invert, if it cannot: the paper's condition
/// (gamma_interval) `1 - alpha < gamma < 1 + alpha`, under which tumbling
/// solutions exist at every inclination, does not hold. At `alpha = 0` the
/// interval is empty: the upright and the inverted top are mirror images.
///
/// ```
/// let paper = tt_app::figures::analysis(&[]).unwrap();
/// assert_eq!(tt_app::figures::cannot_invert(&paper), None);
/// let centred = tt_app::figures::analysis(&[("alpha".into(), 0.0)]).unwrap();
/// assert!(tt_app::figures::cannot_invert(&centred).unwrap().contains("alpha = 0"));
/// ```
pub fn cannot_invert(analysis: &TippeTopAnalysis) -> Option<String> {
    if analysis.tumbling_at_every_inclination() {
        return None;
    }
    let alpha = analysis.top().alpha;
    Some(if alpha == 0.0 {
        "this top cannot invert: with alpha = 0 the centre of mass is at the centre of the sphere \
         and the interval (1 - alpha, 1 + alpha) where gamma = I1/I3 must lie is empty \
         (the upright and the inverted top are mirror images)"
            .to_string()
    } else {
        format!(
            "this top cannot invert: gamma = I1/I3 = {:.4} is outside (1 - alpha, 1 + alpha) = ({:.4}, {:.4})",
            analysis.gamma(),
            1.0 - alpha,
            1.0 + alpha
        )
    })
}

/// The Jellett integral of a figure: `--lambda`, or 10 lambda_thres (a usage
/// error where the threshold does not exist, or where 10 lambda_thres is not
/// a finite number > 0, which extreme parameters can make it).
pub fn jellett(analysis: &TippeTopAnalysis, lambda: Option<f64>) -> Result<f64, Error> {
    if let Some(l) = lambda {
        return Ok(l);
    }
    let threshold = analysis
        .lambda_threshold()
        .map_err(|e| Error::Usage(format!("{e}; pass --lambda VALUE")))?;
    let lambda = 10.0 * threshold;
    if lambda.is_finite() && lambda > 0.0 {
        Ok(lambda)
    } else {
        Err(Error::Usage(format!(
            "the default Jellett integral 10 lambda_thres = {lambda:e} kg m^3/s is not a finite number > 0 \
             at these parameters; pass --lambda VALUE"
        )))
    }
}

/// A note where `lambda` is not above the threshold: the inverted position is
/// then not the only stable one, and the paper's argument does not force the
/// top to invert (where the threshold exists).
///
/// ```
/// let paper = tt_app::figures::analysis(&[]).unwrap();
/// let threshold = paper.lambda_threshold().unwrap();
/// assert_eq!(tt_app::figures::below_threshold(&paper, 10.0 * threshold), None);
/// assert!(tt_app::figures::below_threshold(&paper, threshold).is_some());
/// ```
pub fn below_threshold(analysis: &TippeTopAnalysis, lambda: f64) -> Option<String> {
    let threshold = analysis.lambda_threshold().ok()?;
    (lambda <= threshold).then(|| {
        format!(
            "lambda = {} kg m^3/s is not above lambda_thres = {} kg m^3/s: \
             the inverted spinning position is not the only stable one, so this spin does not force \
             the top to invert; D_0 -> D_1 is drawn where an inversion would go",
            number(lambda),
            number(threshold)
        )
    })
}

/// The colour of `t` in `[0, 1]` (clamped; NaN is 0) on plotters' viridis map.
///
/// ```
/// use plotters::prelude::{ColorMap, ViridisRGB};
/// use tt_app::figures::colour;
/// assert_eq!(colour(0.0), ViridisRGB.get_color(0.0));
/// assert_eq!(colour(2.0), colour(1.0));
/// assert_eq!(colour(f64::NAN), colour(0.0));
/// ```
pub fn colour(t: f64) -> RGBColor {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    ViridisRGB.get_color(t as f32)
}

/// A number as the figures write it.
pub fn number(v: f64) -> String {
    format!("{v:.4e}")
}

/// Opens `path` for the figure before anything is computed: an I/O error
/// (exit status 1) if it cannot be written.
pub fn create_output(path: &Path) -> Result<AtomicFile, Error> {
    AtomicFile::create(path).map_err(cannot_write(path))
}

/// Writes the figure and puts it under its final name.
pub fn write_output(mut file: AtomicFile, bytes: &[u8]) -> Result<(), Error> {
    let path = file.path().to_path_buf();
    file.write_all(bytes)
        .and_then(|()| file.commit())
        .map_err(cannot_write(&path))
}

/// An I/O error on the output as a sentence.
fn cannot_write(path: &Path) -> impl Fn(io::Error) -> Error + '_ {
    move |e| Error::Io(format!("cannot write {}: {e}", path.display()))
}

/// A plotters error as text (drawing into a string: not expected to happen).
pub(crate) fn drawing<E: fmt::Display>(e: E) -> Error {
    Error::Io(format!("cannot draw the figure: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parameters_default_to_the_papers() {
        let top = tippe_top(&[]).unwrap();
        assert_eq!(top, TippeTopAnalysis::paper_top());
        let top = tippe_top(&[("R".into(), 0.03), ("R".into(), 0.01)]).unwrap();
        assert_eq!(top.R, 0.01);
        assert!((top.I1 - 235.0 / 625.0 * 0.02 * 1e-4).abs() < 1e-20);
    }

    #[test]
    fn bad_parameters_are_usage_errors() {
        for params in [
            vec![("alpha".to_string(), 1.0)],
            vec![("R".to_string(), 0.0)],
            vec![("I3".to_string(), -1.0)],
        ] {
            let error = analysis(&params).unwrap_err();
            assert_eq!(error.exit_code(), 2, "{error}");
            assert!(error.to_string().starts_with("bad parameters"), "{error}");
        }
        // gamma = 1.5 > 1 + alpha: no threshold, so no default lambda
        let an = analysis(&[("I1".to_string(), 1.5 * 0.4 * 0.02 * 4e-4)]).unwrap();
        let error = jellett(&an, None).unwrap_err();
        assert!(error.to_string().contains("--lambda"), "{error}");
        assert_eq!(jellett(&an, Some(1e-5)), Ok(1e-5));
    }

    #[test]
    fn the_bodys_rules_are_applied() {
        // I3 > 2 I1 breaks the triangle inequality of a rigid body
        let error = analysis(&[("I3".to_string(), 1.0)]).unwrap_err();
        assert_eq!(error.exit_code(), 2);
        assert!(error.to_string().contains("I3 <= 2*I1"), "{error}");
        // mu plays no part in the analysis, but a negative one makes no top
        let error = analysis(&[("mu".to_string(), -0.5)]).unwrap_err();
        assert!(error.to_string().contains("mu >= 0"), "{error}");
        // a defaulted moment of inertia that breaks a rule is named as such
        let error = tippe_top(&[("I1".to_string(), 1e-7)]).unwrap_err();
        assert!(
            error
                .to_string()
                .contains("I3 was not given: it defaults to 2/5 m R^2"),
            "{error}"
        );
        let error = tippe_top(&[("I3".to_string(), 1.0)]).unwrap_err();
        assert!(!error.to_string().contains("not given"), "{error}");
        // the paper's top and the edge alpha = 0 are tops
        assert!(analysis(&[("alpha".to_string(), 0.0)]).is_ok());
    }

    #[test]
    fn what_the_analysis_says_of_the_inversion() {
        let paper = analysis(&[]).unwrap();
        assert_eq!(cannot_invert(&paper), None);
        for (alpha, gamma) in [
            (0.3, 0.65),
            (0.3, 1.35),
            (0.3, 1.5),
            (0.1, 0.6),
            (0.0, 0.94),
        ] {
            let an = analysis(&[
                ("alpha".to_string(), alpha),
                ("I1".to_string(), gamma * 0.4 * 0.02 * 4e-4),
            ])
            .unwrap();
            let reason = cannot_invert(&an).unwrap_or_else(|| panic!("{alpha} {gamma}"));
            assert!(reason.starts_with("this top cannot invert"), "{reason}");
        }
        // alpha = 0: no threshold, so no default lambda; a given one is taken
        let centred = analysis(&[("alpha".to_string(), 0.0)]).unwrap();
        let error = jellett(&centred, None).unwrap_err();
        assert!(error.to_string().contains("alpha = 0"), "{error}");
        assert!(error.to_string().contains("pass --lambda"), "{error}");
        assert_eq!(jellett(&centred, Some(2e-5)), Ok(2e-5));
        assert_eq!(below_threshold(&centred, 2e-5), None);
        // a threshold that underflows to 0 is no default either
        let tiny = analysis(&[("alpha".to_string(), 1e-320)]).unwrap();
        assert!(jellett(&tiny, None).is_err());
        let threshold = paper.lambda_threshold().unwrap();
        assert_eq!(jellett(&paper, None), Ok(10.0 * threshold));
        assert!(below_threshold(&paper, threshold).is_some());
        assert_eq!(below_threshold(&paper, 1.001 * threshold), None);
    }
}
