//! The figure's numbers as CSV, written by the `csv` crate (RFC 4180: comma-separated, fields
//! with a comma, quote or line break quoted, quotes doubled, `\n` line ends; numbers in Rust's
//! shortest round-trip form, `NaN`/`inf` as such).
//!
//! - `<name>.csv`: every plotted point, long format, header `panel,series,label,x,y`; `panel`
//!   and `series` are 0-based indices (panels row by row, curves in drawing order), `label`
//!   the legend entry (empty if none).
//! - `<name>-table.csv`: the table, its header then its rows (each as long as the header).
//! - `<name>-measurements.csv`: header `name,value,description`.

use crate::model::{Figure, Table};
use crate::FigureError;

/// The curves of `fig`, as the bytes of `<name>.csv`.
pub fn curves(fig: &Figure) -> Result<Vec<u8>, FigureError> {
    let file = format!("{}.csv", fig.name);
    let mut out = Csv::new(&file, ["panel", "series", "label", "x", "y"])?;
    for (p, panel) in fig.panels.iter().enumerate() {
        for (s, series) in panel.series.iter().enumerate() {
            let label = series.label.as_deref().unwrap_or("");
            for (x, y) in &series.points {
                out.row([
                    &p.to_string(),
                    &s.to_string(),
                    label,
                    &x.to_string(),
                    &y.to_string(),
                ])?;
            }
        }
    }
    out.finish()
}

/// The table of `fig`, as the bytes of `<name>-table.csv`.
pub fn table(fig: &Figure, table: &Table) -> Result<Vec<u8>, FigureError> {
    let file = format!("{}-table.csv", fig.name);
    let mut out = Csv::new(&file, &table.header)?;
    for row in &table.rows {
        out.row(row)?;
    }
    out.finish()
}

/// The measurements of `fig`, as the bytes of `<name>-measurements.csv`.
pub fn measurements(fig: &Figure) -> Result<Vec<u8>, FigureError> {
    let file = format!("{}-measurements.csv", fig.name);
    let mut out = Csv::new(&file, ["name", "value", "description"])?;
    for m in &fig.measurements {
        out.row([m.name.as_str(), &m.value.to_string(), &m.description])?;
    }
    out.finish()
}

/// A CSV file being written to memory, named in its errors.
struct Csv<'a> {
    file: &'a str,
    writer: csv::Writer<Vec<u8>>,
}

impl<'a> Csv<'a> {
    /// A file whose first record is `header`.
    fn new<I, T>(file: &'a str, header: I) -> Result<Self, FigureError>
    where
        I: IntoIterator<Item = T>,
        T: AsRef<[u8]>,
    {
        let mut csv = Self {
            file,
            writer: csv::Writer::from_writer(Vec::new()),
        };
        csv.row(header)?;
        Ok(csv)
    }

    /// Appends one record; a record of another length than the header is an error.
    fn row<I, T>(&mut self, cells: I) -> Result<(), FigureError>
    where
        I: IntoIterator<Item = T>,
        T: AsRef<[u8]>,
    {
        self.writer
            .write_record(cells)
            .map_err(|source| self.error(source))
    }

    /// The bytes written.
    fn finish(self) -> Result<Vec<u8>, FigureError> {
        let file = self.file;
        self.writer.into_inner().map_err(|e| FigureError::Csv {
            path: file.to_string(),
            source: e.into_error().into(),
        })
    }

    fn error(&self, source: csv::Error) -> FigureError {
        FigureError::Csv {
            path: self.file.to_string(),
            source,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Measurement;

    fn figure(measurements: Vec<Measurement>) -> Figure {
        Figure {
            name: "test",
            title: String::new(),
            columns: 1,
            panels: Vec::new(),
            table: None,
            measurements,
        }
    }

    #[test]
    fn fields_are_quoted_only_when_needed() {
        let fig = figure(vec![Measurement {
            name: "a".into(),
            value: 0.1 + 0.2,
            description: "say \"x\", then y".into(),
        }]);
        let text = String::from_utf8(measurements(&fig).unwrap()).unwrap();
        assert_eq!(
            text,
            "name,value,description\na,0.30000000000000004,\"say \"\"x\"\", then y\"\n"
        );
    }

    #[test]
    fn a_ragged_table_is_an_error_naming_the_file() {
        let fig = figure(Vec::new());
        let ragged = Table {
            header: vec!["a".into(), "b".into()],
            rows: vec![vec!["1".into()]],
        };
        match table(&fig, &ragged) {
            Err(FigureError::Csv { path, .. }) => assert_eq!(path, "test-table.csv"),
            other => panic!("{other:?}"),
        }
    }
}
