//! The figure's numbers as CSV (RFC 4180: comma-separated, fields with a comma, quote or line
//! break quoted, quotes doubled; numbers in Rust's shortest round-trip form, `NaN`/`inf` as
//! such).
//!
//! - `<name>.csv`: every plotted point, long format, header `panel,series,label,x,y`; `panel`
//!   and `series` are 0-based indices (panels row by row, curves in drawing order), `label`
//!   the legend entry (empty if none).
//! - `<name>-table.csv`: the table, its header then its rows.
//! - `<name>-measurements.csv`: header `name,value,description`.

use crate::model::{Figure, Table};

/// The curves of `fig`.
pub fn curves(fig: &Figure) -> String {
    let mut out = String::from("panel,series,label,x,y\n");
    for (p, panel) in fig.panels.iter().enumerate() {
        for (s, series) in panel.series.iter().enumerate() {
            let label = field(series.label.as_deref().unwrap_or(""));
            for (x, y) in &series.points {
                out.push_str(&format!("{p},{s},{label},{x},{y}\n"));
            }
        }
    }
    out
}

/// The table.
pub fn table(table: &Table) -> String {
    let mut out = String::new();
    for row in std::iter::once(&table.header).chain(&table.rows) {
        let cells: Vec<String> = row.iter().map(|c| field(c)).collect();
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// The measurements of `fig`.
pub fn measurements(fig: &Figure) -> String {
    let mut out = String::from("name,value,description\n");
    for m in &fig.measurements {
        out.push_str(&format!(
            "{},{},{}\n",
            field(&m.name),
            m.value,
            field(&m.description)
        ));
    }
    out
}

/// One CSV field, quoted if needed.
fn field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_are_quoted_only_when_needed() {
        assert_eq!(field("a"), "a");
        assert_eq!(field("A = 0.2, T = 0.3π"), "\"A = 0.2, T = 0.3π\"");
        assert_eq!(field("say \"x\""), "\"say \"\"x\"\"\"");
    }
}
