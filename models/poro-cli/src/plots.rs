//! The run's picture, `run.png` and `run.svg` (the output `plots`, `crate::scenario::outputs`):
//! what a person looks at first, drawn by the renderer and font of `poro figure`
//! (`poro_figures::render`).
//!
//! Six panels of [`PANEL_WIDTH`] × [`PANEL_HEIGHT`] pixels in two columns, below a title band of
//! [`TITLE_HEIGHT`] pixels: the canvas is always [`WIDTH`] × [`HEIGHT`] = 1120 × 1304 pixels.
//! Over the last cycle of a periodic run (or over the whole history, from t = 0, of a history
//! run) the piston's
//!
//! 1. compression a(t) (prescribed under displacement control, the settlement under stress
//!    control),
//! 2. porosity φ at the piston,
//! 3. effective stress σ' at the piston,
//! 4. fluid flux q_f at the piston (the columns `a`, `phi_piston`, `sigma_piston`, `qf_piston`
//!    of `cycle.csv` or `history.csv`),
//! 5. σ' against a (the hysteresis loop of a cycle, the creep or relaxation path of a history),
//!
//! and, for a periodic run whose profiles were computed, 6. the porosity profiles φ(X) at
//! t_frac = 0, 0.1, …, 1 of the last cycle, shaded dark to light (the rows of `profiles.csv`).
//! Without profiles the sixth place stays empty. Values are dimensionless (lengths by L,
//! times by T_pe, stresses by M) also for a dimensional scenario.

use crate::output::FileSet;
use crate::protocol_run::ProtocolRun;
use crate::run::RunResult;
use poro_figures::model::{Axis, Colour, Figure, Panel, Series};
use poro_figures::render::layout::{PANEL_HEIGHT, PANEL_WIDTH, TITLE_HEIGHT};
use poro_figures::{render, FigureError};
use poroelastic::simulation::model::Sample;

/// Panel columns of the picture.
pub const COLUMNS: usize = 2;
/// Panel places of the picture (three rows of two).
pub const PLACES: usize = 6;
/// Width of the picture, pixels.
pub const WIDTH: u32 = COLUMNS as u32 * PANEL_WIDTH;
/// Height of the picture, pixels.
pub const HEIGHT: u32 = TITLE_HEIGHT + (PLACES / COLUMNS) as u32 * PANEL_HEIGHT;

/// Label of the time axis.
const TIME: &str = "t";
/// Label of the piston compression.
const COMPRESSION: &str = "a (piston compression)";
/// Label of the piston porosity.
const POROSITY: &str = "φ at the piston";
/// Label of the piston effective stress.
const STRESS: &str = "σ' at the piston";
/// Label of the piston fluid flux.
const FLUX: &str = "q_f at the piston";

/// The five piston panels of `samples` (module documentation), `span` naming the time range.
fn piston_panels(samples: &[Sample], span: &str) -> Vec<Panel> {
    let curve = |f: fn(&Sample) -> (f64, f64)| {
        vec![Series::line(
            samples.iter().map(f).collect(),
            Colour::Shade(0.0),
        )]
    };
    let panel = |title: String, x: &str, y: &str, series| Panel {
        title,
        x: Axis::linear(x),
        y: Axis::linear(y),
        series,
    };
    vec![
        panel(
            format!("(a) piston compression, {span}"),
            TIME,
            COMPRESSION,
            curve(|s| (s.t, s.a)),
        ),
        panel(
            format!("(b) porosity at the piston, {span}"),
            TIME,
            POROSITY,
            curve(|s| (s.t, s.piston.phi)),
        ),
        panel(
            format!("(c) effective stress at the piston, {span}"),
            TIME,
            STRESS,
            curve(|s| (s.t, s.piston.sigma)),
        ),
        panel(
            format!("(d) fluid flux at the piston, {span}"),
            TIME,
            FLUX,
            curve(|s| (s.t, s.piston.q_f)),
        ),
        panel(
            format!("(e) σ' against a, {span}"),
            COMPRESSION,
            STRESS,
            curve(|s| (s.a, s.piston.sigma)),
        ),
    ]
}

/// The picture of a periodic run (module documentation).
pub fn periodic_figure(run: &RunResult) -> Figure {
    let s = &run.scenario;
    let mut panels = piston_panels(&run.model.samples, "last cycle");
    let snapshots = &run.model.profiles;
    if !snapshots.is_empty() {
        let last = snapshots.len() - 1;
        let series = snapshots
            .iter()
            .enumerate()
            .map(|(k, snapshot)| {
                let line = Series::line(
                    snapshot
                        .points
                        .iter()
                        .map(|p| (p.lagrangian, p.phi))
                        .collect(),
                    Colour::Shade(k as f64 / last.max(1) as f64),
                );
                if k == 0 || k == last {
                    line.labelled(format!("t/T = {}", snapshot.t_frac))
                } else {
                    line
                }
            })
            .collect();
        panels.push(Panel {
            title: "(f) porosity profiles over the last cycle".into(),
            x: Axis::linear("X (Lagrangian)"),
            y: Axis::linear("φ"),
            series,
        });
    }
    Figure {
        name: "run",
        title: format!(
            "poro run: φ0 = {}, A = {}, T = {:.6} ({}, {}), {} cycles",
            s.phi0, s.amplitude, s.period, s.laws.elasticity, s.laws.permeability, run.model.cycles
        ),
        columns: COLUMNS,
        panels,
        table: None,
        measurements: Vec::new(),
    }
}

/// The picture of a history run (module documentation).
pub fn history_figure(run: &ProtocolRun) -> Figure {
    let s = &run.scenario;
    let p = &s.protocol;
    let material = if s.layers.is_empty() {
        format!(
            "φ0 = {} ({}, {})",
            s.phi0, s.laws.elasticity, s.laws.permeability
        )
    } else {
        format!("{} layers, mean φ0 = {}", s.layers.len(), s.phi0)
    };
    Figure {
        name: "run",
        title: format!(
            "poro run: {} control, {}, amplitude {}, offset {}, {material}",
            p.control, p.waveform, s.amplitude, p.offset
        ),
        columns: COLUMNS,
        panels: piston_panels(&run.result.samples, "from t = 0"),
        table: None,
        measurements: Vec::new(),
    }
}

/// The picture drawn in memory: the PNG bytes and the SVG text (a drawing failure writes
/// nothing).
pub fn draw(figure: &Figure) -> Result<(Vec<u8>, String), FigureError> {
    Ok((render::png(figure)?, render::svg(figure)?))
}

/// Adds the picture `run.png` and `run.svg` to `set`, or their removal (those of an earlier
/// run) when there is none.
pub fn put_picture(set: &mut FileSet, picture: Option<(Vec<u8>, String)>) {
    let (png, svg) = picture.map_or((None, None), |(png, svg)| (Some(png), Some(svg)));
    set.put("run.png", png);
    set.put("run.svg", svg.map(String::into_bytes));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_canvas_is_three_rows_of_two_panels() {
        assert_eq!((WIDTH, HEIGHT), (1120, 1304));
        let figure = Figure {
            name: "run",
            title: String::new(),
            columns: COLUMNS,
            panels: piston_panels(&[], "x"),
            table: None,
            measurements: Vec::new(),
        };
        assert_eq!(
            poro_figures::render::layout::canvas_size(&figure, 0),
            (WIDTH, HEIGHT)
        );
    }
}
