//! Writing a figure's files: `<name>.png`, `<name>.svg`, `<name>.csv`, and
//! `<name>-table.csv` / `<name>-measurements.csv` when the figure has a table / measurements.
//!
//! Everything is rendered to memory first (a drawing failure writes nothing), then the files are
//! written as one set (`mol_io::write_set`: each staged under a temporary name and flushed, then
//! all renamed), so an interrupted run leaves complete files of this or an earlier run, never a
//! partial one, and a failure while writing (a full disk) replaces none of them.

use crate::model::Figure;
use crate::{csv, render, FigureError};
use std::path::{Path, PathBuf};

/// Writes the files of `fig` into `dir` (created if missing), the PNG at the default density
/// ([`render::DEFAULT_DPI`]); returns their paths in the order written.
pub fn write_figure(fig: &Figure, dir: &Path) -> Result<Vec<PathBuf>, FigureError> {
    write_figure_at(fig, dir, render::DEFAULT_DPI)
}

/// Writes the files of `fig` into `dir` (created if missing), the PNG at `dpi` dots per inch
/// ([`render::png_at`]); returns their paths in the order written.
pub fn write_figure_at(fig: &Figure, dir: &Path, dpi: u32) -> Result<Vec<PathBuf>, FigureError> {
    let mut files: Vec<(String, Vec<u8>)> = vec![
        (format!("{}.png", fig.name), render::png_at(fig, dpi)?),
        (format!("{}.svg", fig.name), render::svg(fig)?.into_bytes()),
        (format!("{}.csv", fig.name), csv::curves(fig)?),
    ];
    if let Some(t) = &fig.table {
        files.push((format!("{}-table.csv", fig.name), csv::table(fig, t)?));
    }
    if !fig.measurements.is_empty() {
        files.push((
            format!("{}-measurements.csv", fig.name),
            csv::measurements(fig)?,
        ));
    }
    mol_io::create_dir(dir)?;
    let written: Vec<PathBuf> = files.iter().map(|(name, _)| dir.join(name)).collect();
    let set: Vec<(&Path, &[u8])> = written
        .iter()
        .zip(&files)
        .map(|(path, (_, bytes))| (path.as_path(), bytes.as_slice()))
        .collect();
    mol_io::write_set(&set, &[])?;
    Ok(written)
}
