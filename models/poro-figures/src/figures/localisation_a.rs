//! Figure 9 of the paper (`localisation-a`, label fig:localisationA): the transition from
//! small to large deformations as A increases. Normalised maxima and minima over one periodic
//! cycle of Δφ/Δφ^M, q_f/q_f* and σ'/A at the piston (X = 0, blue) and at the wall (X = 1,
//! red; q_f at X = 1/2), against A (log axis), for T = 0.1π (solid) and T = 10π (dotted),
//! φ0 = 0.75. Maxima are drawn with markers, minima without.
//!
//! The paper (§4.2) reads off: for small A the normalised extremes become independent of A and
//! those of Δφ and q_f symmetric; for slow loading the left and right values of Δφ and σ' are
//! equal; for fast loading the values at the piston grow increasingly asymmetric, biased
//! downward, as A increases. Measured (claim 4 of docs/figures.md): the asymmetry |min|/max of Δφ(a, t) and
//! q_f(a, t) at each A for T = 0.1π, the change of the normalised piston extremes between the
//! two smallest amplitudes, and the slow-loading left–right difference at the largest A.

use super::study_support::{
    asymmetry, extremes_panels, left_right_difference, measurement, no_solution,
    normalised_extremes, series_only, solve, Case, Outcome, Start, PHI0,
};
use crate::model::{Figure, LineStyle, Quality};
use crate::FigureError;
use poroelastic::analytic::Scales;
use rayon::prelude::*;

const NAME: &str = "localisation-a";

/// The two periods T/π of the figure, with their line styles.
const PERIODS: [(f64, LineStyle); 2] = [(0.1, LineStyle::Solid), (10.0, LineStyle::Dotted)];

fn amplitudes(quality: Quality) -> Vec<f64> {
    match quality {
        Quality::Full => vec![0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.15, 0.2],
        Quality::Quick => vec![0.001, 0.002, 0.02, 0.2],
    }
}

/// Computes `localisation-a`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let cases: Vec<Case> = PERIODS
        .iter()
        .flat_map(|&(t, _)| {
            amplitudes(quality)
                .into_iter()
                .map(move |a| Case::new(PHI0, a, t))
        })
        .collect();
    let outcomes = cases
        .par_iter()
        .map(|&case| Ok((case, solve(NAME, case, series_only())?)))
        .collect::<Result<Vec<(Case, Outcome)>, FigureError>>()?;
    let mut measurements = Vec::new();
    let mut missing = Vec::new();
    let mut groups = Vec::new();
    for &(t, style) in &PERIODS {
        let mut points = Vec::new();
        for (case, outcome) in outcomes.iter().filter(|(c, _)| c.period_pi == t) {
            match outcome {
                Outcome::Solved(result) => {
                    let scales = Scales::new(&case.parameters(NAME)?);
                    let a = case.amplitude;
                    let e = normalised_extremes(a, &scales, &result.extremes);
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
                    points.push((a, e));
                }
                Outcome::NoSolution(e) => missing.push(no_solution(case, e, Start::Rest)),
            }
        }
        if let [(a1, e1), (a2, e2), ..] = points.as_slice() {
            let change = (0..3)
                .flat_map(|q| [0, 1].map(|c| (e2[q][c] - e1[q][c]).abs() / e1[q][c].abs()))
                .fold(0.0, f64::max);
            measurements.push(measurement(
                format!("small_A_change_T={t}pi"),
                change,
                format!(
                    "largest relative change of the normalised piston extremes from A = {a1} to {a2} at T = {t}π"
                ),
            ));
        }
        if let Some((a, e)) = points.last() {
            measurements.push(measurement(
                format!("left_right_dphi_T={t}pi"),
                left_right_difference(&e[0]),
                format!(
                    "largest difference of the X = 0 and X = 1 extremes of Δφ/Δφ^M at A = {a}, T = {t}π"
                ),
            ));
        }
        groups.push((style, format!("T = {t}π"), points));
    }
    measurements.extend(missing);
    Ok(Figure {
        name: NAME,
        title: "Figure 9: extremes at the piston and the far side against A".into(),
        columns: 3,
        panels: extremes_panels("A", &groups),
        table: None,
        measurements,
    })
}
