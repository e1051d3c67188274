//! A chart on our own [`Axis`]es: grid lines at the ticks, inside the
//! plotting area only; tick marks and labels outside it; a frame around it;
//! the axis labels (the y label turned upright).

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::FontTransform;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::figures::plot::backend::Scale;
use crate::figures::plot::ticks::Axis;

/// A chart on two linear axes.
pub type Chart<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// The grid's colour.
pub const GRID: RGBColor = RGBColor(225, 225, 225);

/// The space around the plotting area (nominal pixels).
#[derive(Debug, Clone, Copy)]
pub struct Margins {
    /// Above the plotting area.
    pub top: u32,
    /// Right of it.
    pub right: u32,
    /// Below it, for the x tick labels and the x label.
    pub bottom: u32,
    /// Left of it, for the y tick labels and the y label.
    pub left: u32,
}

/// Builds a chart on `area` over the axes `x` and `y` and draws its grid,
/// ticks, labels and frame; `x_labels: false` leaves out the x tick labels
/// and the x label (a panel above another with the same x axis).
pub fn chart<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    x: &Axis,
    y: &Axis,
    k: Scale,
    margins: Margins,
    x_labels: bool,
) -> Result<Chart<'a, DB>, String> {
    let error = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let chart = ChartBuilder::on(area)
        .margin_top(k.px(margins.top))
        .margin_right(k.px(margins.right))
        .x_label_area_size(k.px(margins.bottom))
        .y_label_area_size(k.px(margins.left))
        .build_cartesian_2d(x.low..x.high, y.low..y.high)
        .map_err(|e| e.to_string())?;
    let inside = |axis: &Axis, v: f64| {
        let slack = 1e-9 * (axis.high - axis.low);
        v >= axis.low - slack && v <= axis.high + slack
    };
    let plotting = chart.plotting_area();
    // the grid, drawn on the plotting area (which clips it)
    for (v, _) in x.ticks.iter().filter(|(v, _)| inside(x, *v)) {
        plotting
            .draw(&PathElement::new(
                [(*v, y.low), (*v, y.high)],
                GRID.stroke_width(k.px(1)),
            ))
            .map_err(error)?;
    }
    for (v, _) in y.ticks.iter().filter(|(v, _)| inside(y, *v)) {
        plotting
            .draw(&PathElement::new(
                [(x.low, *v), (x.high, *v)],
                GRID.stroke_width(k.px(1)),
            ))
            .map_err(error)?;
    }
    // the ticks and their labels, in the area's own pixels
    let base = area.get_base_pixel();
    let at = |px: (i32, i32)| (px.0 - base.0, px.1 - base.1);
    let (left, bottom) = at(chart.backend_coord(&(x.low, y.low)));
    let (right, top) = at(chart.backend_coord(&(x.high, y.high)));
    let black = BLACK.stroke_width(k.px(1));
    let mark = k.at(5);
    let label = k.font(14.0).color(&BLACK);
    for (v, text) in x.ticks.iter().filter(|(v, _)| inside(x, *v)) {
        let (px, _) = at(chart.backend_coord(&(*v, y.low)));
        area.draw(&PathElement::new(
            [(px, bottom), (px, bottom - mark)],
            black,
        ))
        .map_err(error)?;
        area.draw(&PathElement::new([(px, top), (px, top + mark)], black))
            .map_err(error)?;
        if x_labels {
            let style = label.pos(Pos::new(HPos::Center, VPos::Top));
            k.draw_text(area, text, &style, (px, bottom + k.at(6)))
                .map_err(error)?;
        }
    }
    for (v, text) in y.ticks.iter().filter(|(v, _)| inside(y, *v)) {
        let (_, py) = at(chart.backend_coord(&(x.low, *v)));
        area.draw(&PathElement::new([(left, py), (left + mark, py)], black))
            .map_err(error)?;
        area.draw(&PathElement::new([(right, py), (right - mark, py)], black))
            .map_err(error)?;
        let style = label.pos(Pos::new(HPos::Right, VPos::Center));
        area.draw_text(text, &style, (left - k.at(6), py))
            .map_err(error)?;
    }
    frame(area, &chart, x, y, k)?;
    let desc = k.font(15.0).color(&BLACK);
    if x_labels {
        let style = desc.pos(Pos::new(HPos::Center, VPos::Bottom));
        let height = area.dim_in_pixel().1 as i32;
        k.draw_text(
            area,
            &x.label,
            &style,
            ((left + right) / 2, height - k.at(4)),
        )
        .map_err(error)?;
    }
    let style = desc
        .transform(FontTransform::Rotate270)
        .pos(Pos::new(HPos::Center, VPos::Top));
    k.draw_text(area, &y.label, &style, (k.at(6), (top + bottom) / 2))
        .map_err(error)?;
    Ok(chart)
}

/// Draws the frame around the plotting area of `chart` (again, over what was
/// drawn in it).
pub fn frame<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart<'_, DB>,
    x: &Axis,
    y: &Axis,
    k: Scale,
) -> Result<(), String> {
    let base = area.get_base_pixel();
    let at = |px: (i32, i32)| (px.0 - base.0, px.1 - base.1);
    let (left, bottom) = at(chart.backend_coord(&(x.low, y.low)));
    let (right, top) = at(chart.backend_coord(&(x.high, y.high)));
    area.draw(&Rectangle::new(
        [(left, top), (right, bottom)],
        BLACK.stroke_width(k.px(1)),
    ))
    .map_err(|e| e.to_string())
}
