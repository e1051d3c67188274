//! `tt potential`: the paper's Fig. 4, the effective potential
//! `V(cos theta, D, lambda)` against theta for D from D_0 to D_1 at one
//! lambda, and the path of its minimum.

use std::f64::consts::PI;

use plotters::prelude::*;
use tt_model::analysis::{InversionEnds, TippeTopAnalysis};

use crate::cli::PotentialArgs;
use crate::figures::{self, colour, drawing, number, FigureError, Written};

/// The size of the picture (pixels).
const SIZE: (u32, u32) = (1000, 720);

/// The samples of theta in (0, pi) of each curve.
const SAMPLES: usize = 600;

/// The values of D along the path of the minimum.
const PATH_POINTS: usize = 200;

/// The curves of the figure and the path of the minimum.
#[derive(Debug, Clone, PartialEq)]
pub struct PotentialCurves {
    /// The ends of the inversion at the figure's lambda.
    pub ends: InversionEnds,
    /// For each curve: D and the samples (theta, V).
    pub curves: Vec<(f64, Vec<(f64, f64)>)>,
    /// The path of the minimum: (theta_min, F) for D from D_0 to D_1.
    pub minimum: Vec<(f64, f64)>,
    /// The minimum (theta_min, F) of each curve.
    pub curve_minima: Vec<(f64, f64)>,
}

/// `D_0 + (D_1 - D_0) k / (n - 1)`, k = 0..n.
fn between(ends: &InversionEnds, k: usize, n: usize) -> f64 {
    ends.d0 + (ends.d1 - ends.d0) * k as f64 / (n - 1).max(1) as f64
}

/// Computes `curves` curves of `V(cos theta, D, lambda)`, D evenly from D_0 to
/// D_1, and the path of the minimum.
pub fn potential_curves(
    analysis: &TippeTopAnalysis,
    lambda: f64,
    curves: usize,
) -> Option<PotentialCurves> {
    let ends = analysis.inversion_at_jellett(lambda)?;
    let minimum_at = |d: f64| {
        let f = analysis.minimal_surface(d, lambda)?;
        Some((f.theta, f.value))
    };
    let curves: Vec<(f64, Vec<(f64, f64)>)> = (0..curves.max(2))
        .map(|k| {
            let d = between(&ends, k, curves.max(2));
            let samples = (0..SAMPLES)
                .filter_map(|j| {
                    let theta = PI * (j as f64 + 0.5) / SAMPLES as f64;
                    Some((theta, analysis.potential(theta.cos(), d, lambda)?))
                })
                .collect();
            (d, samples)
        })
        .collect();
    let minimum = (0..PATH_POINTS)
        .map(|k| minimum_at(between(&ends, k, PATH_POINTS)))
        .collect::<Option<Vec<_>>>()?;
    let curve_minima = curves
        .iter()
        .map(|(d, _)| minimum_at(*d))
        .collect::<Option<Vec<_>>>()?;
    Some(PotentialCurves {
        ends,
        curves,
        minimum,
        curve_minima,
    })
}

/// Splits `points` into the runs that lie below `top`, ending each run where
/// the line between samples crosses `top` (the curves rise to infinity at
/// the ends of (0, pi)).
fn clipped(points: &[(f64, f64)], top: f64) -> Vec<Vec<(f64, f64)>> {
    let mut runs = vec![];
    let mut run: Vec<(f64, f64)> = vec![];
    for pair in points.windows(2) {
        let ((x0, y0), (x1, y1)) = (pair[0], pair[1]);
        let cross =
            |x0: f64, y0: f64, x1: f64, y1: f64| (x0 + (x1 - x0) * (top - y0) / (y1 - y0), top);
        match (y0 <= top, y1 <= top) {
            (true, true) => {
                if run.is_empty() {
                    run.push((x0, y0));
                }
                run.push((x1, y1));
            }
            (true, false) => {
                if run.is_empty() {
                    run.push((x0, y0));
                }
                run.push(cross(x0, y0, x1, y1));
                runs.push(std::mem::take(&mut run));
            }
            (false, true) => {
                run.push(cross(x0, y0, x1, y1));
                run.push((x1, y1));
            }
            (false, false) => {}
        }
    }
    if run.len() > 1 {
        runs.push(run);
    }
    runs
}

