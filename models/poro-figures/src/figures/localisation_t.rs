//! Figure 6 of the paper (`localisation-t`, label fig:localisation-t): the transition from
//! fast to slow loading as T increases. Normalised maxima and minima over one periodic cycle
//! of Δφ/Δφ^M, q_f/q_f* and σ'/A at the piston (X = 0, blue) and at the wall (X = 1, red; q_f
//! at X = 1/2, where it does not vanish), against T (log axis), for A = 0.1 (solid) and
//! A = 0.001 (dotted), φ0 = 0.75. Maxima are drawn with markers, minima without.
//!
//! Measured (claim 4 of docs/figures.md): the localisation width, the e-folding distance from the piston of
//! the cycle range R(X) = max_t Δφ − min_t Δφ (read on 41 Lagrangian probes clustered at the
//! piston, log-linear interpolation), which linear poroelasticity (Stokes' second problem,
//! §3.4) puts at √(T/π) for T ≪ 1, and its log–log slope against T (1/2) over T ≤ 0.1π; the
//! loading/unloading asymmetry |min|/max of Δφ(a, t) and q_f(a, t); the far field at the
//! shortest period (range of Δφ(1, t)/Δφ^M, and σ'(1, t)/A, static compression); and the
//! slow-loading uniformity (difference of the left and right maxima of Δφ/Δφ^M at T = 10π);
//! the largest local strain, the cycle range of Δφ(0, t), whose log–log slope against T over
//! T ≤ 0.1π linear theory puts at −1/2 (strain ∝ A/√T, §3.2 and appendix B; it is also the
//! amplitude of the Stokes layer, §3.4); and the growth of the piston maxima of Δφ/Δφ^M and
//! |σ'|/A from the longest to the shortest solved period.
//! Where the start from rest closes the pores (A = 0.1 at the shortest periods) the periodic
//! state is found by continuation in A; cases without one are left out and listed.

use super::study_support::{
    asymmetry, extremes_panels, left_right_difference, loglog_slope, measurement, no_solution,
    normalised_extremes, solve_periodic, Case, Outcome, Start, PHI0,
};
use crate::model::{Figure, LineStyle, Measurement, Quality};
use crate::FigureError;
use poroelastic::analytic::Scales;
use poroelastic::simulation::{Outputs, RunResult};
use rayon::prelude::*;

const NAME: &str = "localisation-t";

/// The two amplitudes of the figure, with their line styles.
const AMPLITUDES: [(f64, LineStyle); 2] = [(0.1, LineStyle::Solid), (0.001, LineStyle::Dotted)];

/// Largest T/π of the fast-loading range over which the width is fitted.
pub const FAST_MAX: f64 = 0.1;

/// Number of probe intervals; the probes are X = (i/n)², clustered at the piston.
const PROBE_INTERVALS: usize = 40;

fn periods(quality: Quality) -> Vec<f64> {
    match quality {
        Quality::Full => vec![
            0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0,
        ],
        Quality::Quick => vec![0.01, 0.03, 0.1, 1.0, 10.0],
    }
}

fn probes() -> Vec<f64> {
    (0..=PROBE_INTERVALS)
        .map(|i| (i as f64 / PROBE_INTERVALS as f64).powi(2))
        .collect()
}

/// E-folding distance of the cycle range of Δφ from the piston, on the probes; `None` if the
/// range never falls to 1/e of its piston value (uniform deformation, slow loading).
fn localisation_width(result: &RunResult, x: &[f64]) -> Option<f64> {
    let ranges: Vec<f64> = (0..x.len())
        .map(|j| {
            let values = result.samples.iter().map(|s| s.probes[j].dphi);
            let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
            hi - lo
        })
        .collect();
    let target = ranges[0] / std::f64::consts::E;
    let j = ranges.iter().position(|&r| r <= target)?;
    if j == 0 {
        return None;
    }
    // Log-linear interpolation between probes j − 1 and j.
    let (r0, r1) = (ranges[j - 1].ln(), ranges[j].ln());
    let w = (r0 - target.ln()) / (r0 - r1);
    Some(x[j - 1] + w * (x[j] - x[j - 1]))
}

/// The largest magnitude of the piston extremes `[left min, left max, ..]`.
fn largest_magnitude(quad: &[f64; 4]) -> f64 {
    quad[0].abs().max(quad[1].abs())
}

