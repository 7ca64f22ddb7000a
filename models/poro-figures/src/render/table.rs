//! Drawing a table as a grid of text cells (markup): a bold-ruled header row, then one row per
//! entry; each column as wide as its widest cell plus padding. Lengths are logical pixels times
//! the scale `k` of the drawing.

use super::layout::{scaled, ROW_HEIGHT};
use super::text::{draw_markup, measure, Look};
use crate::model::Table;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Em size of cells, logical pixels.
const CELL_FONT: f64 = 13.0;
/// Horizontal padding inside a cell, logical pixels.
const CELL_PAD: u32 = 10;

/// Widths of the table's columns in pixels at scale `k`: measured in logical pixels, then
/// scaled, so that the table grows exactly with `k`.
pub fn column_widths(table: &Table, k: f64) -> Result<Vec<u32>, String> {
    let columns = table.header.len();
    let mut widths = vec![0u32; columns];
    for row in std::iter::once(&table.header).chain(&table.rows) {
        for (w, cell) in widths.iter_mut().zip(row) {
            let cw = measure(cell, CELL_FONT)?.width.ceil() as u32;
            *w = (*w).max(cw + 2 * CELL_PAD);
        }
    }
    Ok(widths.into_iter().map(|w| scaled(w, k)).collect())
}

/// Total width of the table in pixels at scale `k`.
pub fn table_width(table: &Table, k: f64) -> Result<u32, String> {
    Ok(column_widths(table, k)?.iter().sum())
}

/// Draws `table` with its top-left corner at `origin` of `area`, at scale `k`.
pub fn draw_table<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    table: &Table,
    origin: (i32, i32),
    k: f64,
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    let widths = column_widths(table, k)?;
    let total: i32 = widths.iter().sum::<u32>() as i32;
    let rows = table.rows.len() + 1;
    let h = scaled(ROW_HEIGHT, k) as i32;
    let (x0, y0) = origin;
    let grid = ShapeStyle::from(RGBColor(150, 150, 150)).stroke_width(scaled(1, k).max(1));
    let rule = ShapeStyle::from(BLACK).stroke_width(scaled(2, k).max(1));
    for r in 0..=rows {
        let y = y0 + r as i32 * h;
        let style = if r <= 1 || r == rows { rule } else { grid };
        area.draw(&PathElement::new(vec![(x0, y), (x0 + total, y)], style))
            .map_err(|e| err(&e))?;
    }
    let mut x = x0;
    for w in std::iter::once(0).chain(widths.iter().copied()) {
        x += w as i32;
        area.draw(&PathElement::new(
            vec![(x, y0), (x, y0 + rows as i32 * h)],
            grid,
        ))
        .map_err(|e| err(&e))?;
    }
    let look = Look::new(CELL_FONT * k);
    let left = Pos::new(HPos::Left, VPos::Center);
    for (r, row) in std::iter::once(&table.header)
        .chain(&table.rows)
        .enumerate()
    {
        let y = y0 + r as i32 * h + h / 2;
        let mut x = x0;
        for (w, cell) in widths.iter().zip(row) {
            draw_markup(area, cell, look, (x + scaled(CELL_PAD, k) as i32, y), left)?;
            x += *w as i32;
        }
    }
    Ok(())
}
