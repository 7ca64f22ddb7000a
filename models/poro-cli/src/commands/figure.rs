//! `poro figure <name>|all --out DIR [--quick] [--dpi N]`: recompute a figure of the paper (or
//! Table 1) and write `<name>.png` (at N dots per inch, default 100: the layout's pixel size),
//! `<name>.svg`, `<name>.csv` (and `<name>-table.csv`, `<name>-measurements.csv`) into DIR.
//!
//! The name and the density are checked before anything runs (unknown name or a density outside
//! 50–1200: exit 2, nothing written), and so is the
//! font the drawings need (missing: exit 1, nothing written). `all` makes the figures in the
//! paper's order, one after another (each figure runs its own cases in parallel); a figure that
//! fails is reported and skipped, the others are still made, and the
//! command exits non-zero at the end: 1 if any failure was an I/O or drawing error, else 3.

use crate::console::Console;
use crate::error::CliError;
use clap::Args;
use poro_figures::figures::{build, FIGURES};
use poro_figures::render::font::ensure_font;
use poro_figures::{write_figure_at, FigureError, Quality};
use std::path::PathBuf;
use std::time::Instant;

/// `poro figure` options.
#[derive(Debug, Args)]
pub struct FigureArgs {
    /// The paper's label of a figure (e.g. example, different-t, table-tpe), or `all`.
    pub name: String,
    /// Directory of the outputs (created if missing).
    #[arg(long, default_value = "poro-figures")]
    pub out: PathBuf,
    /// Coarser resolution and fewer cases: much cheaper, and each figure still shows its claim.
    #[arg(long)]
    pub quick: bool,
    /// Density of the PNG in dots per inch (50 to 1200): every length of the drawing scales
    /// with it; 100 keeps the layout's pixel size (a 560 × 420 panel), 300 is print quality.
    #[arg(long, default_value_t = poro_figures::render::DEFAULT_DPI)]
    pub dpi: u32,
}

/// Runs `poro figure`.
pub fn execute(args: &FigureArgs, console: &dyn Console) -> Result<(), CliError> {
    let names: Vec<&'static str> = if args.name == "all" {
        FIGURES.iter().map(|(n, _)| *n).collect()
    } else if let Some((n, _)) = FIGURES.iter().find(|(n, _)| *n == args.name) {
        vec![*n]
    } else {
        return Err(CliError::UnknownFigure {
            name: args.name.clone(),
            allowed: FIGURES.iter().map(|(n, _)| *n).collect(),
        });
    };
    let range = poro_figures::render::DPI_RANGE;
    if !range.contains(&args.dpi) {
        return Err(CliError::OutOfRange {
            name: "dpi",
            value: args.dpi.to_string(),
            allowed: format!("{} to {} dots per inch", range.start(), range.end()),
        });
    }
    let font = ensure_font()?;
    say!(console, "font: {}", font.display());
    let quality = if args.quick {
        Quality::Quick
    } else {
        Quality::Full
    };
    let start = Instant::now();
    let mut failures: Vec<(&'static str, FigureError)> = Vec::new();
    for &name in &names {
        let label = FIGURES
            .iter()
            .find(|(n, _)| *n == name)
            .map_or("", |(_, l)| *l);
        let t0 = Instant::now();
        match build(name, quality).and_then(|fig| write_figure_at(&fig, &args.out, args.dpi)) {
            Ok(files) => {
                say!(
                    console,
                    "{name} ({label}): {} files in {:.1} s",
                    files.len(),
                    t0.elapsed().as_secs_f64()
                );
                for f in files {
                    say!(console, "  {}", f.display());
                }
            }
            Err(e) => {
                say!(
                    console,
                    "{name} ({label}): not made after {:.1} s: {e}",
                    t0.elapsed().as_secs_f64()
                );
                failures.push((name, e));
            }
        }
    }
    if names.len() > 1 {
        say!(
            console,
            "all: {} of {} figures made in {:.1} s",
            names.len() - failures.len(),
            names.len(),
            start.elapsed().as_secs_f64()
        );
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(CliError::Figures(failures))
    }
}
