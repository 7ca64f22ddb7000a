//! Writing a figure's files: `<name>.png`, `<name>.svg`, `<name>.csv`, and
//! `<name>-table.csv` / `<name>-measurements.csv` when the figure has a table / measurements.
//!
//! Everything is rendered to memory first (a drawing failure writes nothing), then each file is
//! written atomically (`mol_io::write_atomic`: temporary file, sync, rename), so an interrupted
//! run leaves complete files of this or an earlier run, never a partial one.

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
    std::fs::create_dir_all(dir).map_err(|source| FigureError::Io {
        path: dir.display().to_string(),
        source,
    })?;
    let mut written = Vec::with_capacity(files.len());
    for (name, bytes) in files {
        let path = dir.join(name);
        mol_io::write_atomic(&path, &bytes).map_err(|source| FigureError::Io {
            path: path.display().to_string(),
            source,
        })?;
        written.push(path);
    }
    Ok(written)
}
