//! `tt surface`: the paper's Fig. 3, the minimal surface
//! `F(D, lambda) = min over z of V(z, D, lambda)` as a heat map over
//! `(D, lambda)`, with the spinning lines `theta = 0` and `theta = pi`, an
//! inversion at constant `lambda` from `D_0` to `D_1`, and `lambda_thres`.

use plotters::coord::Shift;
use plotters::prelude::*;
use tt_model::analysis::{InversionEnds, TippeTopAnalysis};

use crate::Error;
use crate::figures::plot::backend::{Figure, Scale, image_format, render};
use crate::figures::plot::caption;
use crate::figures::plot::chart::{self, Margins, chart};
use crate::figures::plot::legend::{Mark, legend};
use crate::figures::plot::ticks::{Axis, Quantity, linear, log_axis, significant};
use crate::figures::plot::trajectory::{self, Point};
use crate::figures::shared::{self as figures, Written, colour, drawing, number};
use crate::requests::SurfaceRequest;

/// The size of the picture (nominal pixels), the width of its colour bar,
/// the heights of its caption and its legend.
const SIZE: (u32, u32) = (1000, 820);
const BAR_WIDTH: u32 = 150;
const HEAD: u32 = 80;
const LEGEND: u32 = 70;

/// The heat map's cells along D and along lambda.
pub const CELLS: (usize, usize) = (120, 80);

/// The top of the lambda axis, in units of the marked inversion's lambda.
const LAMBDA_TOP: f64 = 1.25;

/// The values of the heat map: `F` at the cells' centres, with the axes' ranges.
#[derive(Debug, Clone, PartialEq)]
pub struct SurfaceGrid {
    /// The range of D (kg m^2/s).
    pub d_range: (f64, f64),
    /// The range of lambda (kg m^3/s), from 0.
    pub lambda_range: (f64, f64),
    /// `F` (J) at cell `(i, j)` (D index i, lambda index j): `values[j * nx + i]`.
    pub values: Vec<f64>,
}

/// Computes the grid of the surface up to `lambda_max`: D spans the spinning
/// lines at `lambda_max` and a tenth of their distance beyond each.
pub fn surface_grid(analysis: &TippeTopAnalysis, lambda_max: f64) -> Option<SurfaceGrid> {
    let lines = analysis.spinning_lines(lambda_max)?;
    let width = lines.upright - lines.inverted;
    let d_range = (lines.inverted - 0.1 * width, lines.upright + 0.1 * width);
    let (nx, ny) = CELLS;
    let mut values = Vec::with_capacity(nx * ny);
    for j in 0..ny {
        let lambda = lambda_max * (j as f64 + 0.5) / ny as f64;
        for i in 0..nx {
            let d = d_range.0 + (d_range.1 - d_range.0) * (i as f64 + 0.5) / nx as f64;
            values.push(analysis.minimal_surface(d, lambda)?.value);
        }
    }
    Some(SurfaceGrid {
        d_range,
        lambda_range: (0.0, lambda_max),
        values,
    })
}

/// `tt surface`: checks the arguments (the rules of [`crate::figures`]), opens
/// the output, computes and writes the figure; its summary line and notes.
/// The inversion at `--lambda` is marked only for a top that can invert.
/// With `--trajectory`, the run's path `(D(t), lambda(t))` is drawn too, and
/// `--lambda` defaults to the run's Jellett integral.
pub fn surface_command(args: &SurfaceRequest) -> Result<Written, Error> {
    let format = image_format("--output", &args.output).map_err(Error::Usage)?;
    let inputs: Vec<(&str, &std::path::Path)> = args
        .trajectory
        .iter()
        .map(|p| ("--trajectory", p.as_path()))
        .collect();
    crate::paths::check_outputs(&[("--output", &args.output)], &inputs)?;
    let analysis = figures::analysis(&args.params)?;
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
    if let Some(run) = &run {
        let top = run.iter().map(|p| p.lambda).fold(0.0, f64::max);
        if top > LAMBDA_TOP * lambda || top <= 0.0 {
            return Err(Error::Usage(format!(
                "the run's Jellett integral (up to {} kg m^3/s) is outside the figure's lambda axis \
                 (0 to {} kg m^3/s, 1.25 times --lambda); leave out --lambda to take the run's",
                number(top),
                number(LAMBDA_TOP * lambda)
            )));
        }
    }
    let not_finite = || Error::Usage("the surface is not finite at these parameters".into());
    let mut notes = Vec::new();
    let inversion = match figures::cannot_invert(&analysis) {
        Some(reason) => {
            notes.push(format!(
                "{reason}; the surface and its spinning lines are drawn, without an inversion"
            ));
            None
        }
        None => {
            notes.extend(figures::below_threshold(&analysis, lambda));
            Some(
                analysis
                    .inversion_at_jellett(lambda)
                    .ok_or_else(not_finite)?,
            )
        }
    };
    let output = figures::create_output(&args.output)?;
    let grid = surface_grid(&analysis, LAMBDA_TOP * lambda).ok_or_else(not_finite)?;
    let (f_low, f_high) = grid
        .values
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| {
            (lo.min(v), hi.max(v))
        });
    if !(f_low.is_finite() && f_high.is_finite() && f_low > 0.0) {
        return Err(not_finite());
    }
    let lines = analysis
        .spinning_lines(grid.lambda_range.1)
        .ok_or_else(not_finite)?;
    let figure = SurfaceFigure {
        analysis: &analysis,
        grid: &grid,
        f_range: (f_low, f_high),
        lambda,
        inversion: inversion.as_ref(),
        lines: (lines.upright, lines.inverted),
        run: run.as_deref(),
    };
    let bytes = render(&figure, format).map_err(drawing)?;
    figures::write_output(output, &bytes)?;
    let marked = match inversion {
        Some(ends) => format!(
            "inversion at lambda = {}: D_0 = {}, D_1 = {}",
            number(lambda),
            number(ends.d0),
            number(ends.d1)
        ),
        None => "no inversion marked (this top cannot invert)".to_string(),
    };
    let path = match &run {
        Some(run) => format!("; the run's path ({} rows)", run.len()),
        None => String::new(),
    };
    let summary = format!(
        "tt surface: wrote {}: F(D, lambda) on {} x {} cells, D in [{}, {}] kg m^2/s, \
         lambda in [0, {}] kg m^3/s, F in [{}, {}] J; {marked}{path}",
        args.output.display(),
        CELLS.0,
        CELLS.1,
        number(grid.d_range.0),
        number(grid.d_range.1),
        number(grid.lambda_range.1),
        number(f_low),
        number(f_high),
    );
    Ok(Written { summary, notes })
}

