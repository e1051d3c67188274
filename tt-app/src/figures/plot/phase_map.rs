//! The phase diagram of a two-axis sweep: each run's class as a cell over
//! the two swept keys, in categorical colours with a legend, and, for the
//! tippe top, the paper's boundaries over it: `gamma = 1 - alpha`, `gamma =
//! 1 + alpha` and the threshold `|lambda| = lambda_thres` (the zero contours
//! of [`crate::sweep::boundaries`] on the lattice of runs, drawn where they
//! cross the axes chosen).

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::figures::plot::backend::{Figure, Scale};
use crate::figures::plot::caption;
use crate::figures::plot::chart::{self, Margins, chart};
use crate::figures::plot::contour::zero_contour;
use crate::figures::plot::legend::{Mark, legend};
use crate::figures::plot::ticks::{Quantity, linear};
use crate::sweep::boundaries::conditions;
use crate::sweep::classify::Class;
use crate::sweep::keys::Key;
use crate::sweep::plan::Plan;

/// The nominal size, and the heights of the caption and the legend.
const SIZE: (u32, u32) = (900, 820);
const HEAD: u32 = 80;
const LEGEND: u32 = 90;

/// The colour of a class (a run not in this part: white).
pub fn class_colour(class: Option<Class>) -> RGBColor {
    match class {
        Some(Class::Inverted) => RGBColor(44, 160, 44),
        Some(Class::Tumbling) => RGBColor(255, 160, 20),
        Some(Class::NotInverted) => RGBColor(60, 110, 190),
        Some(Class::LiftOff) => RGBColor(150, 90, 190),
        Some(Class::Invalid) => RGBColor(150, 150, 150),
        None => WHITE,
    }
}

/// The boundaries' colours.
const LOWER: RGBColor = BLACK;
const UPPER: RGBColor = WHITE;
const THRESHOLD: RGBColor = RGBColor(220, 20, 60);

/// A swept axis as drawn: its sorted values with their positions in the
/// sweep, and the cells' edges (half-way between neighbouring values).
struct MapAxis {
    label: String,
    values: Vec<f64>,
    slots: Vec<usize>,
    edges: Vec<f64>,
}

impl MapAxis {
    fn new(key: Key, values: &[f64]) -> MapAxis {
        let mut order: Vec<usize> = (0..values.len()).collect();
        order.sort_by(|a, b| values[*a].total_cmp(&values[*b]));
        let sorted: Vec<f64> = order.iter().map(|i| values[*i]).collect();
        let n = sorted.len();
        let mut edges = Vec::with_capacity(n + 1);
        if n == 1 {
            let half = if sorted[0] == 0.0 {
                0.5
            } else {
                0.05 * sorted[0].abs()
            };
            edges.extend([sorted[0] - half, sorted[0] + half]);
        } else {
            edges.push(sorted[0] - 0.5 * (sorted[1] - sorted[0]));
            for w in sorted.windows(2) {
                edges.push(0.5 * (w[0] + w[1]));
            }
            edges.push(sorted[n - 1] + 0.5 * (sorted[n - 1] - sorted[n - 2]));
        }
        MapAxis {
            label: key_label(key),
            values: sorted,
            slots: order,
            edges,
        }
    }
}

/// The axis label of a key: its symbol and unit.
fn key_label(key: Key) -> String {
    let (symbol, unit, initial) = match key {
        Key::Gamma => ("γ = I₁/I₃", "", false),
        Key::Param(name) => {
            let (s, u) = caption::symbol(name);
            (s, u, false)
        }
        Key::Init(name) => {
            let (s, u) = caption::symbol(name);
            (s, u, true)
        }
    };
    let symbol = if initial {
        format!("{symbol}(0)")
    } else {
        symbol.to_string()
    };
    if unit.is_empty() {
        symbol
    } else {
        format!("{symbol} [{unit}]")
    }
}

/// A line segment in the axes' values.
type Segment = ((f64, f64), (f64, f64));

/// A boundary drawn over the map: its label, its colour, its segments.
type Boundary = (String, RGBColor, Vec<Segment>);

