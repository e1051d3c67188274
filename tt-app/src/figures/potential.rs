//! `tt potential`: the paper's Fig. 4, the effective potential
//! `V(cos theta, D, lambda)` against theta for D from D_0 to D_1 at one
//! lambda, and the path of its minimum.

use std::f64::consts::PI;

use plotters::coord::Shift;
use plotters::prelude::*;
use tt_model::analysis::{InversionEnds, TippeTopAnalysis};

use crate::Error;
use crate::figures::plot::backend::{Figure, Scale, image_format, render};
use crate::figures::plot::caption;
use crate::figures::plot::chart::{self, Margins, chart};
use crate::figures::plot::legend::{Mark, legend};
use crate::figures::plot::ticks::{self, Axis, Quantity, data_axis, significant};
use crate::figures::plot::trajectory;
use crate::figures::shared::{self as figures, Written, colour, drawing, number};
use crate::requests::PotentialRequest;

/// The size of the picture (nominal pixels), the height of its caption and
/// the width of the legend beside the plot.
const SIZE: (u32, u32) = (1100, 720);
const HEAD: u32 = 62;
const LEGEND_WIDTH: u32 = 270;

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
/// along an inversion, from D_0 to D_1. With `--trajectory`, theta(t) of the
/// run is marked at the minimum of V for the run's D(t), and `--lambda`
/// defaults to the run's Jellett integral (which must then be the figure's).
pub fn potential_command(args: &PotentialRequest) -> Result<Written, Error> {
    let format = image_format("--output", &args.output).map_err(Error::Usage)?;
    let inputs: Vec<(&str, &std::path::Path)> = args
        .trajectory
        .iter()
        .map(|p| ("--trajectory", p.as_path()))
        .collect();
    crate::paths::check_outputs(&[("--output", &args.output)], &inputs)?;
    let analysis = figures::analysis(&args.params)?;
    if let Some(reason) = figures::cannot_invert(&analysis) {
        return Err(Error::Usage(format!(
            "{reason}: the figure is the potential along an inversion from D_0 to D_1, \
             and there is none to draw (tt surface draws the minimal surface of any top)"
        )));
    }
    let run = args
        .trajectory
        .as_deref()
        .map(|path| trajectory::read(path, &analysis))
        .transpose()
        .map_err(Error::Usage)?;
    let run_lambda = run.as_ref().and_then(|r| r.first()).map(|p| p.lambda);
    let lambda = match (args.lambda, run_lambda) {
        (None, Some(l)) if l > 0.0 => l,
        (given, _) => figures::jellett(&analysis, given)?,
    };
    if let Some(l) = run_lambda
        && (l - lambda).abs() > 1e-6 * lambda.abs()
    {
        return Err(Error::Usage(format!(
            "the run's Jellett integral lambda = {} kg m^3/s is not the figure's --lambda = {} kg m^3/s: \
                 V depends on lambda, so the run is drawn against its own (leave out --lambda)",
            number(l),
            number(lambda)
        )));
    }
    let notes: Vec<String> = figures::below_threshold(&analysis, lambda)
        .into_iter()
        .collect();
    let output = figures::create_output(&args.output)?;
    let data = potential_curves(&analysis, lambda, args.curves as usize)
        .ok_or_else(|| Error::Usage("the potential is not finite at these parameters".into()))?;
    let (f_low, f_high) = data
        .minimum
        .iter()
        .map(|p| p.1)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !(f_low.is_finite() && f_high.is_finite()) {
        return Err(Error::Usage(
            "the potential is not finite at these parameters".into(),
        ));
    }
    // the minimum of V at the run's D(t): where the run would be if it
    // followed the minimum; the run's own theta(t) is marked at that height
    let marks: Vec<(f64, f64, f64)> = run
        .as_deref()
        .unwrap_or(&[])
        .iter()
        .filter_map(|p| {
            let f = analysis.minimal_surface(p.d, lambda)?;
            Some((p.theta, f.value, f.theta))
        })
        .filter(|(_, v, _)| v.is_finite())
        .collect();
    let span = (f_high - f_low).max(f_high.abs() * 1e-6);
    let y_range = (f_low - 0.08 * span, f_high + 0.6 * span);
    let figure = PotentialFigure {
        analysis: &analysis,
        data: &data,
        lambda,
        y_range,
        degrees: args.degrees,
        marks: run.as_ref().map(|_| marks.as_slice()),
    };
    let bytes = render(&figure, format).map_err(drawing)?;
    figures::write_output(output, &bytes)?;
    let titled = if args.lambda.is_some() || run.is_some() {
        String::new()
    } else {
        " (10 lambda_thres)".into()
    };
    let marked = match &run {
        Some(run) => format!("; the run's theta(t) marked ({} rows)", run.len()),
        None => String::new(),
    };
    let summary = format!(
        "tt potential: wrote {}: {} curves of V(cos theta, D, lambda) at lambda = {}{titled} kg m^3/s, \
         D from D_0 = {} to D_1 = {} kg m^2/s; the minimum moves from theta = {:.4} to {:.4} rad, \
         V in [{}, {}] J{marked}",
        args.output.display(),
        data.curves.len(),
        number(lambda),
        number(data.ends.d0),
        number(data.ends.d1),
        data.minimum.first().map_or(0.0, |p| p.0),
        data.minimum.last().map_or(0.0, |p| p.0),
        number(f_low),
        number(f_high),
    );
    Ok(Written { summary, notes })
}