/// The figure: the heat map, its lines, its colour bar, its legend and caption.
struct SurfaceFigure<'a> {
    analysis: &'a TippeTopAnalysis,
    grid: &'a SurfaceGrid,
    f_range: (f64, f64),
    lambda: f64,
    inversion: Option<&'a InversionEnds>,
    /// The spinning lines' D at the top of the lambda axis (upright, inverted).
    lines: (f64, f64),
    run: Option<&'a [Point]>,
}

/// The colours of the figure's lines.
const UPRIGHT: RGBColor = RGBColor(230, 60, 40);
const INVERTED: RGBColor = RGBColor(250, 250, 250);
const PATH: RGBColor = RGBColor(255, 140, 0);

impl SurfaceFigure<'_> {
    fn legend(&self, k: Scale) -> Vec<(String, Mark)> {
        let mut entries = vec![
            (
                "spinning line θ = 0 (upright)".to_string(),
                Mark::Line(UPRIGHT.stroke_width(k.px(3))),
            ),
            (
                "spinning line θ = π (inverted), drawn white".to_string(),
                Mark::Line(BLACK.stroke_width(k.px(1))),
            ),
        ];
        if self.inversion.is_some() {
            entries.push((
                format!(
                    "inversion at λ = {} kg m³/s, D₀ → D₁",
                    significant(self.lambda, 4),
                ),
                Mark::Line(BLACK.stroke_width(k.px(2))),
            ));
        }
        if let Ok(threshold) = self.analysis.lambda_threshold()
            && threshold < self.grid.lambda_range.1
        {
            entries.push((
                format!("λ_thres = {} kg m³/s (dashed)", significant(threshold, 4)),
                Mark::Line(BLACK.stroke_width(k.px(1))),
            ));
        }
        if self.run.is_some() {
            entries.push((
                "the run's path (D(t), λ(t))".to_string(),
                Mark::Line(PATH.stroke_width(k.px(2))),
            ));
        }
        entries
    }
}

