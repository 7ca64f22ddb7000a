//! Figure 14 of the paper (`transition`, label `fig:us-1to10`, appendix C): the transition from
//! rest to the periodic regime.
//!
//! For φ0 = 0.75, A = 0.2 and T = 4π, π, 0.2π, 0.12π, 0.1π, panel (a) plots the RMS relative
//! difference between φ(X, t) and φ(X, t + T) against t (on 21 evenly spaced Lagrangian
//! points, every ≤ 0.02 in t), with the paper's reference decay e^{−π² t} and the time
//! tolerance 1e-8.
//!
//! Decay rate. Linearising the Lagrangian form ∂J/∂t = ∂/∂X(D_L(J) ∂J/∂X) (fixed domain
//! X ∈ [0, 1], flux conditions at both ends) about a uniform state J̄, a perturbation obeys
//! ∂δJ/∂t = D_L(J̄) ∂²δJ/∂X² with ∂δJ/∂X = 0 at both ends and zero mean, so its slowest mode
//! cos πX decays like e^{−π² D_L(J̄) t}, D_L(J) = k σ'_J / J, D_L(1) = 1: the paper's
//! e^{−π² t} is the small-amplitude limit. At finite A the rate follows the state: for slow
//! loading it is close to the instantaneous π² D_L(1 − a(t)) (D_L(0.8) = 1.18 for Hencky with
//! Kozeny–Carman at φ0 = 0.75), for fast loading it oscillates within each cycle and its cycle
//! average (the Floquet exponent) is what a run sees from cycle to cycle. Two measurements:
//!
//! * the mean rate over the fit window: least-squares slope of ln δ(t) on t ≥ 0.25 (where the
//!   second mode, relative e^{−3π²·0.25} ≈ 6e-4, is gone) down to δ = 1e-7 (ten times the
//!   1e-8 tolerance; the measured plateau of δ is ~1e-11);
//! * the per-cycle (Floquet) rate, the mean of ln(δ(t)/δ(t + T))/T over the same window, which
//!   averages out the intra-cycle oscillation exactly; defined when a whole cycle fits in the
//!   window (fast loading).
//!
//! Panel (b) is ours: the per-cycle rate / π² against A at T = 0.1π, which quantifies the drift
//! of the rate with the amplitude, beside the uniform-state rate D_L(1 − A/2) at the mean
//! compression (D_L(1 − ε) = 1 + ε + O(ε²) for these laws at φ0 = 0.75, since
//! dD_L/dJ(1) = k_J + σ'_JJ − 1 = 3 − 3 − 1), which it follows to first order in A.

use super::numerics_support::{
    cycle_difference_series, decay_rate, paper_laws, parameters, pi_label, pi_multiple, run_error,
    shade,
};
use crate::model::{Accent, Axis, Colour, Figure, LineStyle, Measurement, Panel, Quality, Series};
use crate::FigureError;
use poroelastic::simulation::{Grid, RunSettings};
use rayon::prelude::*;
use std::f64::consts::PI;

/// Fraction of the drawn time after which δ(t) is averaged as the plateau.
const PLATEAU_START: f64 = 0.8;
const NAME: &str = "transition";
/// Relaxed porosity of the figure.
pub const PHI0: f64 = 0.75;
/// Amplitude of panel (a).
pub const AMPLITUDE: f64 = 0.2;
/// Periods T/π of panel (a), as in the paper's legend.
pub const PERIODS_OVER_PI: [f64; 5] = [4.0, 1.0, 0.2, 0.12, 0.1];
/// Amplitudes of panel (b), at T = 0.1π.
pub const DRIFT_AMPLITUDES: [f64; 5] = [0.01, 0.02, 0.05, 0.1, 0.2];
/// The period of panel (b), T/π.
pub const DRIFT_PERIOD_OVER_PI: f64 = 0.1;
/// Start of the fit window: the second mode has decayed to e^{−3π²·0.25} ≈ 6e-4 of the first.
pub const FIT_START: f64 = 0.25;
/// End of the fit window: δ(t) falls below ten times the 1e-8 tolerance.
pub const FIT_FLOOR: f64 = 1e-7;
/// Time integration tolerance (the paper's).
pub const RTOL: f64 = 1e-8;

