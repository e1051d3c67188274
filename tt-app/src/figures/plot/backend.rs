//! One drawing, two files: a [`Figure`] draws itself on any plotters backend,
//! and [`render`] writes it as SVG or PNG (chosen by the path's extension).
//!
//! plotters' backends place everything at whole pixels, which makes a curve
//! step visibly. Both outputs are therefore drawn [`SCALE`] times larger than
//! their nominal size: the SVG keeps the large coordinates under a `viewBox`
//! of the nominal width and height (quarter-pixel precision), the PNG is
//! drawn at [`SCALE`] and averaged down to twice the nominal size (smooth
//! edges, and enough pixels to print). Text is laid out (and, in the PNG,
//! drawn) with DejaVu Sans, embedded in the binary; the SVG names the same
//! family, with `sans-serif` as the fallback.

use std::path::Path;
use std::sync::Once;

use plotters::coord::{CoordTranslate, Shift};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos};
use plotters::style::{FontDesc, FontFamily, FontStyle, TextStyle};

/// How many drawing units make a pixel of the nominal size.
pub const SCALE: u32 = 4;

/// The PNG's pixels per nominal pixel.
pub const PNG_ZOOM: u32 = 2;

/// The font family the figures name: the embedded DejaVu Sans.
pub const FONT: &str = "DejaVu Sans, sans-serif";

/// The format of a figure file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImageFormat {
    /// Scalable vector graphics (`.svg`).
    Svg,
    /// A bitmap (`.png`), at twice the nominal size.
    Png,
}

/// The format of `path` by its extension (either case); an error naming
/// `flag`, the path and the extension otherwise.
///
/// ```
/// use std::path::Path;
/// use tt_app::figures::plot::backend::{image_format, ImageFormat};
/// assert_eq!(image_format("--plot", Path::new("a.PNG")), Ok(ImageFormat::Png));
/// assert!(image_format("--plot", Path::new("a.pdf")).unwrap_err().contains("\"pdf\""));
/// ```
pub fn image_format(flag: &str, path: &Path) -> Result<ImageFormat, String> {
    let extension = path.extension().map(|e| e.to_string_lossy().to_lowercase());
    match extension.as_deref() {
        Some("svg") => Ok(ImageFormat::Svg),
        Some("png") => Ok(ImageFormat::Png),
        Some(other) => Err(format!(
            "{flag} {}: unknown extension \"{other}\"; the figure is written as SVG (.svg) or PNG (.png)",
            path.display()
        )),
        None => Err(format!(
            "{flag} {}: no extension; the figure is written as SVG (.svg) or PNG (.png)",
            path.display()
        )),
    }
}

/// Lengths in drawing units (`k.px(2)` is two nominal pixels), and what the
/// backend needs done its own way.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Scale {
    /// Drawing units per nominal pixel.
    pub k: u32,
    /// Drawing on a bitmap: wide lines are drawn segment by segment
    /// (plotters fills a wide path as one polygon, which leaves holes where
    /// a curve folds back), and combining dots, which its text drawing
    /// places beside the letter, are drawn over it ([`Scale::draw_text`]).
    pub bitmap: bool,
}

impl Scale {
    /// `pixels` nominal pixels in drawing units.
    pub fn px(self, pixels: u32) -> u32 {
        pixels * self.k
    }

    /// `pixels` nominal pixels as a signed coordinate.
    pub fn at(self, pixels: i32) -> i32 {
        pixels * self.k as i32
    }

    /// The figures' font at `size` nominal pixels.
    pub fn font(self, size: f64) -> FontDesc<'static> {
        FontDesc::new(
            FontFamily::Name(FONT),
            size * self.k as f64,
            FontStyle::Normal,
        )
    }

    /// Draws `text` on `area` as `area.draw_text` does, except that on a
    /// bitmap a combining dot above (θ̇, φ̇), which plotters would put beside
    /// its letter, is drawn over it: the text without the dot, then a
    /// spacing dot (˙) centred over the letter and raised to clear its
    /// ascender, in the text's direction.
    pub fn draw_text<DB: DrawingBackend>(
        self,
        area: &DrawingArea<DB, Shift>,
        text: &str,
        style: &TextStyle,
        pos: (i32, i32),
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        const DOT: char = '\u{307}';
        if !self.bitmap || !text.contains(DOT) {
            return area.draw_text(text, style, pos);
        }
        let letters: String = text.chars().filter(|&c| c != DOT).collect();
        area.draw_text(&letters, style, pos)?;
        let width = |t: &str| -> Result<i32, DrawingAreaErrorKind<DB::ErrorType>> {
            Ok(area.estimate_text_size(t, style)?.0 as i32)
        };
        let total = width(&letters)?;
        let start = match style.pos.h_pos {
            HPos::Left => 0,
            HPos::Center => -total / 2,
            HPos::Right => -total,
        };
        let size = style.font.get_size();
        let transform = style.font.get_transform();
        let dot_style = TextStyle {
            pos: Pos::new(HPos::Center, style.pos.v_pos),
            ..style.clone()
        };
        let mut before = String::new();
        let mut chars = text.chars().peekable();
        while let Some(c) = chars.next() {
            if c == DOT {
                continue;
            }
            if chars.peek() == Some(&DOT) {
                let along = start + width(&before)? + width(&c.to_string())? / 2;
                let (dx, dy) = transform.transform(along, -(0.2 * size) as i32);
                area.draw_text("˙", &dot_style, (pos.0 + dx, pos.1 + dy))?;
            }
            before.push(c);
        }
        Ok(())
    }

    /// Draws the polyline `points` (drawing coordinates of `area`) in `style`.
    pub fn polyline<DB: DrawingBackend, CT: CoordTranslate>(
        self,
        area: &DrawingArea<DB, CT>,
        points: &[CT::From],
        style: ShapeStyle,
    ) -> Result<(), String>
    where
        CT::From: Clone,
    {
        let error = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
        if !self.bitmap || style.stroke_width <= 1 {
            return area
                .draw(&PathElement::new(points.to_vec(), style))
                .map_err(error);
        }
        let radius = style.stroke_width / 2;
        for pair in points.windows(2) {
            area.draw(&PathElement::new(pair.to_vec(), style))
                .map_err(error)?;
            area.draw(&Circle::new(pair[1].clone(), radius, style.filled()))
                .map_err(error)?;
        }
        Ok(())
    }
}

