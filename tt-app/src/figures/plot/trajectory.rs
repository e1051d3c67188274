//! `--trajectory run.csv` of `tt surface` and `tt potential`: a tippe top's
//! run as written by `tt simulate --output run.csv`, read back as its path
//! `(t, theta, D, lambda)`, and checked against the figure's top.
//!
//! The file must have the columns `t`, `theta`, `theta_dot`, `phi_dot`,
//! `omega3`, `nu_x`, `nu_y`, `routh` (D) and `jellett` (lambda): a run of
//! another body has no `routh` column and is refused. The file does not say
//! which parameters made it, so the run is checked against the figure's
//! `--param` top instead: its first complete row's D and lambda, computed
//! again from that row's Euler state with the figure's parameters, must
//! match the file's `routh` and `jellett` to 1e-6; a run of other parameters
//! is refused with both values named.

use std::path::Path;

use tt_model::EulerState;
use tt_model::analysis::TippeTopAnalysis;

/// One row of a run: the time, theta, D and lambda.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point {
    /// The time (s).
    pub t: f64,
    /// The inclination (rad).
    pub theta: f64,
    /// The Routh function D (kg m²/s).
    pub d: f64,
    /// The Jellett integral lambda (kg m³/s).
    pub lambda: f64,
}

/// The columns a trajectory file must have.
pub const COLUMNS: [&str; 9] = [
    "t",
    "theta",
    "theta_dot",
    "phi_dot",
    "omega3",
    "nu_x",
    "nu_y",
    "routh",
    "jellett",
];

/// Reads the run in `path` and checks it against `analysis`'s top: its rows
/// with finite t, theta, D and lambda, or a message naming the problem.
pub fn read(path: &Path, analysis: &TippeTopAnalysis) -> Result<Vec<Point>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("--trajectory {}: cannot be read: {e}", path.display()))?;
    parse(&text, analysis).map_err(|e| format!("--trajectory {}: {e}", path.display()))
}

/// The rows of the CSV `text` (see [`read`]).
pub fn parse(text: &str, analysis: &TippeTopAnalysis) -> Result<Vec<Point>, String> {
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<&str> = lines
        .next()
        .ok_or("the file is empty (expected the CSV of tt simulate --output)")?
        .split(',')
        .map(str::trim)
        .collect();
    let mut index = [0usize; COLUMNS.len()];
    let missing: Vec<&str> = COLUMNS
        .iter()
        .enumerate()
        .filter_map(|(i, name)| match header.iter().position(|h| h == name) {
            Some(at) => {
                index[i] = at;
                None
            }
            None => Some(*name),
        })
        .collect();
    if !missing.is_empty() {
        let other = if missing.contains(&"routh") && header.contains(&"theta") {
            " (a run of a tippe top is needed: tt simulate --body tippe-top --output run.csv)"
        } else {
            ""
        };
        return Err(format!(
            "missing column{} {}{other}",
            if missing.len() > 1 { "s" } else { "" },
            missing.join(", ")
        ));
    }
    let mut points = Vec::new();
    let mut checked = false;
    for (n, line) in lines.enumerate() {
        let fields: Vec<&str> = line.split(',').collect();
        if fields.len() != header.len() {
            return Err(format!(
                "row {} has {} fields, the header {}",
                n + 2,
                fields.len(),
                header.len()
            ));
        }
        let mut values = [f64::NAN; COLUMNS.len()];
        for (value, &at) in values.iter_mut().zip(&index) {
            let field = fields[at].trim();
            if !field.is_empty() {
                *value = field
                    .parse()
                    .map_err(|_| format!("row {}: {field:?} is not a number", n + 2))?;
            }
        }
        let [t, theta, theta_dot, phi_dot, omega3, nu_x, nu_y, d, lambda] = values;
        if !checked && values.iter().all(|v| v.is_finite()) {
            check(
                analysis,
                [theta, theta_dot, phi_dot, omega3, nu_x, nu_y],
                d,
                lambda,
            )?;
            checked = true;
        }
        if [t, theta, d, lambda].iter().all(|v| v.is_finite()) {
            points.push(Point {
                t,
                theta,
                d,
                lambda,
            });
        }
    }
    if !checked {
        return Err("no complete row (expected the CSV of tt simulate --output)".into());
    }
    Ok(points)
}

/// Checks that the run's `d` and `lambda` at `euler` are the figure's top's.
fn check(analysis: &TippeTopAnalysis, euler: [f64; 6], d: f64, lambda: f64) -> Result<(), String> {
    let state = EulerState::from_slice(&euler);
    let (d_top, lambda_top) = (analysis.routh(&state), analysis.jellett(&state));
    let differ =
        |a: f64, b: f64| (a - b).abs() > 1e-6 * a.abs().max(b.abs()).max(f64::MIN_POSITIVE);
    if differ(d, d_top) || differ(lambda, lambda_top) {
        return Err(format!(
            "the run was made with other parameters than the figure's: its first row has \
             D = {d:e}, lambda = {lambda:e}, where these parameters (--param) give D = {d_top:e}, \
             lambda = {lambda_top:e}; pass the run's --param flags"
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn paper() -> TippeTopAnalysis {
        TippeTopAnalysis::new(&TippeTopAnalysis::paper_top()).unwrap()
    }

    fn row(analysis: &TippeTopAnalysis, t: f64, euler: [f64; 6]) -> String {
        let state = EulerState::from_slice(&euler);
        let e = euler.map(|v| v.to_string()).join(",");
        format!(
            "{t},{e},{},{}",
            analysis.routh(&state),
            analysis.jellett(&state)
        )
    }

    const HEADER: &str = "t,theta,theta_dot,phi_dot,omega3,nu_x,nu_y,routh,jellett";

    #[test]
    fn a_run_of_the_figures_top_is_read() {
        let a = paper();
        let text = format!(
            "{HEADER}\n{}\n{}\n",
            row(&a, 0.0, [0.1, 0.0, 0.0, 155.0, 0.0, 0.0]),
            row(&a, 0.5, [0.2, 1.0, 3.0, 150.0, 0.01, 0.0])
        );
        let points = parse(&text, &a).unwrap();
        assert_eq!(points.len(), 2);
        assert_eq!((points[1].t, points[1].theta), (0.5, 0.2));
    }

    #[test]
    fn bad_files_are_refused_with_the_reason() {
        let a = paper();
        let error = parse("t,theta,theta_dot,phi_dot,omega3,nu_x,nu_y,jellett\n", &a).unwrap_err();
        assert!(error.contains("missing column routh"), "{error}");
        assert!(error.contains("tippe top"), "{error}");
        assert!(parse("", &a).unwrap_err().contains("empty"));
        let other = TippeTopAnalysis::new(&tt_model::TippeTop {
            m: 0.03,
            ..TippeTopAnalysis::paper_top()
        })
        .unwrap();
        let text = format!(
            "{HEADER}\n{}\n",
            row(&other, 0.0, [0.1, 0.0, 0.0, 155.0, 0.0, 0.0])
        );
        let error = parse(&text, &a).unwrap_err();
        assert!(error.contains("other parameters"), "{error}");
        let error = parse(&format!("{HEADER}\n0,x,0,0,0,0,0,0,0\n"), &a).unwrap_err();
        assert!(error.contains("\"x\" is not a number"), "{error}");
    }
}
