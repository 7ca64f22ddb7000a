//! The renderer: draws any [`Figure`] as PNG and SVG with the `plotters` crate.
//!
//! Layout: the figure title on top, the panels on a grid of `Figure::columns` columns filled
//! row by row ([`layout::PANEL_WIDTH`] × [`layout::PANEL_HEIGHT`] logical pixels each), the
//! table below them. All text is markup ([`markup`]) drawn by [`text`] with a TrueType font
//! loaded at run time ([`font`]). Both formats are rendered to memory; [`crate::output`] writes
//! them atomically.
//!
//! Resolution: a logical pixel is 1/[`DEFAULT_DPI`] inch, so the default PNG has the layout's
//! pixel size; [`png_at`] draws at `dpi` dots per inch (every length times `dpi/100`) and
//! records the density in the PNG's `pHYs` chunk. Anti-aliasing: the plotting crate's bitmap
//! backend draws lines, dashes and markers without it, so the PNG is drawn at [`SUPERSAMPLING`]
//! times its size and each block of that many pixels squared averaged into one pixel. The
//! enlarged canvas is drawn in horizontal bands of at most [`BAND_PIXELS`] pixels ([`band`]:
//! the whole figure is drawn once per band, each band keeping its own rows), so memory stays
//! bounded at any density. Glyphs carry their own coverage. The SVG is drawn at the default
//! scale; its viewer anti-aliases.

pub mod band;
pub mod colour;
pub mod coord;
pub mod font;
pub mod layout;
pub mod legend;
pub mod markup;
pub mod panel;
pub mod table;
pub mod text;

use crate::model::Figure;
use crate::FigureError;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Dots per inch of the default PNG: a logical pixel of the layout is one pixel.
pub const DEFAULT_DPI: u32 = 100;
/// The densities [`png_at`] accepts.
pub const DPI_RANGE: std::ops::RangeInclusive<u32> = 50..=1200;
/// The supersampling factor: the PNG is drawn this many times larger, then averaged down.
pub const SUPERSAMPLING: u32 = 3;
/// Largest band of the enlarged canvas drawn at once, in pixels (48 MB of RGB).
pub const BAND_PIXELS: u64 = 16_000_000;
/// Em size of the figure title, logical pixels.
const TITLE_SIZE: f64 = 17.0;

/// Size of the canvas of `fig` in pixels at the default density (loads the font, which
/// measures the table).
pub fn size(fig: &Figure) -> Result<(u32, u32), FigureError> {
    size_scaled(fig, 1.0)
}

fn size_scaled(fig: &Figure, k: f64) -> Result<(u32, u32), FigureError> {
    font_ready(fig)?;
    let table_width = match &fig.table {
        Some(t) => table::table_width(t, k).map_err(|reason| draw_error(fig, "png", reason))?,
        None => 0,
    };
    Ok(layout::canvas_size_scaled(fig, table_width, k))
}

/// `fig` as PNG bytes (8-bit RGB) at the default density.
pub fn png(fig: &Figure) -> Result<Vec<u8>, FigureError> {
    png_at(fig, DEFAULT_DPI)
}

/// `fig` as PNG bytes (8-bit RGB) at `dpi` dots per inch ([`DPI_RANGE`]).
pub fn png_at(fig: &Figure, dpi: u32) -> Result<Vec<u8>, FigureError> {
    if !DPI_RANGE.contains(&dpi) {
        return Err(FigureError::Dpi {
            value: dpi,
            min: *DPI_RANGE.start(),
            max: *DPI_RANGE.end(),
        });
    }
    let s = SUPERSAMPLING;
    let k = f64::from(dpi) / f64::from(DEFAULT_DPI) * f64::from(s);
    let (bw, bh) = size_scaled(fig, k)?;
    let (w, h) = (bw / s, bh / s);
    let rgb = draw_in_bands(fig, k, (bw, bh), s, band_rows(bw, s))?;
    let mut bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut bytes, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        // The best deflate with a filter chosen per row: the anti-aliased figures compress 3.5×
        // smaller than with the crate's default, for a fraction of their drawing time.
        encoder.set_compression(png::Compression::Best);
        encoder.set_adaptive_filter(png::AdaptiveFilterType::Adaptive);
        let per_metre = (f64::from(dpi) / 0.0254).round() as u32;
        encoder.set_pixel_dims(Some(png::PixelDimensions {
            xppu: per_metre,
            yppu: per_metre,
            unit: png::Unit::Meter,
        }));
        let mut writer = encoder
            .write_header()
            .map_err(|e| draw_error(fig, "png", e.to_string()))?;
        writer
            .write_image_data(&rgb)
            .map_err(|e| draw_error(fig, "png", e.to_string()))?;
    }
    Ok(bytes)
}

/// Output rows per band for an enlarged canvas `big_width` pixels wide: as many as keep a band
/// within [`BAND_PIXELS`], at least one.
fn band_rows(big_width: u32, s: u32) -> u32 {
    let rows = BAND_PIXELS / (u64::from(big_width) * u64::from(s)).max(1);
    (rows as u32).max(1)
}

