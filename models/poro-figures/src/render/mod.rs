//! The renderer: draws any [`Figure`] as PNG and SVG with the `plotters` crate.
//!
//! Layout: the figure title on top, the panels on a grid of `Figure::columns` columns filled
//! row by row ([`layout::PANEL_WIDTH`] × [`layout::PANEL_HEIGHT`] pixels each), the table below
//! them. Text uses a TrueType font loaded at run time ([`font`]). Both formats are rendered to
//! memory; [`crate::output`] writes them atomically.

pub mod colour;
pub mod coord;
pub mod font;
pub mod layout;
pub mod legend;
pub mod panel;
pub mod table;

use crate::model::Figure;
use crate::FigureError;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Size of the canvas of `fig` in pixels (loads the font, which measures the table).
pub fn size(fig: &Figure) -> Result<(u32, u32), FigureError> {
    font_ready(fig)?;
    let table_width = match &fig.table {
        Some(t) => table::table_width(t).map_err(|reason| draw_error(fig, "png", reason))?,
        None => 0,
    };
    Ok(layout::canvas_size(fig, table_width))
}

/// `fig` as PNG bytes (8-bit RGB).
pub fn png(fig: &Figure) -> Result<Vec<u8>, FigureError> {
    let (w, h) = size(fig)?;
    let mut rgb = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        draw(&root, fig).map_err(|reason| draw_error(fig, "png", reason))?;
        root.present()
            .map_err(|e| draw_error(fig, "png", format!("{e:?}")))?;
    }
    let mut bytes = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut bytes, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder
            .write_header()
            .map_err(|e| draw_error(fig, "png", e.to_string()))?;
        writer
            .write_image_data(&rgb)
            .map_err(|e| draw_error(fig, "png", e.to_string()))?;
    }
    Ok(bytes)
}

/// `fig` as an SVG document.
pub fn svg(fig: &Figure) -> Result<String, FigureError> {
    let (w, h) = size(fig)?;
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (w, h)).into_drawing_area();
        draw(&root, fig).map_err(|reason| draw_error(fig, "svg", reason))?;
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

/// Draws `fig` on `root` (sized by [`size`]).
fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (w, _) = root.dim_in_pixel();
    let title = TextStyle::from((font::FAMILY, 20.0).into_font())
        .pos(Pos::new(HPos::Center, VPos::Center))
        .color(&BLACK);
    root.draw_text(
        &fig.title,
        &title,
        (w as i32 / 2, layout::TITLE_HEIGHT as i32 / 2),
    )
    .map_err(|e| err(&e))?;
    let columns = fig.columns.max(1);
    let pw = layout::PANEL_WIDTH as i32;
    let ph = layout::PANEL_HEIGHT as i32;
    let top = layout::TITLE_HEIGHT as i32;
    for (i, p) in fig.panels.iter().enumerate() {
        let (r, c) = ((i / columns) as i32, (i % columns) as i32);
        let area = root.margin(0, 0, 0, 0).shrink(
            (c * pw, top + r * ph),
            (layout::PANEL_WIDTH, layout::PANEL_HEIGHT),
        );
        panel::draw_panel(&area, p)?;
    }
    if let Some(t) = &fig.table {
        let y = top + layout::panel_rows(fig) as i32 * ph + layout::TABLE_MARGIN as i32;
        let tw = table::table_width(t)? as i32;
        let x = ((w as i32 - tw) / 2).max(layout::TABLE_MARGIN as i32);
        table::draw_table(root, t, (x, y))?;
    }
    Ok(())
}
