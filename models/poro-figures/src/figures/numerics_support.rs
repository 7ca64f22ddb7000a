//! Shared numerics of the appendix figures (Table 1 and figures 12–16): building the paper's
//! model (Hencky elasticity, Kozeny–Carman permeability), running it with typed errors that
//! name the case, and the measurements taken on the runs.
//!
//! * RMS relative difference of a sample list `u` to a reference `v`,
//!   `sqrt(mean(((u − v)/v)²))` ([`mol_core::metrics::rms_relative`]).
//! * Spatial cycle-to-cycle difference `δ(t) = RMS_X[(φ(X, t + T) − φ(X, t))/φ(X, t)]` on
//!   evenly spaced Lagrangian probes, from one load-history run sampled on a grid of times whose
//!   spacing divides T (appendix C, figures 14 and 16).
//! * Exponential rate of a decaying positive series: the least-squares slope of `ln y` against
//!   `t`, `r = −Σ(t − t̄)(ln y − m)/Σ(t − t̄)²` ([`mol_core::metrics::least_squares_slope`]).

use crate::model::Colour;
use crate::FigureError;
use mol_core::metrics::{least_squares_slope, rms_relative};
use poroelastic::simulation::history::{run_history, HistorySettings};
use poroelastic::simulation::{run, RunResult, RunSettings};
use poroelastic::{Parameters, PoroError, StandardConstitutive};

/// The paper's constitutive pair (§2): Hencky elasticity, Kozeny–Carman permeability.
pub(crate) fn paper_laws(phi0: f64) -> Result<StandardConstitutive, PoroError> {
    StandardConstitutive::from_names("hencky", "kozeny-carman", phi0)
}

/// `T` written as a multiple of π, e.g. `0.3π`.
pub(crate) fn pi_multiple(period: f64) -> String {
    let m = period / std::f64::consts::PI;
    let rounded = (m * 1e6).round() / 1e6;
    format!("{rounded}π")
}

/// A period as drawn in a legend or title: [`pi_multiple`], with `π` for `1π`.
pub(crate) fn pi_label(period: f64) -> String {
    match pi_multiple(period).as_str() {
        "1π" => "π".to_string(),
        other => other.to_string(),
    }
}

/// The case label `φ0 = …, A = …, T = …π` of error messages and legends.
pub(crate) fn case_label(phi0: f64, amplitude: f64, period: f64) -> String {
    format!("φ0 = {phi0}, A = {amplitude}, T = {}", pi_multiple(period))
}

/// Wraps a model error as [`FigureError::Run`] of `figure` for the case (φ0, A, T).
pub(crate) fn run_error(
    figure: &'static str,
    phi0: f64,
    amplitude: f64,
    period: f64,
) -> impl Fn(PoroError) -> FigureError {
    move |source| FigureError::Run {
        figure,
        case: case_label(phi0, amplitude, period),
        source: Box::new(source),
    }
}

/// Validated parameters, or the figure's error naming the case.
pub(crate) fn parameters(
    figure: &'static str,
    phi0: f64,
    amplitude: f64,
    period: f64,
) -> Result<Parameters, FigureError> {
    Parameters::new(phi0, amplitude, period).map_err(run_error(figure, phi0, amplitude, period))
}

/// Runs the paper's model with `settings` (whose parameters give the case).
pub(crate) fn run_paper(
    figure: &'static str,
    settings: &RunSettings,
) -> Result<RunResult, FigureError> {
    let p = settings.parameters;
    let err = run_error(figure, p.phi0(), p.amplitude(), p.period());
    let laws = paper_laws(p.phi0()).map_err(&err)?;
    run(laws, p.loading(), settings).map_err(err)
}