/// Computes `localisation-t`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let x = probes();
    let cases: Vec<Case> = AMPLITUDES
        .iter()
        .flat_map(|&(a, _)| {
            periods(quality)
                .into_iter()
                .map(move |t| Case::new(PHI0, a, t))
        })
        .collect();
    let outputs = Outputs {
        profiles: false,
        probes: x.clone(),
        ..Outputs::default()
    };
    let outcomes = cases
        .par_iter()
        .map(|&case| {
            let (outcome, start) = solve_periodic(NAME, case, outputs.clone())?;
            Ok((case, outcome, start))
        })
        .collect::<Result<Vec<(Case, Outcome, Start)>, FigureError>>()?;

    let mut measurements: Vec<Measurement> = Vec::new();
    let mut missing = Vec::new();
    let mut groups = Vec::new();
    for &(a, style) in &AMPLITUDES {
        let mut points = Vec::new();
        let mut widths = Vec::new();
        for (case, outcome, start) in outcomes.iter().filter(|(c, _, _)| c.amplitude == a) {
            let result = match outcome {
                Outcome::Solved(result) => result,
                Outcome::NoSolution(e) => {
                    missing.push(no_solution(case, e, *start));
                    continue;
                }
            };
            let scales = Scales::new(&case.parameters(NAME)?);
            let e = normalised_extremes(a, &scales, &result.extremes);
            points.push((case.period(), e));
            let t = case.period_pi;
            if t <= FAST_MAX {
                if let Some(w) = localisation_width(result, &x) {
                    widths.push((case.period(), w));
                    measurements.push(measurement(
                        format!("width_ratio_A={a}_T={t}pi"),
                        w / t.sqrt(),
                        format!(
                            "e-folding width of the Δφ cycle range ({w:.4}) over √(T/π) at A = {a}, T = {t}π"
                        ),
                    ));
                }
            }
            if t == FAST_MAX {
                measurements.push(measurement(
                    format!("asymmetry_dphi_A={a}_T={t}pi"),
                    asymmetry(&e[0]),
                    format!("|min|/max of Δφ(a, t) at A = {a}, T = {t}π"),
                ));
                measurements.push(measurement(
                    format!("asymmetry_qf_A={a}_T={t}pi"),
                    asymmetry(&e[1]),
                    format!("|min|/max of q_f(a, t) at A = {a}, T = {t}π"),
                ));
            }
        }
        let strain: Vec<(f64, f64)> = points
            .iter()
            .filter(|(t, _)| t / std::f64::consts::PI <= FAST_MAX)
            .map(|(t, e)| (*t, e[0][1] - e[0][0]))
            .collect();
        if let Some(slope) = loglog_slope(&strain) {
            measurements.push(measurement(
                format!("piston_dphi_range_slope_A={a}"),
                slope,
                format!(
                    "log–log slope against T of the cycle range of Δφ(0, t)/Δφ^M (the largest \
                     local strain over Δφ^M ∝ A) over T ≤ {FAST_MAX}π at A = {a} ({} periods); \
                     linear theory (§3.2, the Stokes layer of §3.4): −1/2",
                    strain.len()
                ),
            ));
        }
        if let Some(slope) = loglog_slope(&widths) {
            measurements.push(measurement(
                format!("width_slope_A={a}"),
                slope,
                format!(
                    "log–log slope of the localisation width against T over T ≤ {FAST_MAX}π at A = {a} ({} periods)",
                    widths.len()
                ),
            ));
        }
        if let (Some((t_fast, fast)), Some((t_slow, slow))) = (points.first(), points.last()) {
            let (tf, ts) = (t_fast / std::f64::consts::PI, t_slow / std::f64::consts::PI);
            measurements.extend([
                measurement(
                    format!("asymmetry_dphi_A={a}_shortest"),
                    asymmetry(&fast[0]),
                    format!("|min|/max of Δφ(a, t) at A = {a}, shortest solved T = {tf:.4}π"),
                ),
                measurement(
                    format!("asymmetry_qf_A={a}_shortest"),
                    asymmetry(&fast[1]),
                    format!("|min|/max of q_f(a, t) at A = {a}, shortest solved T = {tf:.4}π"),
                ),
                measurement(
                    format!("far_field_dphi_range_A={a}"),
                    fast[0][3] - fast[0][2],
                    format!("cycle range of Δφ(1, t)/Δφ^M at A = {a}, T = {tf:.4}π"),
                ),
                measurement(
                    format!("far_field_sigma_max_A={a}"),
                    fast[2][3],
                    format!("max of σ'(1, t)/A at A = {a}, T = {tf:.4}π (< 0: compression)"),
                ),
                measurement(
                    format!("far_field_sigma_min_A={a}"),
                    fast[2][2],
                    format!("min of σ'(1, t)/A at A = {a}, T = {tf:.4}π"),
                ),
                measurement(
                    format!("piston_dphi_max_ratio_A={a}"),
                    fast[0][1] / slow[0][1],
                    format!(
                        "max of Δφ(0, t)/Δφ^M at the shortest solved T = {tf:.4}π over that at \
                         T = {ts}π, A = {a}"
                    ),
                ),
                measurement(
                    format!("piston_sigma_max_ratio_A={a}"),
                    largest_magnitude(&fast[2]) / largest_magnitude(&slow[2]),
                    format!(
                        "max of |σ'(0, t)|/A at the shortest solved T = {tf:.4}π over that at \
                         T = {ts}π, A = {a}"
                    ),
                ),
                measurement(
                    format!("slow_left_right_dphi_A={a}"),
                    left_right_difference(&slow[0]),
                    format!(
                        "largest difference of the X = 0 and X = 1 extremes of Δφ/Δφ^M at A = {a}, T = {ts}π"
                    ),
                ),
            ]);
        }
        groups.push((style, format!("A = {a}"), points));
    }
    measurements.extend(missing);
    Ok(Figure {
        name: NAME,
        title: "Figure 6: extremes at the piston and the far side against T".into(),
        columns: 3,
        panels: extremes_panels("T", &groups),
        table: None,
        measurements,
    })
}
