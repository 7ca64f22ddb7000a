//! Drawing labels: the markup of [`super::markup`] measured with the font's own advances and
//! kerning, each piece drawn at its offset and size.
//!
//! On a bitmap every glyph is rasterised with `ab_glyph` at its exact (sub-pixel) position on
//! one common baseline, with coverage as alpha (anti-aliased). This replaces the plotting
//! crate's text rasteriser, which truncates each glyph's vertical offset `size/2 + top` to an
//! integer toward zero: glyphs whose top lies below the middle of the line (the full stop)
//! are truncated up and the others down, so "0.2" was drawn with a raised dot, "0·2". In SVG
//! each piece is a `<text>` element of its size at its offset (the backend's text element;
//! the viewer's font draws it).
//!
//! Sizes are em sizes in pixels. The SVG backend writes a text of size `s` as
//! `font-size = s/1.24` and puts the baseline [`ASCENT`] em below the top of the text, so
//! the style handed to a backend reports `1.24·em` and the bitmap rasteriser uses the same
//! baseline.

use super::font::{face, FAMILY};
use super::markup::{layout, Line, ASCENT};
use ab_glyph::{point, Font, FontRef, PxScale, ScaleFont};
use plotters::coord::Shift;
use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendTextStyle, DrawingErrorKind, FontFamily, FontTransform,
};
use std::convert::Infallible;

/// The factor by which the SVG backend divides a text size to get its `font-size`.
const SVG_SIZE_FACTOR: f64 = 1.24;
/// Height of the middle of a base-size capital above the baseline, as a fraction of the size
/// (DejaVu Sans' cap height 0.73 em, halved): what a vertically centred text centres.
const CAP_MIDDLE: f64 = 0.365;

/// The `ab_glyph` scale that gives an em of `em` pixels.
fn px_scale(face: &FontRef<'static>, em: f64) -> PxScale {
    let units = face.units_per_em().unwrap_or(1000.0);
    PxScale::from((em * f64::from(face.height_unscaled()) / f64::from(units)) as f32)
}

/// Advance width in pixels of plain `text` at em size `em` (kerning included).
pub fn advance(face: &FontRef<'static>, text: &str, em: f64) -> f64 {
    let font = face.as_scaled(px_scale(face, em));
    let mut width = 0.0f32;
    let mut previous = None;
    for c in text.chars() {
        let id = font.glyph_id(c);
        if let Some(p) = previous {
            width += font.kern(p, id);
        }
        width += font.h_advance(id);
        previous = Some(id);
    }
    f64::from(width)
}

/// `markup` laid out at em size `size` with the drawing font's advances.
pub fn measure(markup: &str, size: f64) -> Result<Line, String> {
    let face = face().map_err(|e| e.to_string())?;
    Ok(layout(markup, size, |t, s| advance(&face, t, s)))
}

/// A label's look: em size, colour, and whether it reads upward (rotated a quarter turn
/// counter-clockwise, as a vertical axis label).
#[derive(Debug, Clone, Copy)]
pub struct Look {
    /// Em size of the base text, pixels.
    pub size: f64,
    /// Colour.
    pub colour: RGBColor,
    /// Reads upward.
    pub upward: bool,
}

impl Look {
    /// Black horizontal text of em size `size`.
    pub fn new(size: f64) -> Self {
        Self {
            size,
            colour: BLACK,
            upward: false,
        }
    }

    /// The same text reading upward.
    pub fn upward(mut self) -> Self {
        self.upward = true;
        self
    }
}

/// Draws `markup` on `area` with `look`, its box anchored at `at` by `anchor` (horizontal:
/// start, middle, end of the advance width; vertical: top of the box, middle of a base
/// capital, bottom of the box; for upward text "horizontal" is along the text).
pub fn draw_markup<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    markup: &str,
    look: Look,
    at: (i32, i32),
    anchor: Pos,
) -> Result<(), String> {
    let face = face().map_err(|e| e.to_string())?;
    let line = layout(markup, look.size, |t, s| advance(&face, t, s));
    let bx = match anchor.h_pos {
        HPos::Left => 0.0,
        HPos::Center => -line.width / 2.0,
        HPos::Right => -line.width,
    };
    let by = match anchor.v_pos {
        VPos::Top => line.ascent,
        VPos::Center => CAP_MIDDLE * look.size,
        VPos::Bottom => -line.descent,
    };
    for piece in &line.pieces {
        // Top-left of the piece in the text's own frame (y down), then on the canvas.
        let (fx, fy) = (bx + piece.x, by - piece.rise - ASCENT * piece.size);
        let (dx, dy) = if look.upward { (fy, -fx) } else { (fx, fy) };
        let placed = Placed {
            at: [(at.0 + dx.round() as i32, at.1 + dy.round() as i32)],
            text: &piece.text,
            style: GlyphStyle {
                face: face.clone(),
                em: piece.size,
                colour: look.colour,
                upward: look.upward,
            },
        };
        area.draw(&placed).map_err(|e| format!("{e:?}"))?;
    }
    Ok(())
}

/// One piece of text at its top-left corner.
struct Placed<'a> {
    at: [(i32, i32); 1],
    text: &'a str,
    style: GlyphStyle,
}

impl<'b> PointCollection<'b, (i32, i32)> for &'b Placed<'_> {
    type Point = &'b (i32, i32);
    type IntoIter = &'b [(i32, i32); 1];
    fn point_iter(self) -> Self::IntoIter {
        &self.at
    }
}