/// The phase diagram of a sweep.
pub struct PhaseMap {
    x: MapAxis,
    y: MapAxis,
    /// The class of sorted cell `(i, j)` at `i * ny + j`.
    cells: Vec<Option<Class>>,
    /// Whether sorted cell `(i, j)` changes class under `--check`.
    marked: Vec<bool>,
    /// The rtol of the check, if the sweep was checked.
    check_rtol: Option<f64>,
    counts: [usize; 5],
    /// The boundaries: label, colour, segments.
    boundaries: Vec<Boundary>,
    caption: Vec<String>,
}

impl PhaseMap {
    /// The diagram of `plan` (a product of two axes) with the runs' `classes`
    /// by index (`None` for a run not computed here), a cross on the runs
    /// whose index `marked` holds (those whose class changes under
    /// `--check`).
    pub fn new(
        plan: &Plan,
        classes: &[Option<Class>],
        marked: &[bool],
    ) -> Result<PhaseMap, String> {
        let (ax, ay) = plan
            .two_axes()
            .ok_or("the phase diagram needs a sweep over exactly two axes")?;
        let x = MapAxis::new(plan.keys[0], &ax.values);
        let y = MapAxis::new(plan.keys[1], &ay.values);
        let ny = y.values.len();
        let index = |i: usize, j: usize| x.slots[i] * ny + y.slots[j];
        let mut cells = Vec::with_capacity(x.values.len() * ny);
        let mut marks = Vec::with_capacity(x.values.len() * ny);
        let mut counts = [0usize; 5];
        let mut fields = [Vec::new(), Vec::new(), Vec::new()];
        for i in 0..x.values.len() {
            for j in 0..ny {
                let class = classes.get(index(i, j)).copied().flatten();
                if let Some(c) = class {
                    counts[crate::sweep::classify::slot(c)] += 1;
                }
                cells.push(class);
                marks.push(marked.get(index(i, j)).copied().unwrap_or(false));
                let c = conditions(plan, index(i, j));
                fields[0].push(c.map_or(f64::NAN, |c| c.lower));
                fields[1].push(c.map_or(f64::NAN, |c| c.upper));
                fields[2].push(c.map_or(f64::NAN, |c| c.threshold));
            }
        }
        let names = [
            ("γ = 1 − α", LOWER),
            ("γ = 1 + α (drawn white)", UPPER),
            ("|λ(0)| = λ_thres", THRESHOLD),
        ];
        let boundaries = names
            .iter()
            .zip(&fields)
            .map(|((label, colour), f)| {
                (
                    label.to_string(),
                    *colour,
                    zero_contour(&x.values, &y.values, f),
                )
            })
            .filter(|(_, _, s)| !s.is_empty())
            .collect();
        Ok(PhaseMap {
            x,
            y,
            cells,
            marked: marks,
            check_rtol: plan
                .args
                .check
                .then(|| plan.args.integration.rtol / tt_model::simulate::CHECK_FACTOR),
            counts,
            boundaries,
            caption: caption_lines(plan),
        })
    }
}

/// The caption: what is held fixed, and how the runs were made.
fn caption_lines(plan: &Plan) -> Vec<String> {
    let mut fixed = Vec::new();
    if let Ok(point) = crate::sweep::point::point(plan, 0) {
        let swept = |k: Key| plan.keys.contains(&k);
        for (name, value) in &point.parameters {
            let by_gamma = plan.keys.contains(&Key::Gamma) && *name == "I1";
            if !swept(Key::Param(name)) && !by_gamma {
                fixed.push((*name, *value));
            }
        }
        for (name, value) in &point.initial {
            if !swept(Key::Init(name)) {
                fixed.push((*name, *value));
            }
        }
    }
    let mut text = caption::assignments(&fixed);
    if plan.keys.contains(&Key::Gamma) {
        text.push_str(", I₁ = γ I₃");
    }
    let a = &plan.args.integration;
    text.push_str(&format!(
        ", t_end = {} s, rtol = {}",
        crate::figures::plot::ticks::significant(a.t_end, 6),
        crate::figures::plot::ticks::significant(a.rtol, 3)
    ));
    caption::wrap(&text, 110)
}

