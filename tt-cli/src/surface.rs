//! `tt surface`: the paper's Fig. 3, the minimal surface
//! `F(D, lambda) = min over z of V(z, D, lambda)` as a heat map over
//! `(D, lambda)`, with the spinning lines `theta = 0` and `theta = pi`, an
//! inversion at constant `lambda` from `D_0` to `D_1`, and `lambda_thres`.

use plotters::prelude::*;
use tt_model::analysis::{InversionEnds, TippeTopAnalysis};

use crate::cli::SurfaceArgs;
use crate::figures::{self, colour, drawing, number, FigureError, Written};

/// The size of the picture (pixels) and the width of its colour bar.
const SIZE: (u32, u32) = (1100, 760);
const BAR_WIDTH: u32 = 150;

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
pub fn surface_command(args: &SurfaceArgs) -> Result<Written, FigureError> {
    figures::check_svg_path(&args.output)?;
    let analysis = figures::analysis(&args.params)?;
    let lambda = figures::jellett(&analysis, args.lambda)?;
    let not_finite = || FigureError::Usage("the surface is not finite at these parameters".into());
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
    let mut svg = String::new();
    draw(
        &mut svg,
        &analysis,
        &grid,
        (f_low, f_high),
        lambda,
        inversion.as_ref(),
    )?;
    figures::write_output(output, &svg)?;
    let marked = match inversion {
        Some(ends) => format!(
            "inversion at lambda = {}: D_0 = {}, D_1 = {}",
            number(lambda),
            number(ends.d0),
            number(ends.d1)
        ),
        None => "no inversion marked (this top cannot invert)".to_string(),
    };
    let summary = format!(
        "tt surface: wrote {}: F(D, lambda) on {} x {} cells, D in [{}, {}] kg m^2/s, \
         lambda in [0, {}] kg m^3/s, F in [{}, {}] J; {marked}",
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

/// Draws the heat map, its lines and its colour bar (log scale: F grows like
/// lambda^2, and the structure at small lambda would vanish on a linear one)
/// into `svg`; the inversion at `lambda` where one is given.
fn draw(
    svg: &mut String,
    analysis: &TippeTopAnalysis,
    grid: &SurfaceGrid,
    (f_low, f_high): (f64, f64),
    lambda: f64,
    inversion: Option<&InversionEnds>,
) -> Result<(), FigureError> {
    let (log_low, log_high) = (f_low.log10(), f_high.log10().max(f_low.log10() + 1e-9));
    let shade = |f: f64| colour((f.log10() - log_low) / (log_high - log_low));
    let root = SVGBackend::with_string(svg, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(drawing)?;
    let (main, bar) = root.split_horizontally(SIZE.0 - BAR_WIDTH);
    let (d_low, d_high) = grid.d_range;
    let lambda_max = grid.lambda_range.1;
    let mut chart = ChartBuilder::on(&main)
        .caption(
            "Minimal surface F(D, lambda) = min over z of V(z, D, lambda)",
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(50)
        .y_label_area_size(95)
        .build_cartesian_2d(d_low..d_high, 0.0..lambda_max)
        .map_err(drawing)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .x_desc("D [kg m^2/s]")
        .y_desc("lambda [kg m^3/s]")
        .x_label_formatter(&|v| format!("{v:.2e}"))
        .y_label_formatter(&|v| format!("{v:.2e}"))
        .draw()
        .map_err(drawing)?;
    let (nx, ny) = CELLS;
    let (dx, dy) = ((d_high - d_low) / nx as f64, lambda_max / ny as f64);
    chart
        .draw_series((0..ny).flat_map(|j| {
            (0..nx).map(move |i| {
                let (x, y) = (d_low + dx * i as f64, dy * j as f64);
                Rectangle::new(
                    [(x, y), (x + dx, y + dy)],
                    shade(grid.values[j * nx + i]).filled(),
                )
            })
        }))
        .map_err(drawing)?;
    let top = analysis
        .spinning_lines(lambda_max)
        .ok_or_else(|| FigureError::Usage("no spinning lines".into()))?;
    let upright = RED.stroke_width(3);
    chart
        .draw_series(LineSeries::new(
            [(0.0, 0.0), (top.upright, lambda_max)],
            upright,
        ))
        .map_err(drawing)?
        .label("spinning line theta = 0 (upright)")
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], upright));
    let inverted = MAGENTA.stroke_width(3);
    chart
        .draw_series(LineSeries::new(
            [(0.0, 0.0), (top.inverted, lambda_max)],
            inverted,
        ))
        .map_err(drawing)?
        .label("spinning line theta = pi (inverted)")
        .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], inverted));
    if let Some(&ends) = inversion {
        let path_style = BLACK.stroke_width(2);
        chart
            .draw_series(LineSeries::new(
                [(ends.d0, lambda), (ends.d1, lambda)],
                path_style,
            ))
            .map_err(drawing)?
            .label(format!(
                "inversion at lambda = {}: D_0 = {} to D_1 = {}",
                number(lambda),
                number(ends.d0),
                number(ends.d1)
            ))
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], path_style));
        chart
            .draw_series(
                [(ends.d0, lambda), (ends.d1, lambda)]
                    .into_iter()
                    .map(|p| Circle::new(p, 5, BLACK.filled())),
            )
            .map_err(drawing)?;
    }
    if let Ok(threshold) = analysis.lambda_threshold() {
        if threshold < lambda_max {
            let style = WHITE.stroke_width(1);
            chart
                .draw_series(LineSeries::new(
                    [(d_low, threshold), (d_high, threshold)],
                    style,
                ))
                .map_err(drawing)?
                .label(format!("lambda_thres = {}", number(threshold)))
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], BLACK.stroke_width(1))
                });
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(drawing)?;
    let mut scale = ChartBuilder::on(&bar)
        .margin_top(45)
        .margin_bottom(60)
        .margin_right(10)
        .y_label_area_size(85)
        .build_cartesian_2d(0.0..1.0, log_low..log_high)
        .map_err(drawing)?;
    scale
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .y_desc("F [J] (log scale)")
        .y_label_formatter(&|v| format!("{:.2e}", 10f64.powf(*v)))
        .draw()
        .map_err(drawing)?;
    let bands = 100;
    let step = (log_high - log_low) / bands as f64;
    scale
        .draw_series((0..bands).map(|k| {
            let y = log_low + step * k as f64;
            Rectangle::new(
                [(0.0, y), (1.0, y + step)],
                colour((k as f64 + 0.5) / bands as f64).filled(),
            )
        }))
        .map_err(drawing)?;
    root.present().map_err(drawing)
}
