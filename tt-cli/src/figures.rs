//! What `tt surface` and `tt potential` share: the tippe top from `--param`,
//! the Jellett integral from `--lambda`, errors and exit codes, the colour map.

use std::fmt;
use std::io::{self, Write};
use std::path::Path;
use std::process::ExitCode;

use plotters::style::RGBColor;
use tt_model::analysis::TippeTopAnalysis;
use tt_model::{ContactBody, TippeTop};

/// Why a figure could not be made.
#[derive(Debug, Clone, PartialEq)]
pub enum FigureError {
    /// A bad argument (exit status 2).
    Usage(String),
    /// Writing the figure failed (exit status 1).
    Io(String),
}

impl FigureError {
    /// The exit status.
    pub fn exit_code(&self) -> u8 {
        match self {
            FigureError::Usage(_) => 2,
            FigureError::Io(_) => 1,
        }
    }
}

impl fmt::Display for FigureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FigureError::Usage(message) | FigureError::Io(message) => f.write_str(message),
        }
    }
}

/// Runs a figure command: prints its summary line on stdout, or its error
/// on stderr, and gives the exit status.
pub fn run_figure(name: &str, command: impl FnOnce() -> Result<String, FigureError>) -> ExitCode {
    match command() {
        Ok(summary) => {
            let mut stdout = io::stdout().lock();
            match writeln!(stdout, "{summary}").and_then(|()| stdout.flush()) {
                Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
                    let _ = writeln!(io::stderr(), "tt {name}: stdout: {e}");
                    ExitCode::from(1)
                }
                _ => ExitCode::SUCCESS,
            }
        }
        Err(error) => {
            // Not eprintln!, which panics if stderr is gone.
            let _ = writeln!(io::stderr(), "tt {name}: {error}");
            ExitCode::from(error.exit_code())
        }
    }
}

/// The tippe top of `--param KEY=VALUE` flags: the paper's top where a key
/// is not given, with I1 = 235/625 m R^2 and I3 = 2/5 m R^2 following the
/// given m and R. The last value of a repeated key wins.
///
/// ```
/// let top = tt::figures::tippe_top(&[("m".into(), 0.1)]).unwrap();
/// assert_eq!(top.m, 0.1);
/// assert!((top.I3 - 0.4 * 0.1 * 0.02 * 0.02).abs() < 1e-18);
/// assert!(tt::figures::tippe_top(&[("mass".into(), 0.1)]).is_err());
/// ```
pub fn tippe_top(params: &[(String, f64)]) -> Result<TippeTop, FigureError> {
    let names = TippeTop::PARAMETERS;
    if let Some((key, _)) = params.iter().find(|(k, _)| !names.contains(&k.as_str())) {
        return Err(FigureError::Usage(format!(
            "unknown param key {key:?} for tippe-top; expected one of {}",
            names.join(", ")
        )));
    }
    let given = |name: &str| {
        params
            .iter()
            .rev()
            .find(|(k, _)| k == name)
            .map(|(_, v)| *v)
    };
    let paper = TippeTopAnalysis::paper_top();
    let m = given("m").unwrap_or(paper.m);
    let r = given("R").unwrap_or(paper.R);
    Ok(TippeTop {
        m,
        g: given("g").unwrap_or(paper.g),
        R: r,
        alpha: given("alpha").unwrap_or(paper.alpha),
        I1: given("I1").unwrap_or(235.0 / 625.0 * m * r * r),
        I3: given("I3").unwrap_or(0.4 * m * r * r),
        mu: given("mu").unwrap_or(paper.mu),
    })
}

/// The analysis of the `--param` top, or a usage error naming the bad parameter.
pub fn analysis(params: &[(String, f64)]) -> Result<TippeTopAnalysis, FigureError> {
    let top = tippe_top(params)?;
    TippeTopAnalysis::new(&top).map_err(|e| FigureError::Usage(format!("bad parameters: {e}")))
}

/// The Jellett integral of a figure: `--lambda`, or 10 lambda_thres (a usage
/// error where the threshold does not exist).
pub fn jellett(analysis: &TippeTopAnalysis, lambda: Option<f64>) -> Result<f64, FigureError> {
    match lambda {
        Some(l) => Ok(l),
        None => analysis
            .lambda_threshold()
            .map(|t| 10.0 * t)
            .map_err(|e| FigureError::Usage(format!("{e}; pass --lambda VALUE"))),
    }
}

/// Checks that `path` names an SVG file.
pub fn check_svg_path(path: &Path) -> Result<(), FigureError> {
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("svg"))
    {
        Ok(())
    } else {
        Err(FigureError::Usage(format!(
            "--output {}: the figure is an SVG file; use a path ending in .svg",
            path.display()
        )))
    }
}

/// The colour of `t` in `[0, 1]` (clamped) on a viridis-like map: five of
/// viridis' colours, interpolated linearly (plotters' colour maps need a
/// feature the workspace does not enable).
///
/// ```
/// use tt::figures::colour;
/// assert_eq!(colour(0.0), plotters::style::RGBColor(68, 1, 84));
/// assert_eq!(colour(2.0), colour(1.0));
/// assert_eq!(colour(f64::NAN), colour(0.0));
/// ```
pub fn colour(t: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 5] = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let x = t * (STOPS.len() - 1) as f64;
    let k = (x.floor() as usize).min(STOPS.len() - 2);
    let f = x - k as f64;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * f).round().clamp(0.0, 255.0) as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// A number as the figures write it.
pub fn number(v: f64) -> String {
    format!("{v:.4e}")
}

/// A plotters error as text.
pub(crate) fn drawing<E: fmt::Debug>(path: &Path) -> impl Fn(E) -> FigureError + '_ {
    move |e| FigureError::Io(format!("--output {}: {e:?}", path.display()))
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
    fn svg_paths() {
        assert!(check_svg_path(Path::new("a.SVG")).is_ok());
        assert_eq!(
            check_svg_path(Path::new("a.png")).unwrap_err().exit_code(),
            2
        );
        assert!(check_svg_path(Path::new("svg")).is_err());
    }
}