/// A figure: its nominal size and how it draws itself.
pub trait Figure {
    /// The nominal size (pixels): the SVG's width and height, half the PNG's.
    fn size(&self) -> (u32, u32);

    /// Draws the figure on `root`, whose size is [`Figure::size`] in units of `k`.
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        k: Scale,
    ) -> Result<(), String>;
}

/// Makes the embedded font known to plotters (once).
fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is part of the binary; should it not load, drawing text
        // fails with an error instead.
        let _ = plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular());
    });
}

/// The figure as the bytes of a file of `format`.
pub fn render<F: Figure>(figure: &F, format: ImageFormat) -> Result<Vec<u8>, String> {
    match format {
        ImageFormat::Svg => render_svg(figure).map(String::into_bytes),
        ImageFormat::Png => render_png(figure),
    }
}

/// The figure as SVG text: drawn at [`SCALE`], shown at the nominal size.
pub fn render_svg<F: Figure>(figure: &F) -> Result<String, String> {
    register_font();
    let (width, height) = figure.size();
    let big = (width * SCALE, height * SCALE);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, big).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        figure.draw(
            &root,
            Scale {
                k: SCALE,
                bitmap: false,
            },
        )?;
        root.present().map_err(|e| e.to_string())?;
    }
    let drawn = format!("<svg width=\"{}\" height=\"{}\" ", big.0, big.1);
    let shown = format!("<svg width=\"{width}\" height=\"{height}\" ");
    if !svg.contains(&drawn) {
        return Err("the SVG backend wrote an unexpected header".into());
    }
    Ok(svg.replacen(&drawn, &shown, 1))
}

/// The figure as a PNG file: drawn at [`SCALE`] and averaged down to
/// [`PNG_ZOOM`] times the nominal size.
pub fn render_png<F: Figure>(figure: &F) -> Result<Vec<u8>, String> {
    register_font();
    let (width, height) = figure.size();
    let big = (width * SCALE, height * SCALE);
    let mut pixels = vec![255u8; big.0 as usize * big.1 as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, big).into_drawing_area();
        figure.draw(
            &root,
            Scale {
                k: SCALE,
                bitmap: true,
            },
        )?;
        root.present().map_err(|e| e.to_string())?;
    }
    let factor = SCALE / PNG_ZOOM;
    let small = (width * PNG_ZOOM, height * PNG_ZOOM);
    let pixels = shrink(&pixels, big, factor);
    encode_png(&pixels, small)
}

/// An RGB image of `size` averaged over blocks of `factor` × `factor` pixels.
pub fn shrink(pixels: &[u8], size: (u32, u32), factor: u32) -> Vec<u8> {
    let (w, h) = (size.0 as usize, size.1 as usize);
    let f = factor.max(1) as usize;
    let (sw, sh) = (w / f, h / f);
    let mut sums = vec![0u32; sw * 3];
    let mut out = Vec::with_capacity(sw * sh * 3);
    for row in 0..sh {
        sums.iter_mut().for_each(|s| *s = 0);
        for y in row * f..row * f + f {
            let line = &pixels[y * w * 3..(y + 1) * w * 3];
            for (x, rgb) in line.chunks_exact(3).take(sw * f).enumerate() {
                let cell = x / f * 3;
                sums[cell] += u32::from(rgb[0]);
                sums[cell + 1] += u32::from(rgb[1]);
                sums[cell + 2] += u32::from(rgb[2]);
            }
        }
        let area = (f * f) as u32;
        out.extend(sums.iter().map(|s| ((s + area / 2) / area) as u8));
    }
    out
}

/// RGB pixels as a PNG file.
fn encode_png(pixels: &[u8], (width, height): (u32, u32)) -> Result<Vec<u8>, String> {
    let mut file = Vec::new();
    let mut encoder = png::Encoder::new(&mut file, width, height);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(pixels).map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())?;
    Ok(file)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_by_extension() {
        assert_eq!(
            image_format("--plot", Path::new("a.svg")),
            Ok(ImageFormat::Svg)
        );
        assert_eq!(
            image_format("--plot", Path::new("d/a.Png")),
            Ok(ImageFormat::Png)
        );
        let error = image_format("--output", Path::new("f.jpeg")).unwrap_err();
        assert!(
            error.contains("--output f.jpeg") && error.contains("\"jpeg\""),
            "{error}"
        );
        assert!(image_format("--plot", Path::new("svg")).is_err());
    }

    #[test]
    fn shrinking_averages_blocks() {
        // 4 x 2 pixels: two 2 x 2 blocks, black and white
        let mut pixels = vec![0u8; 4 * 2 * 3];
        for y in 0..2 {
            for x in 2..4 {
                pixels[(y * 4 + x) * 3..(y * 4 + x) * 3 + 3].copy_from_slice(&[255, 255, 255]);
            }
        }
        pixels[0] = 100; // one red sample of the black block
        let small = shrink(&pixels, (4, 2), 2);
        assert_eq!(small, [25, 0, 0, 255, 255, 255]);
    }
}