impl<DB: DrawingBackend> Drawable<DB> for Placed<'_> {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut points: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        match points.next() {
            Some(at) => backend.draw_text(self.text, &self.style, at),
            None => Ok(()),
        }
    }
}

/// The text style handed to a backend: the SVG backend reads its family, size, colour and
/// rotation; a bitmap backend calls [`BackendTextStyle::draw`], which rasterises the glyphs.
#[derive(Clone)]
struct GlyphStyle {
    face: FontRef<'static>,
    em: f64,
    colour: RGBColor,
    upward: bool,
}

impl BackendTextStyle for GlyphStyle {
    type FontError = Infallible;

    fn color(&self) -> BackendColor {
        BackendColor {
            alpha: 1.0,
            rgb: (self.colour.0, self.colour.1, self.colour.2),
        }
    }

    fn size(&self) -> f64 {
        SVG_SIZE_FACTOR * self.em
    }

    fn transform(&self) -> FontTransform {
        if self.upward {
            FontTransform::Rotate270
        } else {
            FontTransform::None
        }
    }

    fn family(&self) -> FontFamily<'_> {
        FontFamily::from(FAMILY)
    }

    fn layout_box(&self, text: &str) -> Result<((i32, i32), (i32, i32)), Infallible> {
        let width = advance(&self.face, text, self.em).ceil() as i32;
        Ok(((0, 0), (width, self.em.ceil() as i32)))
    }

    fn draw<E, DrawFunc: FnMut(i32, i32, BackendColor) -> Result<(), E>>(
        &self,
        text: &str,
        pos: BackendCoord,
        mut draw: DrawFunc,
    ) -> Result<Result<(), E>, Infallible> {
        let scale = px_scale(&self.face, self.em);
        let font = self.face.as_scaled(scale);
        let baseline = pos.1 as f32 + (ASCENT * self.em) as f32;
        let mut x = pos.0 as f32;
        let mut previous = None;
        let (r, g, b) = (self.colour.0, self.colour.1, self.colour.2);
        for c in text.chars() {
            let id = font.glyph_id(c);
            if let Some(p) = previous {
                x += font.kern(p, id);
            }
            let glyph = id.with_scale_and_position(scale, point(x, baseline));
            if let Some(outline) = self.face.outline_glyph(glyph) {
                let bounds = outline.px_bounds();
                let (x0, y0) = (bounds.min.x as i32, bounds.min.y as i32);
                let mut result = Ok(());
                outline.draw(|gx, gy, coverage| {
                    if result.is_ok() && coverage > 0.0 {
                        let colour = BackendColor {
                            alpha: f64::from(coverage.min(1.0)),
                            rgb: (r, g, b),
                        };
                        result = draw(x0 + gx as i32, y0 + gy as i32, colour);
                    }
                });
                if let Err(e) = result {
                    return Ok(Err(e));
                }
            }
            x += font.h_advance(id);
            previous = Some(id);
        }
        Ok(Ok(()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    /// The lowest row with ink of at least half coverage in each of the column ranges.
    fn lowest_rows(pixels: &HashMap<(i32, i32), f64>, ranges: &[(f64, f64)]) -> Vec<i32> {
        ranges
            .iter()
            .map(|&(a, b)| {
                pixels
                    .iter()
                    .filter(|(&(x, _), &c)| c >= 0.5 && f64::from(x) >= a && f64::from(x) < b)
                    .map(|(&(_, y), _)| y)
                    .max()
                    .unwrap_or(i32::MIN)
            })
            .collect()
    }

    #[test]
    fn the_full_stop_sits_on_the_baseline_of_the_digits() {
        let face = face().unwrap();
        for em in [9.0, 11.5, 13.0, 34.5] {
            let style = GlyphStyle {
                face: face.clone(),
                em,
                colour: BLACK,
                upward: false,
            };
            let mut pixels = HashMap::new();
            style
                .draw("0.2", (0, 0), |x, y, c| {
                    pixels.insert((x, y), c.alpha);
                    Ok::<(), ()>(())
                })
                .unwrap()
                .unwrap();
            let zero = advance(&face, "0", em);
            let dot = advance(&face, "0.", em);
            let rows = lowest_rows(&pixels, &[(0.0, zero), (zero, dot), (dot, 3.0 * em)]);
            // "." and the flat-bottomed "2" end on one row (its lower edge at the baseline, ASCENT·em below
            // the top); the round "0" overshoots it by less than a pixel.
            assert_eq!(rows[2], rows[1], "em {em}: {rows:?}");
            assert!((rows[0] - rows[1]).abs() <= 1, "em {em}: {rows:?}");
            let baseline = ASCENT * em;
            assert!(
                (f64::from(rows[1] + 1) - baseline).abs() <= 1.0,
                "em {em}: {rows:?}"
            );
        }
    }

    #[test]
    fn measured_markup_is_narrower_where_scripts_shrink() {
        // "u_s" is "u" then "s" at 0.7 size: narrower than "us" by 0.3 of the advance of "s".
        let face = face().unwrap();
        let full = advance(&face, "us", 20.0);
        let line = measure("u_s", 20.0).unwrap();
        let s = advance(&face, "s", 20.0);
        assert!(
            (full - line.width - 0.3 * s).abs() < 0.05,
            "{full} {} {s}",
            line.width
        );
    }
}