impl Figure for SurfaceFigure<'_> {
    fn size(&self) -> (u32, u32) {
        SIZE
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        k: Scale,
    ) -> Result<(), String> {
        let error = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let (f_low, f_high) = self.f_range;
        let (log_low, log_high) = (f_low.log10(), f_high.log10().max(f_low.log10() + 1e-9));
        let shade = |f: f64| colour((f.log10() - log_low) / (log_high - log_low));
        let title = "Minimal surface F(D, λ) = min_z V(z, D, λ) of the tippe top";
        let mut params = caption::assignments(&self.analysis_params());
        if self.inversion.is_none() {
            params.push_str(", no inversion: γ = I₁/I₃ is outside (1 − α, 1 + α)");
        }
        let (head, rest) = root.split_vertically(k.px(HEAD));
        k.draw_text(
            &head,
            title,
            &k.font(17.0).color(&BLACK),
            (k.at(20), k.at(10)),
        )
        .map_err(error)?;
        for (i, line) in caption::wrap(&params, 120).iter().enumerate() {
            k.draw_text(
                &head,
                line,
                &k.font(14.0).color(&BLACK),
                (k.at(20), k.at(34 + 19 * i as i32)),
            )
            .map_err(error)?;
        }
        let (legend_band, rest) = rest.split_vertically(k.px(LEGEND));
        legend(&legend_band, &self.legend(k), 2, 110, k)?;
        let (main, bar) = rest.split_horizontally(k.px(SIZE.0 - BAR_WIDTH));
        let (d_low, d_high) = self.grid.d_range;
        let lambda_max = self.grid.lambda_range.1;
        let x = linear(
            d_low,
            d_high,
            7,
            Quantity {
                symbol: "D",
                unit: "kg m²/s",
            },
        );
        let y = linear(
            0.0,
            lambda_max,
            6,
            Quantity {
                symbol: "λ",
                unit: "kg m³/s",
            },
        );
        let margins = Margins {
            top: 8,
            right: 10,
            bottom: 60,
            left: 100,
        };
        let heat = chart(&main, &x, &y, k, margins, true)?;
        let plotting = heat.plotting_area();
        let (nx, ny) = CELLS;
        let (dx, dy) = ((d_high - d_low) / nx as f64, lambda_max / ny as f64);
        for j in 0..ny {
            for i in 0..nx {
                let (x0, y0) = (d_low + dx * i as f64, dy * j as f64);
                plotting
                    .draw(&Rectangle::new(
                        [(x0, y0), (x0 + 1.5 * dx, y0 + 1.5 * dy)],
                        shade(self.grid.values[j * nx + i]).filled(),
                    ))
                    .map_err(error)?;
            }
        }
        let (upright, inverted) = self.lines;
        k.polyline(
            plotting,
            &[(0.0, 0.0), (upright, lambda_max)],
            UPRIGHT.stroke_width(k.px(3)),
        )?;
        k.polyline(
            plotting,
            &[(0.0, 0.0), (inverted, lambda_max)],
            INVERTED.stroke_width(k.px(3)),
        )?;
        if let Ok(threshold) = self.analysis.lambda_threshold()
            && threshold < lambda_max
        {
            // dashed: a segment every 2 % of the D axis
            let step = (d_high - d_low) / 50.0;
            for s in 0..50 {
                let x0 = d_low + step * s as f64;
                plotting
                    .draw(&PathElement::new(
                        [(x0, threshold), (x0 + 0.5 * step, threshold)],
                        WHITE.stroke_width(k.px(1)),
                    ))
                    .map_err(error)?;
            }
        }
        if let Some(ends) = self.inversion {
            let style = BLACK.stroke_width(k.px(2));
            k.polyline(
                plotting,
                &[(ends.d0, self.lambda), (ends.d1, self.lambda)],
                style,
            )?;
            for p in [(ends.d0, self.lambda), (ends.d1, self.lambda)] {
                plotting
                    .draw(&Circle::new(p, k.px(5), BLACK.filled()))
                    .map_err(error)?;
            }
        }
        if let Some(run) = self.run {
            let points: Vec<(f64, f64)> = run.iter().map(|p| (p.d, p.lambda)).collect();
            k.polyline(plotting, &points, PATH.stroke_width(k.px(2)))?;
            if let (Some(first), Some(last)) = (points.first(), points.last()) {
                plotting
                    .draw(&Circle::new(*first, k.px(5), PATH.filled()))
                    .map_err(error)?;
                plotting
                    .draw(&Circle::new(*last, k.px(5), PATH.stroke_width(k.px(2))))
                    .map_err(error)?;
            }
        }
        // the colour bar, on a log scale
        let scale = log_axis(
            log_low,
            log_high,
            Quantity {
                symbol: "F",
                unit: "J",
            },
        );
        let unit = linear(
            0.0,
            1.0,
            1,
            Quantity {
                symbol: "",
                unit: "",
            },
        );
        let unit = Axis {
            ticks: Vec::new(),
            label: String::new(),
            ..unit
        };
        let bar_margins = Margins {
            top: 8,
            right: 60,
            bottom: 60,
            left: 70,
        };
        let bar_chart = chart(&bar, &unit, &scale, k, bar_margins, false)?;
        let bands = 200;
        let step = (log_high - log_low) / bands as f64;
        for b in 0..bands {
            let y0 = log_low + step * b as f64;
            bar_chart
                .plotting_area()
                .draw(&Rectangle::new(
                    [(0.0, y0), (1.0, y0 + 1.5 * step)],
                    colour((b as f64 + 0.5) / bands as f64).filled(),
                ))
                .map_err(error)?;
        }
        // the frame again, over the bands
        chart::frame(&bar, &bar_chart, &unit, &scale, k)?;
        chart::frame(&main, &heat, &x, &y, k)?;
        Ok(())
    }
}

impl SurfaceFigure<'_> {
    /// The top's parameters (mu plays no part in the surface).
    fn analysis_params(&self) -> Vec<(&'static str, f64)> {
        let top = self.analysis.top();
        vec![
            ("m", top.m),
            ("g", top.g),
            ("R", top.R),
            ("alpha", top.alpha),
            ("I1", top.I1),
            ("I3", top.I3),
        ]
    }
}