/// `tt potential`: checks the arguments (the rules of [`crate::figures`]),
/// opens the output, computes and writes the figure; its summary line and
/// notes. A top that cannot invert is refused: the figure is the potential
/// along an inversion, from D_0 to D_1.
pub fn potential_command(args: &PotentialArgs) -> Result<Written, FigureError> {
    figures::check_svg_path(&args.output)?;
    let analysis = figures::analysis(&args.params)?;
    if let Some(reason) = figures::cannot_invert(&analysis) {
        return Err(FigureError::Usage(format!(
            "{reason}: the figure is the potential along an inversion from D_0 to D_1, \
             and there is none to draw (tt surface draws the minimal surface of any top)"
        )));
    }
    let lambda = figures::jellett(&analysis, args.lambda)?;
    let notes: Vec<String> = figures::below_threshold(&analysis, lambda)
        .into_iter()
        .collect();
    let output = figures::create_output(&args.output)?;
    let data = potential_curves(&analysis, lambda, args.curves as usize).ok_or_else(|| {
        FigureError::Usage("the potential is not finite at these parameters".into())
    })?;
    let (f_low, f_high) = data
        .minimum
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &(_, v)| {
            (lo.min(v), hi.max(v))
        });
    let span = (f_high - f_low)
        .max(1e-12 * f_high.abs())
        .max(f64::MIN_POSITIVE);
    let y_range = (f_low - 0.1 * span, f_high + 0.6 * span);
    let mut svg = String::new();
    draw(&mut svg, &data, lambda, y_range)?;
    figures::write_output(output, &svg)?;
    let titled = if args.lambda.is_some() {
        String::new()
    } else {
        " (10 lambda_thres)".into()
    };
    let summary = format!(
        "tt potential: wrote {}: {} curves of V(cos theta, D, lambda) at lambda = {}{titled} kg m^3/s, \
         D from D_0 = {} to D_1 = {} kg m^2/s; the minimum moves from theta = {:.4} to {:.4} rad, \
         V in [{}, {}] J",
        args.output.display(),
        data.curves.len(),
        number(lambda),
        number(data.ends.d0),
        number(data.ends.d1),
        data.minimum.first().map_or(f64::NAN, |p| p.0),
        data.minimum.last().map_or(f64::NAN, |p| p.0),
        number(f_low),
        number(f_high),
    );
    Ok(Written { summary, notes })
}

/// Draws the curves, the path of the minimum and the legend into `svg`.
fn draw(
    svg: &mut String,
    data: &PotentialCurves,
    lambda: f64,
    (y_low, y_high): (f64, f64),
) -> Result<(), FigureError> {
    let root = SVGBackend::with_string(svg, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(drawing)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "V(cos theta, D, lambda) at lambda = {} kg m^3/s, D from D_0 to D_1",
                number(lambda)
            ),
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(50)
        .y_label_area_size(95)
        .build_cartesian_2d(0.0..PI, y_low..y_high)
        .map_err(drawing)?;
    chart
        .configure_mesh()
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .x_desc("theta [rad]")
        .y_desc("V(cos theta, D, lambda) [J]")
        .x_label_formatter(&|v| format!("{v:.2}"))
        .y_label_formatter(&|v| format!("{v:.3e}"))
        .light_line_style(WHITE)
        .draw()
        .map_err(drawing)?;
    let n = data.curves.len();
    for (k, (d, samples)) in data.curves.iter().enumerate() {
        let style = colour(k as f64 / (n - 1).max(1) as f64).stroke_width(2);
        let mut first = true;
        for run in clipped(samples, y_high) {
            let series = chart
                .draw_series(LineSeries::new(run, style))
                .map_err(drawing)?;
            if first {
                series
                    .label(format!("D = {} kg m^2/s", number(*d)))
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
                first = false;
            }
        }
    }
    let path_style = BLACK.stroke_width(2);
    chart
        .draw_series(LineSeries::new(data.minimum.iter().copied(), path_style))
        .map_err(drawing)?
        .label("minimum of V (theta_min, F(D, lambda))")
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], path_style));
    // the minimum of each curve, on the path
    chart
        .draw_series(
            data.curve_minima
                .iter()
                .map(|&p| Circle::new(p, 4, BLACK.filled())),
        )
        .map_err(drawing)?;
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperMiddle)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(drawing)?;
    root.present().map_err(drawing)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_keeps_the_runs_below_the_top() {
        let points = [(0.0, 5.0), (1.0, 1.0), (2.0, 0.0), (3.0, 1.0), (4.0, 5.0)];
        let runs = clipped(&points, 2.0);
        assert_eq!(runs.len(), 1);
        let run = &runs[0];
        assert_eq!(run.first(), Some(&(0.75, 2.0)));
        assert_eq!(run.last(), Some(&(3.25, 2.0)));
        assert!(run.iter().all(|p| p.1 <= 2.0));
        assert!(clipped(&[(0.0, 3.0), (1.0, 4.0)], 2.0).is_empty());
    }
}