/// The measured transient of one case.
#[derive(Debug, Clone, PartialEq)]
pub struct Transient {
    /// Amplitude A.
    pub amplitude: f64,
    /// Period T.
    pub period: f64,
    /// δ(t): RMS relative difference of φ(X, t) and φ(X, t + T).
    pub series: Vec<(f64, f64)>,
    /// Mean decay rate of δ over the fit window (module docs), NaN with fewer than 3 points.
    pub rate: f64,
    /// Per-cycle (Floquet) decay rate (module docs), NaN unless a cycle fits in the window.
    pub cycle_rate: f64,
}

/// The uniform-state rate π² D_L(1 − A/2) of the paper's laws at the mean compression.
pub fn mean_compression_rate(phi0: f64, amplitude: f64) -> Result<f64, FigureError> {
    let err = run_error(NAME, phi0, amplitude, DRIFT_PERIOD_OVER_PI * PI);
    let laws = paper_laws(phi0).map_err(&err)?;
    let d = laws
        .lagrangian_diffusivity(1.0 - 0.5 * amplitude)
        .map_err(err)?;
    Ok(PI * PI * d.value)
}

/// Mean of ln(δ(t)/δ(t + T))/T over the window of [`decay_rate`]: `series` is sampled every
/// T/m, so δ(t + T) is m entries on.
fn cycle_rate(series: &[(f64, f64)], period: f64) -> f64 {
    let dt = match series {
        [a, b, ..] => b.0 - a.0,
        _ => return f64::NAN,
    };
    let m = (period / dt).round() as usize;
    let rates: Vec<f64> = series
        .iter()
        .zip(series.iter().skip(m))
        .filter(|(now, _)| now.0 >= FIT_START)
        .take_while(|(_, later)| later.1 >= FIT_FLOOR)
        .map(|(now, later)| (now.1 / later.1).ln() / period)
        .collect();
    if rates.is_empty() {
        f64::NAN
    } else {
        rates.iter().sum::<f64>() / rates.len() as f64
    }
}

/// Runs one case from rest to `t_end` and measures its transient (module docs).
pub fn transient(
    phi0: f64,
    amplitude: f64,
    period: f64,
    quality: Quality,
) -> Result<Transient, FigureError> {
    let params = parameters(NAME, phi0, amplitude, period)?;
    let mut settings = RunSettings::recommended(params);
    settings.options.rtol = RTOL;
    let (t_end, spacing, probes) = match quality {
        Quality::Full => (2.5, 0.02, 21),
        Quality::Quick => {
            // The slow mode is smooth: degree 32 resolves it; the fit needs only ~15 points.
            settings.grid = Grid::Chebyshev(32);
            (1.6, 0.04, 11)
        }
    };
    let series = cycle_difference_series(NAME, &settings, t_end, spacing, probes)?;
    let rate = decay_rate(&series, FIT_START, FIT_FLOOR).unwrap_or(f64::NAN);
    Ok(Transient {
        amplitude,
        period,
        rate,
        cycle_rate: cycle_rate(&series, period),
        series,
    })
}