/// Draws `fig` at scale `k` on a canvas of `big` pixels band by band, `rows` output rows
/// (`rows · s` canvas rows) at a time, and averages each band down by `s`: the RGB image of
/// `big / s` pixels.
pub fn draw_in_bands(
    fig: &Figure,
    k: f64,
    big: (u32, u32),
    s: u32,
    rows: u32,
) -> Result<Vec<u8>, FigureError> {
    let (bw, bh) = big;
    let (w, h) = (bw / s, bh / s);
    let mut rgb = Vec::with_capacity(w as usize * h as usize * 3);
    let mut first = 0;
    while first < h {
        let n = rows.min(h - first);
        let mut buffer = vec![0u8; bw as usize * (n * s) as usize * 3];
        {
            let inner = BitMapBackend::with_buffer(&mut buffer, (bw, n * s));
            let top = (first * s) as i32;
            let root = band::Band::new(inner, top, big).into_drawing_area();
            draw(&root, fig, k).map_err(|reason| draw_error(fig, "png", reason))?;
            root.present()
                .map_err(|e| draw_error(fig, "png", format!("{e:?}")))?;
        }
        rgb.extend(downsample(
            &buffer,
            bw as usize,
            (w as usize, n as usize),
            s as usize,
        ));
        first += n;
    }
    Ok(rgb)
}

/// The mean of each `s × s` block of the RGB image `big` (`big_width` pixels wide), an image of
/// `size` pixels.
pub fn downsample(big: &[u8], big_width: usize, (w, h): (usize, usize), s: usize) -> Vec<u8> {
    if s == 1 {
        return big[..w * h * 3].to_vec();
    }
    let mut out = vec![0u8; w * h * 3];
    let n = (s * s) as u32;
    for y in 0..h {
        for x in 0..w {
            let mut sum = [0u32; 3];
            for dy in 0..s {
                let row = (y * s + dy) * big_width;
                for dx in 0..s {
                    let i = (row + x * s + dx) * 3;
                    for (c, v) in sum.iter_mut().zip(&big[i..i + 3]) {
                        *c += u32::from(*v);
                    }
                }
            }
            for (c, v) in sum.iter().enumerate() {
                out[(y * w + x) * 3 + c] = ((v + n / 2) / n) as u8;
            }
        }
    }
    out
}

/// `fig` as an SVG document.
pub fn svg(fig: &Figure) -> Result<String, FigureError> {
    let (w, h) = size(fig)?;
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (w, h)).into_drawing_area();
        draw(&root, fig, 1.0).map_err(|reason| draw_error(fig, "svg", reason))?;
        root.present()
            .map_err(|e| draw_error(fig, "svg", format!("{e:?}")))?;
    }
    Ok(text)
}

fn font_ready(fig: &Figure) -> Result<(), FigureError> {
    font::ensure_font()
        .map(|_| ())
        .map_err(|e| FigureError::Draw {
            path: format!("{}.png/.svg", fig.name),
            reason: e.to_string(),
        })
}

fn draw_error(fig: &Figure, ext: &str, reason: String) -> FigureError {
    FigureError::Draw {
        path: format!("{}.{ext}", fig.name),
        reason,
    }
}

/// Draws `fig` on `root` (sized by [`size_scaled`] at the same `k`), lengths scaled by `k`.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &Figure,
    k: f64,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (w, _) = root.dim_in_pixel();
    let title_band = layout::scaled(layout::TITLE_HEIGHT, k) as i32;
    text::draw_markup(
        root,
        &fig.title,
        text::Look::new(TITLE_SIZE * k),
        (w as i32 / 2, title_band / 2),
        Pos::new(HPos::Center, VPos::Center),
    )?;
    let columns = fig.columns.max(1);
    let (pw, ph) = (
        layout::scaled(layout::PANEL_WIDTH, k),
        layout::scaled(layout::PANEL_HEIGHT, k),
    );
    for (i, p) in fig.panels.iter().enumerate() {
        let (r, c) = ((i / columns) as u32, (i % columns) as u32);
        let area = root
            .margin(0, 0, 0, 0)
            .shrink((c * pw, title_band as u32 + r * ph), (pw, ph));
        panel::draw_panel(&area, p, k)?;
    }
    if let Some(t) = &fig.table {
        let margin = layout::scaled(layout::TABLE_MARGIN, k) as i32;
        let y = title_band + layout::panel_rows(fig) as i32 * ph as i32 + margin;
        let tw = table::table_width(t, k)? as i32;
        let x = ((w as i32 - tw) / 2).max(margin);
        table::draw_table(root, t, (x, y), k)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn supersampling_averages_blocks() {
        // A 4 × 2 image of 2 × 2 blocks: black/white halves average to 128 (rounded).
        let mut big = vec![0u8; 4 * 2 * 3];
        for y in 0..2 {
            for x in [1usize, 3] {
                big[(y * 4 + x) * 3..(y * 4 + x) * 3 + 3].copy_from_slice(&[255, 255, 255]);
            }
        }
        let small = downsample(&big, 4, (2, 1), 2);
        assert_eq!(small, [128, 128, 128, 128, 128, 128]);
        // A 6000-pixel-wide enlarged canvas (2000 at 3×) takes 888 output rows per band.
        assert_eq!(band_rows(6_000, 3), 888);
    }
}