/// The figure: the curves, the path of the minimum, the run's marks.
struct PotentialFigure<'a> {
    analysis: &'a TippeTopAnalysis,
    data: &'a PotentialCurves,
    lambda: f64,
    y_range: (f64, f64),
    degrees: bool,
    /// The run: (theta(t), F(D(t)), theta_min(D(t))) for each row.
    marks: Option<&'a [(f64, f64, f64)]>,
}

/// The colour of the run's marks.
const RUN: RGBColor = RGBColor(230, 60, 40);

impl Figure for PotentialFigure<'_> {
    fn size(&self) -> (u32, u32) {
        SIZE
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        k: Scale,
    ) -> Result<(), String> {
        let error = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let top = self.analysis.top();
        let title = format!(
            "Effective potential V(cos θ, D, λ) of the tippe top at λ = {} kg m³/s, D from D₀ to D₁",
            significant(self.lambda, 4)
        );
        let params = caption::assignments(&[
            ("m", top.m),
            ("g", top.g),
            ("R", top.R),
            ("alpha", top.alpha),
            ("I1", top.I1),
            ("I3", top.I3),
        ]);
        let (head, rest) = root.split_vertically(k.px(HEAD));
        k.draw_text(
            &head,
            &title,
            &k.font(17.0).color(&BLACK),
            (k.at(20), k.at(10)),
        )
        .map_err(error)?;
        k.draw_text(
            &head,
            &params,
            &k.font(14.0).color(&BLACK),
            (k.at(20), k.at(34)),
        )
        .map_err(error)?;
        let (plot_area, legend_band) = rest.split_horizontally(k.px(SIZE.0 - LEGEND_WIDTH));
        let x = ticks::angle(0.0, PI, 6, "θ", self.degrees);
        let y = data_axis(
            &[self.y_range.0, self.y_range.1],
            6,
            Quantity {
                symbol: "V",
                unit: "J",
            },
        );
        let y = Axis {
            low: self.y_range.0,
            high: self.y_range.1,
            ..y
        };
        let margins = Margins {
            top: 8,
            right: 15,
            bottom: 60,
            left: 95,
        };
        let c = chart(&plot_area, &x, &y, k, margins, true)?;
        let plotting = c.plotting_area();
        let n = self.data.curves.len();
        let mut entries = Vec::new();
        for (i, (d, samples)) in self.data.curves.iter().enumerate() {
            let style = colour(i as f64 / (n - 1).max(1) as f64).stroke_width(k.px(2));
            for run in clipped(samples, self.y_range.1) {
                let points: Vec<(f64, f64)> =
                    run.iter().map(|&(t, v)| (x.map(t), y.map(v))).collect();
                k.polyline(plotting, &points, style)?;
            }
            entries.push((
                format!("D = {} kg m²/s", significant(*d, 4)),
                Mark::Line(colour(i as f64 / (n - 1).max(1) as f64).stroke_width(k.px(2))),
            ));
        }
        let path: Vec<(f64, f64)> = self
            .data
            .minimum
            .iter()
            .map(|&(t, v)| (x.map(t), y.map(v)))
            .collect();
        k.polyline(plotting, &path, BLACK.stroke_width(k.px(2)))?;
        for &(t, v) in &self.data.curve_minima {
            plotting
                .draw(&Circle::new((x.map(t), y.map(v)), k.px(4), BLACK.filled()))
                .map_err(error)?;
        }
        entries.push((
            "minimum of V: (θ_min, F(D, λ))".into(),
            Mark::Line(BLACK.stroke_width(k.px(2))),
        ));
        if let Some(marks) = self.marks {
            for &(theta, v, _) in marks {
                plotting
                    .draw(&Circle::new(
                        (x.map(theta), y.map(v)),
                        k.px(2),
                        RUN.mix(0.6).filled(),
                    ))
                    .map_err(error)?;
            }
            entries.push(("the run: θ(t) at F(D(t), λ)".into(), Mark::Dot(RUN)));
        }
        chart::frame(&plot_area, &c, &x, &y, k)?;
        let (_, legend_area) = legend_band.split_vertically(k.px(8));
        legend(&legend_area, &entries, 1, 0, k)?;
        Ok(())
    }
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
