//! A legend drawn in its own band of the figure, where it hides no data: a
//! short line in each entry's style and its label, in columns.

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::figures::plot::backend::Scale;

/// How an entry is drawn.
#[derive(Debug, Clone, Copy)]
pub enum Mark {
    /// A line in this style.
    Line(ShapeStyle),
    /// A dot of this colour.
    Dot(RGBColor),
    /// A cross (×) of this colour.
    Cross(RGBColor),
}

/// Draws `entries` on `area` in `columns` columns from its top left
/// (`left` nominal pixels in), a row every 20 nominal pixels.
pub fn legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, Mark)],
    columns: usize,
    left: i32,
    k: Scale,
) -> Result<(), String> {
    let error = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let columns = columns.max(1);
    let width = area.dim_in_pixel().0 as i32 - k.at(left);
    let column_width = width / columns as i32;
    let style = k
        .font(13.0)
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (i, (label, mark)) in entries.iter().enumerate() {
        let x = k.at(left) + column_width * (i % columns) as i32;
        let y = k.at(10 + 20 * (i / columns) as i32);
        match mark {
            Mark::Line(line) => area
                .draw(&PathElement::new([(x, y), (x + k.at(26), y)], *line))
                .map_err(error)?,
            Mark::Dot(colour) => area
                .draw(&Circle::new((x + k.at(13), y), k.px(4), colour.filled()))
                .map_err(error)?,
            Mark::Cross(colour) => {
                let (cx, r) = (x + k.at(13), k.at(5));
                let style = colour.stroke_width(k.px(2));
                for (a, b) in [
                    ((cx - r, y - r), (cx + r, y + r)),
                    ((cx - r, y + r), (cx + r, y - r)),
                ] {
                    area.draw(&PathElement::new([a, b], style)).map_err(error)?;
                }
            }
        }
        k.draw_text(area, label, &style, (x + k.at(32), y))
            .map_err(error)?;
    }
    Ok(())
}
