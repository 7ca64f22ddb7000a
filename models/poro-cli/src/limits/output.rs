//! The files of `poro limits`: `limits.csv` (`period,a_max_from_rest,a_max_periodic`, numbers
//! in shortest round-trip form) and `limits.png` (and `limits.svg`), both limits against T on
//! log–log axes with the √T line of linear theory through the shortest period's periodic
//! limit, drawn up to T = 0.1π. Every file is rendered to memory and written atomically; without a font the
//! picture is skipped (the CSV still stands) and the reason is returned in its place.

use super::Limit;
use crate::error::CliError;
use crate::sweep::csv::number;
use poro_figures::model::{Accent, Axis, Colour, Figure, LineStyle, Panel, Series};
use std::path::{Path, PathBuf};

/// The header of `limits.csv` (a contract, `docs/cli.md`).
pub const HEADER: [&str; 3] = ["period", "a_max_from_rest", "a_max_periodic"];

/// Where the √T line of the picture ends: the short-period regime of linear theory, in which
/// the piston layer √(T/π) is thinner than the layer (T ≲ 0.1π).
pub const SHORT_PERIODS_END: f64 = 0.1 * std::f64::consts::PI;

/// File stem of the picture.
pub const NAME: &str = "limits";

/// `limits.csv` as text.
pub fn csv(limits: &[Limit]) -> Result<String, CliError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let io = |e: csv::Error| CliError::Io(std::io::Error::other(e));
    w.write_record(HEADER).map_err(io)?;
    for l in limits {
        w.write_record([
            number(l.period),
            number(l.a_max_from_rest),
            number(l.a_max_periodic),
        ])
        .map_err(io)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| CliError::Io(std::io::Error::other(e.to_string())))?;
    String::from_utf8(bytes).map_err(|e| CliError::Io(std::io::Error::other(e)))
}

/// The picture: both limits against T, and the √T line.
pub fn figure(limits: &[Limit]) -> Figure {
    let points = |f: fn(&Limit) -> f64| limits.iter().map(|l| (l.period, f(l))).collect();
    let mut series = vec![
        Series::line(points(|l| l.a_max_periodic), Colour::Accent(Accent::Blue))
            .with_markers()
            .labelled("periodic state (continuation)"),
        Series::line(points(|l| l.a_max_from_rest), Colour::Accent(Accent::Red))
            .styled(LineStyle::Dashed)
            .with_markers()
            .labelled("run from rest"),
    ];
    if let (Some(first), Some(last)) = (limits.first(), limits.last()) {
        let at = |t: f64| (t, first.a_max_periodic * (t / first.period).sqrt());
        let end = last.period.min(SHORT_PERIODS_END);
        series.push(
            Series::line(
                vec![at(first.period), at(end)],
                Colour::Accent(Accent::Grey),
            )
            .styled(LineStyle::Dotted)
            .labelled("∝ √T (linear theory, T ≤ 0.1π)"),
        );
    }
    Figure {
        name: NAME,
        title: "Largest admissible amplitude A_max against the period T".into(),
        columns: 1,
        panels: vec![Panel {
            title: String::new(),
            x: Axis::log("T"),
            y: Axis::log("A_max"),
            series,
        }],
        table: None,
        measurements: Vec::new(),
    }
}

/// Writes `limits.csv` and, when a font is found, `limits.png` and `limits.svg` into `dir`;
/// returns the paths written.
pub fn write(dir: &Path, limits: &[Limit]) -> Result<Vec<PathBuf>, CliError> {
    mol_io::create_dir(dir)?;
    let mut files = vec![(dir.join("limits.csv"), csv(limits)?.into_bytes())];
    if poro_figures::render::font::ensure_font().is_ok() {
        let fig = figure(limits);
        let fail = |e| CliError::Figures(vec![(NAME, e)]);
        files.push((
            dir.join(format!("{NAME}.png")),
            poro_figures::render::png(&fig).map_err(fail)?,
        ));
        files.push((
            dir.join(format!("{NAME}.svg")),
            poro_figures::render::svg(&fig).map_err(fail)?.into_bytes(),
        ));
    }
    for (path, bytes) in &files {
        mol_io::write_atomic(path, bytes)?;
    }
    Ok(files.into_iter().map(|(p, _)| p).collect())
}