impl Figure for PhaseMap {
    fn size(&self) -> (u32, u32) {
        SIZE
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        k: Scale,
    ) -> Result<(), String> {
        let error = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        let (head, rest) = root.split_vertically(k.px(HEAD));
        k.draw_text(
            &head,
            "Phase diagram: what becomes of each run by its end time",
            &k.font(17.0).color(&BLACK),
            (k.at(20), k.at(10)),
        )
        .map_err(error)?;
        for (i, line) in self.caption.iter().take(2).enumerate() {
            k.draw_text(
                &head,
                line,
                &k.font(14.0).color(&BLACK),
                (k.at(20), k.at(34 + 19 * i as i32)),
            )
            .map_err(error)?;
        }
        let (band, main) = rest.split_vertically(k.px(LEGEND));
        let mut entries: Vec<(String, Mark)> = crate::sweep::classify::Class::ALL
            .iter()
            .zip(self.counts)
            .filter(|(_, n)| *n > 0)
            .map(|(c, n)| {
                (
                    format!("{} ({n})", c.name().replace('_', " ")),
                    Mark::Dot(class_colour(Some(*c))),
                )
            })
            .collect();
        for (label, colour, _) in &self.boundaries {
            let shown = if *colour == WHITE { BLACK } else { *colour };
            entries.push((label.clone(), Mark::Line(shown.stroke_width(k.px(2)))));
        }
        if let Some(rtol) = self.check_rtol {
            let n = self.marked.iter().filter(|m| **m).count();
            entries.push((
                format!(
                    "another class at rtol = {} ({n})",
                    crate::figures::plot::ticks::significant(rtol, 3)
                ),
                Mark::Cross(BLACK),
            ));
        }
        legend(&band, &entries, 4, 20, k)?;
        let (x_low, x_high) = (self.x.edges[0], self.x.edges[self.x.edges.len() - 1]);
        let (y_low, y_high) = (self.y.edges[0], self.y.edges[self.y.edges.len() - 1]);
        let x = linear(
            x_low,
            x_high,
            8,
            Quantity {
                symbol: &self.x.label,
                unit: "",
            },
        );
        let y = linear(
            y_low,
            y_high,
            8,
            Quantity {
                symbol: &self.y.label,
                unit: "",
            },
        );
        let margins = Margins {
            top: 8,
            right: 30,
            bottom: 60,
            left: 100,
        };
        let map = chart(&main, &x, &y, k, margins, true)?;
        let plotting = map.plotting_area();
        let ny = self.y.values.len();
        for i in 0..self.x.values.len() {
            // one rectangle for each run of cells of one class up a column
            let mut j = 0;
            while j < ny {
                let class = self.cells[i * ny + j];
                let mut top = j + 1;
                while top < ny && self.cells[i * ny + top] == class {
                    top += 1;
                }
                // overlapping the next cells by half a cell, drawn over it
                // next: no seams between abutting rectangles in the SVG
                let right = self.x.edges[i + 1] + 0.5 * (self.x.edges[i + 1] - self.x.edges[i]);
                let up = self.y.edges[top] + 0.5 * (self.y.edges[top] - self.y.edges[top - 1]);
                plotting
                    .draw(&Rectangle::new(
                        [(self.x.edges[i], self.y.edges[j]), (right, up)],
                        class_colour(class).filled(),
                    ))
                    .map_err(error)?;
                j = top;
            }
        }
        for (_, colour, segments) in &self.boundaries {
            for (a, b) in segments {
                k.polyline(plotting, &[*a, *b], colour.stroke_width(k.px(2)))?;
            }
        }
        // a cross on each cell whose class changes under --check, over a
        // third of the cell either way from its centre
        for i in 0..self.x.values.len() {
            for j in (0..ny).filter(|&j| self.marked[i * ny + j]) {
                let (x0, x1) = (self.x.edges[i], self.x.edges[i + 1]);
                let (y0, y1) = (self.y.edges[j], self.y.edges[j + 1]);
                let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
                let (rx, ry) = ((x1 - x0) / 3.0, (y1 - y0) / 3.0);
                let style = BLACK.stroke_width(k.px(2));
                k.polyline(plotting, &[(cx - rx, cy - ry), (cx + rx, cy + ry)], style)?;
                k.polyline(plotting, &[(cx - rx, cy + ry), (cx + rx, cy - ry)], style)?;
            }
        }
        chart::frame(&main, &map, &x, &y, k)?;
        Ok(())
    }
}
