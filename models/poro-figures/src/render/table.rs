//! Drawing a table as a grid of text cells: a bold-ruled header row, then one row per entry;
//! each column as wide as its widest cell plus padding.

use super::font::FAMILY;
use super::layout::ROW_HEIGHT;
use crate::model::Table;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Font size of cells, pixels.
const CELL_FONT: f64 = 14.0;
/// Horizontal padding inside a cell, pixels.
const CELL_PAD: u32 = 10;

/// Widths of the table's columns in pixels.
pub fn column_widths(table: &Table) -> Result<Vec<u32>, String> {
    let font: FontDesc = (FAMILY, CELL_FONT).into();
    let columns = table.header.len();
    let mut widths = vec![0u32; columns];
    for row in std::iter::once(&table.header).chain(&table.rows) {
        for (w, cell) in widths.iter_mut().zip(row) {
            let (cw, _) = font.box_size(cell).map_err(|e| format!("{e:?}"))?;
            *w = (*w).max(cw + 2 * CELL_PAD);
        }
    }
    Ok(widths)
}

/// Total width of the table in pixels.
pub fn table_width(table: &Table) -> Result<u32, String> {
    Ok(column_widths(table)?.iter().sum())
}

/// Draws `table` with its top-left corner at `origin` of `area`.
pub fn draw_table<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    table: &Table,
    origin: (i32, i32),
) -> Result<(), String> {
    let err = |e: &dyn std::fmt::Debug| format!("{e:?}");
    let widths = column_widths(table)?;
    let total: i32 = widths.iter().sum::<u32>() as i32;
    let rows = table.rows.len() + 1;
    let h = ROW_HEIGHT as i32;
    let (x0, y0) = origin;
    let grid = ShapeStyle::from(RGBColor(150, 150, 150)).stroke_width(1);
    let rule = ShapeStyle::from(BLACK).stroke_width(2);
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
    let text = TextStyle::from((FAMILY, CELL_FONT).into_font())
        .pos(Pos::new(HPos::Left, VPos::Center))
        .color(&BLACK);
    for (r, row) in std::iter::once(&table.header)
        .chain(&table.rows)
        .enumerate()
    {
        let y = y0 + r as i32 * h + h / 2;
        let mut x = x0;
        for (w, cell) in widths.iter().zip(row) {
            area.draw_text(cell, &text, (x + CELL_PAD as i32, y))
                .map_err(|e| err(&e))?;
            x += *w as i32;
        }
    }
    Ok(())
}