/// Computes `transition`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let periods: Vec<f64> = match quality {
        Quality::Full => PERIODS_OVER_PI.to_vec(),
        Quality::Quick => vec![1.0, 0.1],
    };
    let drift: Vec<f64> = match quality {
        Quality::Full => DRIFT_AMPLITUDES.to_vec(),
        Quality::Quick => vec![0.02, 0.2],
    };
    let cases: Vec<(f64, f64)> = periods
        .iter()
        .map(|&t| (AMPLITUDE, t * PI))
        .chain(
            drift
                .iter()
                .filter(|&&a| a != AMPLITUDE || !periods.contains(&DRIFT_PERIOD_OVER_PI))
                .map(|&a| (a, DRIFT_PERIOD_OVER_PI * PI)),
        )
        .collect();
    let results: Vec<Transient> = cases
        .par_iter()
        .map(|&(a, t)| transient(PHI0, a, t, quality))
        .collect::<Result<_, _>>()?;
    let find = |a: f64, t: f64| {
        results
            .iter()
            .find(|r| r.amplitude == a && (r.period - t).abs() < 1e-12)
    };

    let mut measurements = Vec::new();
    let mut curves = Vec::new();
    let t_max = results
        .iter()
        .flat_map(|r| r.series.last().map(|p| p.0))
        .fold(0.0, f64::max);
    for (i, &t_over_pi) in periods.iter().enumerate() {
        let Some(r) = find(AMPLITUDE, t_over_pi * PI) else {
            continue;
        };
        let t = pi_multiple(r.period);
        curves.push(
            Series::line(r.series.clone(), shade(i, periods.len()))
                .labelled(format!("T = {}", pi_label(r.period))),
        );
        measurements.push(Measurement {
            name: format!("rate_over_pi2_A=0.2_T={t}"),
            value: r.rate / (PI * PI),
            description: format!(
                "mean decay rate of δ(t) / π² for A = 0.2, T = {t} (t ≥ {FIT_START}, δ ≥ {FIT_FLOOR:e})"
            ),
        });
        let tail: Vec<f64> = r
            .series
            .iter()
            .filter(|&&(time, d)| time >= PLATEAU_START * t_max && d > 0.0)
            .map(|&(_, d)| d.ln())
            .collect();
        if !tail.is_empty() {
            measurements.push(Measurement {
                name: format!("plateau_A=0.2_T={t}"),
                value: (tail.iter().sum::<f64>() / tail.len() as f64).exp(),
                description: format!(
                    "geometric mean of δ(t) over t ≥ {PLATEAU_START} t_max (the floor after the \
                     transient) for A = 0.2, T = {t}"
                ),
            });
        }
        if r.cycle_rate.is_finite() {
            measurements.push(Measurement {
                name: format!("cycle_rate_over_pi2_A=0.2_T={t}"),
                value: r.cycle_rate / (PI * PI),
                description: format!("per-cycle decay rate / π² for A = 0.2, T = {t}"),
            });
        }
    }
    curves.push(
        Series::line(
            (0..=50)
                .map(|i| {
                    let t = t_max * i as f64 / 50.0;
                    (t, (-PI * PI * t).exp())
                })
                .collect(),
            Colour::Black,
        )
        .styled(LineStyle::Dashed)
        .labelled("exp(−π² t)"),
    );
    curves.push(
        Series::line(vec![(0.0, RTOL), (t_max, RTOL)], Colour::Black)
            .styled(LineStyle::Dotted)
            .labelled("rtol = 10^{−8}"),
    );

    let drift_results: Vec<&Transient> = drift
        .iter()
        .filter_map(|&a| find(a, DRIFT_PERIOD_OVER_PI * PI))
        .collect();
    let measured: Vec<(f64, f64)> = drift_results
        .iter()
        .map(|r| (r.amplitude, r.cycle_rate / (PI * PI)))
        .collect();
    let mut predicted = Vec::new();
    for r in &drift_results {
        let uniform = mean_compression_rate(PHI0, r.amplitude)? / (PI * PI);
        predicted.push((r.amplitude, uniform));
        measurements.push(Measurement {
            name: format!("cycle_rate_over_pi2_T=0.1π_A={}", r.amplitude),
            value: r.cycle_rate / (PI * PI),
            description: format!(
                "per-cycle decay rate / π² at T = 0.1π, A = {} (mean rate {:.4}; D_L(1 − A/2) = {uniform:.4})",
                r.amplitude,
                r.rate / (PI * PI)
            ),
        });
    }
    let a_max = drift.iter().copied().fold(0.0, f64::max);

    Ok(Figure {
        name: NAME,
        title: "Figure 14: transition to the periodic regime (φ_0 = 0.75)".to_string(),
        columns: 2,
        panels: vec![
            Panel {
                title: "(a) RMS_X |φ(X, t + T) − φ(X, t)|/φ, A = 0.2".to_string(),
                x: Axis::linear("t"),
                y: Axis::log("RMS relative difference").with_range(1e-12, 1.0),
                series: curves,
            },
            Panel {
                title: "(b) per-cycle decay rate / π², T = 0.1π".to_string(),
                x: Axis::linear("A"),
                y: Axis::linear("rate / π²"),
                series: vec![
                    Series::line(measured, Colour::Black)
                        .with_markers()
                        .labelled("measured"),
                    Series::line(predicted, Colour::Accent(Accent::Red))
                        .styled(LineStyle::Dashed)
                        .labelled("D_L(1 − A/2)"),
                    Series::line(vec![(0.0, 1.0), (a_max, 1.0)], Colour::Black)
                        .styled(LineStyle::Dotted)
                        .labelled("1: exp(−π² t)"),
                ],
            },
        ],
        table: None,
        measurements,
    })
}