/// The spatial cycle-to-cycle difference δ(t) (module docs) of the paper's model at `params`,
/// on `t ∈ (0, t_end]`, sampled every `T/⌈T/max_spacing⌉`; `probes` evenly spaced X ∈ [0, 1].
/// The grid and tolerances are those of `base` (from [`RunSettings`]).
pub(crate) fn cycle_difference_series(
    figure: &'static str,
    base: &RunSettings,
    t_end: f64,
    max_spacing: f64,
    probes: usize,
) -> Result<Vec<(f64, f64)>, FigureError> {
    let p = base.parameters;
    let period = p.period();
    let err = run_error(figure, p.phi0(), p.amplitude(), period);
    let per_period = (period / max_spacing).ceil().max(1.0) as usize;
    let dt = period / per_period as f64;
    let steps = (t_end / dt).ceil() as usize;
    // Indices j of the times j·dt: those of (0, t_end] and their partners j + per_period.
    let mut indices: Vec<usize> = (1..=steps)
        .chain((1..=steps).map(|j| j + per_period))
        .collect();
    indices.sort_unstable();
    indices.dedup();
    let times: Vec<f64> = indices.iter().map(|&j| j as f64 * dt).collect();
    let xs: Vec<f64> = (0..probes)
        .map(|i| i as f64 / (probes - 1) as f64)
        .collect();
    let settings = HistorySettings {
        formulation: base.formulation,
        grid: base.grid,
        method: base.method.clone(),
        options: base.options.clone(),
        times,
        probes: xs,
    };
    let laws = paper_laws(p.phi0()).map_err(&err)?;
    let history = run_history(laws, p.loading(), &settings).map_err(err)?;
    let porosity: Vec<Vec<f64>> = history
        .samples
        .iter()
        .map(|s| s.probes.iter().map(|f| f.phi).collect())
        .collect();
    let position = |j: usize| indices.binary_search(&j).ok();
    (1..=steps)
        .filter_map(|j| Some((j, position(j)?, position(j + per_period)?)))
        .map(|(j, now, later)| {
            let delta = rms_relative(&porosity[later], &porosity[now]).map_err(|source| {
                FigureError::Measure {
                    figure,
                    what: "cycle-to-cycle RMS relative difference",
                    source,
                }
            })?;
            Ok((j as f64 * dt, delta))
        })
        .collect()
}

/// The decay rate `r` of `y ≈ C e^{−r t}` fitted by least squares to the points with
/// `t ≥ t_min` up to (not including) the first point below `floor`; `None` with fewer than
/// three points.
pub(crate) fn decay_rate(points: &[(f64, f64)], t_min: f64, floor: f64) -> Option<f64> {
    let (t, log_y): (Vec<f64>, Vec<f64>) = points
        .iter()
        .filter(|(t, _)| *t >= t_min)
        .take_while(|(_, y)| *y >= floor)
        .map(|&(t, y)| (t, y.ln()))
        .unzip();
    if t.len() < 3 {
        return None;
    }
    least_squares_slope(&t, &log_y).ok().map(|b| -b)
}

/// Shade `i` of `n` along a parameter, dark (first) to light (last).
pub(crate) fn shade(i: usize, n: usize) -> Colour {
    if n <= 1 {
        Colour::Shade(0.0)
    } else {
        Colour::Shade(0.8 * i as f64 / (n - 1) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::abs_diff_eq;

    #[test]
    fn decay_rate_of_an_exponential_is_exact() {
        // ln y is exactly linear in t, so the least-squares slope is the rate to round-off.
        let points: Vec<(f64, f64)> = (0..50)
            .map(|i| {
                let t = 0.02 * i as f64;
                (t, 3.0 * (-9.5 * t).exp())
            })
            .collect();
        let r = decay_rate(&points, 0.1, 1e-3).unwrap();
        assert!(abs_diff_eq!(r, 9.5, epsilon = 1e-12), "{r}");
        assert!(decay_rate(&points, 2.0, 0.0).is_none());
    }

    #[test]
    fn periods_are_written_as_multiples_of_pi() {
        assert_eq!(pi_multiple(0.3 * std::f64::consts::PI), "0.3π");
        assert_eq!(pi_label(std::f64::consts::PI), "π");
        assert_eq!(pi_label(0.12 * std::f64::consts::PI), "0.12π");
    }
}
