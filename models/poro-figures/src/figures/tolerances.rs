//! Figure 16 of the paper (`tolerances`, label `fig:tolerances`, appendix D): the cycle-to-cycle
//! difference in the periodic regime against the time-integration tolerance, φ0 = 0.75,
//! A = 0.2, T = 4π.
//!
//! For rtol = 1e-6, 1e-8, 1e-10 (atol = rtol/100, BDF, Chebyshev degree 48; the paper does not
//! print its three values, these bracket its 1e-8):
//!
//! * (a) δ(t) = RMS_X[(φ(X, t + T) − φ(X, t))/φ(X, t)] on 21 evenly spaced Lagrangian points,
//!   every T/100, from rest over five cycles (the transient is gone by t ≈ 2.5 < T, so from
//!   the second cycle on δ measures only how reproducible the integration is from cycle to
//!   cycle), with each rtol as a dotted line;
//! * (b) the per-cycle difference that stops a run (RMS over the 101 samples of a cycle and the
//!   nodes), cycles 2 to 8.
//!
//! Measurements: the median of δ(t) over t ≥ T and the last per-cycle difference, per rtol, and
//! their ratios to rtol.

use super::numerics_support::{cycle_difference_series, parameters, run_paper, shade};
use crate::model::{Axis, Figure, LineStyle, Measurement, Panel, Quality, Series};
use crate::FigureError;
use mol_time::cycles::CycleStop;
use mol_time::Tolerance;
use poroelastic::simulation::RunSettings;
use rayon::prelude::*;
use std::f64::consts::PI;

const NAME: &str = "tolerances";
/// Relaxed porosity.
pub const PHI0: f64 = 0.75;
/// Amplitude.
pub const AMPLITUDE: f64 = 0.2;
/// Period / π.
pub const PERIOD_OVER_PI: f64 = 4.0;
/// The relative tolerances.
pub const RTOLS: [f64; 3] = [1e-6, 1e-8, 1e-10];

/// What is measured for one tolerance.
#[derive(Debug, Clone, PartialEq)]
pub struct ToleranceCase {
    /// Relative tolerance.
    pub rtol: f64,
    /// δ(t).
    pub series: Vec<(f64, f64)>,
    /// Per-cycle differences (cycle number, value), from cycle 2.
    pub history: Vec<(f64, f64)>,
    /// Median of δ(t) for t ≥ T.
    pub periodic_median: f64,
}

/// Median of the values (NaN if empty).
fn median(mut values: Vec<f64>) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

/// Runs the case at `rtol`.
pub fn tolerance_case(rtol: f64, quality: Quality) -> Result<ToleranceCase, FigureError> {
    let period = PERIOD_OVER_PI * PI;
    let params = parameters(NAME, PHI0, AMPLITUDE, period)?;
    let mut settings = RunSettings::recommended(params);
    settings.options.rtol = rtol;
    settings.options.atol = Tolerance::Scalar(rtol / 100.0);
    let (cycles, spacing) = match quality {
        Quality::Full => (8, period / 100.0),
        Quality::Quick => (4, period / 25.0),
    };
    let series =
        cycle_difference_series(NAME, &settings, (cycles - 3) as f64 * period, spacing, 21)?;
    settings.stop = CycleStop::Fixed(cycles);
    settings.outputs.profiles = false;
    let result = run_paper(NAME, &settings)?;
    let history = result
        .history
        .iter()
        .enumerate()
        .map(|(i, &d)| ((i + 2) as f64, d))
        .collect();
    let periodic_median = median(
        series
            .iter()
            .filter(|(t, _)| *t >= period)
            .map(|p| p.1)
            .collect(),
    );
    Ok(ToleranceCase {
        rtol,
        series,
        history,
        periodic_median,
    })
}

/// Computes `tolerances`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let cases: Vec<ToleranceCase> = RTOLS
        .par_iter()
        .map(|&r| tolerance_case(r, quality))
        .collect::<Result<_, _>>()?;
    let mut a = Vec::new();
    let mut b = Vec::new();
    let mut measurements = Vec::new();
    let t_max = cases
        .iter()
        .flat_map(|c| c.series.last().map(|p| p.0))
        .fold(0.0, f64::max);
    let cycle_max = cases
        .iter()
        .flat_map(|c| c.history.last().map(|p| p.0))
        .fold(2.0, f64::max);
    for (i, c) in cases.iter().enumerate() {
        let colour = shade(i, cases.len());
        let label = format!("rtol = {:e}", c.rtol);
        a.push(Series::line(c.series.clone(), colour).labelled(label.clone()));
        a.push(
            Series::line(vec![(0.0, c.rtol), (t_max, c.rtol)], colour).styled(LineStyle::Dotted),
        );
        b.push(
            Series::line(c.history.clone(), colour)
                .with_markers()
                .labelled(label),
        );
        b.push(
            Series::line(vec![(2.0, c.rtol), (cycle_max, c.rtol)], colour)
                .styled(LineStyle::Dotted),
        );
        let last = c.history.last().map_or(f64::NAN, |p| p.1);
        measurements.push(Measurement {
            name: format!("periodic_median_rtol={:e}", c.rtol),
            value: c.periodic_median,
            description: format!(
                "median of δ(t) over t ≥ T at rtol = {:e} (ratio to rtol {:.2e})",
                c.rtol,
                c.periodic_median / c.rtol
            ),
        });
        measurements.push(Measurement {
            name: format!("last_cycle_difference_rtol={:e}", c.rtol),
            value: last,
            description: format!(
                "per-cycle difference of the last cycle at rtol = {:e} (ratio to rtol {:.2e})",
                c.rtol,
                last / c.rtol
            ),
        });
    }
    Ok(Figure {
        name: NAME,
        title: "Figure 16: cycle-to-cycle difference against rtol (φ_0 = 0.75, A = 0.2, T = 4π)"
            .to_string(),
        columns: 2,
        panels: vec![
            Panel {
                title: "(a) RMS_X |φ(X, t + T) − φ(X, t)|/φ".to_string(),
                x: Axis::linear("t"),
                y: Axis::log("RMS relative difference"),
                series: a,
            },
            Panel {
                title: "(b) per-cycle difference".to_string(),
                x: Axis::linear("cycle"),
                y: Axis::log("RMS relative difference"),
                series: b,
            },
        ],
        table: None,
        measurements,
    })
}
