//! The figures' drawing: `tt simulate --plot` (stacked panels against t,
//! chosen with `--panels`), and what `tt surface` and `tt potential` share
//! with it: readable [`ticks`], a [`chart`](mod@chart) on them, the [`caption`], and the
//! [`backend`] that writes one drawing as SVG or PNG.

pub mod backend;
pub mod caption;
pub mod chart;
pub mod contour;
pub mod legend;
pub mod panels;
pub mod phase_map;
pub mod ticks;
pub mod trajectory;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::figures::plot::backend::{Figure, ImageFormat, Scale};
use crate::figures::plot::chart::{Margins, chart};
use crate::figures::plot::panels::Panel;
use crate::figures::plot::ticks::{Axis, Quantity, angle, data_axis, linear};
use crate::simulation::Simulation;

/// The width of the plot (nominal pixels).
const WIDTH: u32 = 900;

/// The height of a panel's plotting area and gaps (nominal pixels).
const PANEL_HEIGHT: u32 = 215;

/// The colours of the lines of a panel.
const LINE_COLOURS: [RGBColor; 2] = [RGBColor(31, 84, 160), RGBColor(200, 70, 30)];

/// The plot of a run: its panels against t, with a caption.
pub struct RunPlot<'a> {
    simulation: &'a Simulation,
    panels: &'a [Panel],
    degrees: bool,
    caption: Vec<String>,
}

impl<'a> RunPlot<'a> {
    /// The plot of `simulation` (its [`Simulation::plot_samples`]) with `panels`;
    /// angles in degrees if `degrees`.
    pub fn new(simulation: &'a Simulation, panels: &'a [Panel], degrees: bool) -> Self {
        let stop = simulation.outcome.stop.kind().replace('_', " ");
        let t_last = simulation.plot_samples.last().map_or(0.0, |s| s.t);
        let mut caption = vec![format!(
            "{} ({}): {}, rtol = {}, atol = {}; {stop} at t = {} s",
            caption::body_title(simulation.body),
            simulation.body,
            match simulation.options.method {
                tt_model::simulate::Method::Dop853 => "DOP853",
                tt_model::simulate::Method::Radau5 => "Radau5",
            },
            ticks::significant(simulation.options.rtol, 3),
            ticks::significant(simulation.options.atol, 3),
            ticks::significant(t_last, 6),
        )];
        caption.extend(caption::wrap(
            &caption::assignments(&simulation.parameters),
            110,
        ));
        let initial = format!("at t = 0: {}", caption::assignments(&simulation.initial));
        caption.extend(caption::wrap(&initial, 110));
        RunPlot {
            simulation,
            panels,
            degrees,
            caption,
        }
    }

    fn caption_height(&self) -> u32 {
        16 + 20 * self.caption.len() as u32
    }

    /// The time axis.
    fn time_axis(&self) -> Axis {
        let samples = &self.simulation.plot_samples;
        let t_end = samples
            .last()
            .map_or(self.simulation.options.t_end, |s| s.t)
            .max(self.simulation.options.dt);
        linear(
            0.0,
            t_end,
            8,
            Quantity {
                symbol: "t",
                unit: "s",
            },
        )
    }

    /// The y axis of `panel`.
    fn value_axis(&self, panel: &Panel) -> Axis {
        let values: Vec<f64> = panel
            .lines
            .iter()
            .flat_map(|(_, source)| self.simulation.plot_samples.iter().map(|s| source.value(s)))
            .collect();
        if panel.angle
            && let Some((low, high)) =
                ticks::extent(values.iter().copied()).filter(|(low, high)| high > low)
        {
            let pad = 0.05 * (high - low).max(1e-3);
            return angle(low - pad, high + pad, 6, &panel.symbol, self.degrees);
        }
        let mut axis = data_axis(
            &values,
            6,
            Quantity {
                symbol: &panel.symbol,
                unit: &panel.unit,
            },
        );
        let undefined = values.iter().filter(|v| !v.is_finite()).count();
        if undefined > 0 {
            let note = format!(
                "{} is not defined at {undefined} of {} samples (the Euler angles are singular at θ = 0 and π)",
                panel.symbol,
                values.len()
            );
            axis.note = Some(match axis.note {
                Some(first) => format!("{first}; {note}"),
                None => note,
            });
        }
        axis
    }
}

/// The plot of `simulation` with `panels` as a file of `format`.
pub fn render(
    simulation: &Simulation,
    panels: &[Panel],
    degrees: bool,
    format: ImageFormat,
) -> Result<Vec<u8>, String> {
    backend::render(&RunPlot::new(simulation, panels, degrees), format)
}

impl Figure for RunPlot<'_> {
    fn size(&self) -> (u32, u32) {
        (
            WIDTH,
            self.caption_height() + PANEL_HEIGHT * self.panels.len().max(1) as u32 + 45,
        )
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        k: Scale,
    ) -> Result<(), String> {
        let error = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        root.fill(&WHITE).map_err(error)?;
        let (top, body) = root.split_vertically(k.px(self.caption_height()));
        for (i, line) in self.caption.iter().enumerate() {
            let size = if i == 0 { 17.0 } else { 14.0 };
            k.draw_text(
                &top,
                line,
                &k.font(size).color(&BLACK),
                (k.at(20), k.at(10 + 20 * i as i32)),
            )
            .map_err(error)?;
        }
        let x = self.time_axis();
        let n = self.panels.len();
        let mut heights: Vec<u32> = vec![k.px(PANEL_HEIGHT); n];
        if let Some(last) = heights.last_mut() {
            *last += k.px(45);
        }
        let mut rest = body;
        for (i, panel) in self.panels.iter().enumerate() {
            let (area, below) = rest.split_vertically(heights[i]);
            rest = below;
            let last = i + 1 == n;
            let y = self.value_axis(panel);
            let margins = Margins {
                top: 12,
                right: 25,
                bottom: if last { 57 } else { 10 },
                left: 105,
            };
            let chart = chart(&area, &x, &y, k, margins, last)?;
            for (j, (legend, source)) in panel.lines.iter().enumerate() {
                let colour = LINE_COLOURS[j % LINE_COLOURS.len()];
                let style = colour.stroke_width(k.px(2));
                let points: Vec<(f64, f64)> = self
                    .simulation
                    .plot_samples
                    .iter()
                    .map(|s| (s.t, y.map(source.value(s))))
                    .collect();
                for run in points.split(|p| !p.1.is_finite()) {
                    if run.len() > 1 {
                        k.polyline(chart.plotting_area(), run, style)?;
                    }
                }
                if !legend.is_empty() {
                    // the legend above the plotting area, right-aligned
                    let x_text = area.dim_in_pixel().0 as i32
                        - k.at(30 + 70 * (panel.lines.len() - j) as i32);
                    area.draw(&PathElement::new(
                        [(x_text, k.at(6)), (x_text + k.at(22), k.at(6))],
                        style,
                    ))
                    .map_err(error)?;
                    k.draw_text(
                        &area,
                        legend,
                        &k.font(13.0).color(&BLACK),
                        (x_text + k.at(27), k.at(-1)),
                    )
                    .map_err(error)?;
                }
            }
            if let Some(note) = &y.note {
                // the value a deviation is taken from, above the plotting area
                k.draw_text(
                    &area,
                    note,
                    &k.font(13.0).color(&BLACK),
                    (k.at(110), k.at(-1)),
                )
                .map_err(error)?;
            }
        }
        Ok(())
    }
}
