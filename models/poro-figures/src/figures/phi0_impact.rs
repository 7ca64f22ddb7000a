//! Figure 10 of the paper (`phi0-impact`, label fig:phi0_impact): mid-cycle profiles of Δφ
//! against X for three relaxed porosities φ0 = 0.25, 0.5, 0.75 (dark to light) at A = 0.01,
//! for T = 0.1π (fast loading, solid) and T = 10π (slow loading, dashed); raw (left) and
//! normalised by Δφ^M (right).
//!
//! Parameters: the paper's text (§4.3) says A = 0.01, its caption A = 0.1. This figure uses the
//! text's A = 0.01, which figure 11 (same three φ0) also uses, because with A = 0.1 the model
//! has no solution for φ0 = 0.25 at T = 0.1π (the Kozeny–Carman pores close at the piston;
//! `docs/model-defaults.md`). The caption's cases are run too and recorded as measurements
//! `caption_A=0.1_…` (1 = solved, 0 = no solution).
//!
//! The paper reads off: the raw |Δφ| grows as φ0 decreases (the same volume change is a larger
//! share of the pore volume), and normalising by Δφ^M captures the leading-order effect of φ0,
//! with small deviations at the piston for fast loading. Measured (claim 5 of docs/figures.md): the collapse
//! index of raw and normalised profiles, over all X and for X ≥ 0.1, and the largest
//! |Δφ/Δφ^M + 1|.

use super::study_support::{
    collapse_measurements, measurement, profile_family, profile_panels, series_only, solve, Case,
    Outcome,
};
use crate::model::{Figure, LineStyle, Quality};
use crate::FigureError;
use rayon::prelude::*;

const NAME: &str = "phi0-impact";

/// The amplitude of the paper's text.
pub const AMPLITUDE: f64 = 0.01;
/// The amplitude of the paper's caption.
pub const CAPTION_AMPLITUDE: f64 = 0.1;
/// The three relaxed porosities (those of figure 11).
const PHI0S: [f64; 3] = [0.25, 0.5, 0.75];

/// Fast and slow periods T/π with their line styles and tags.
const PERIODS: [(f64, LineStyle, &str); 2] = [
    (0.1, LineStyle::Solid, "FL"),
    (10.0, LineStyle::Dashed, "SL"),
];

/// Start of the far region, away from the piston layer.
pub const X_FAR: f64 = 0.1;

fn label(case: &Case) -> String {
    format!("φ_0 = {}, T = {}π", case.phi0, case.period_pi)
}

/// Computes `phi0-impact`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    let mut families = Vec::new();
    let mut measurements = Vec::new();
    let mut missing = Vec::new();
    for &(t, style, tag) in &PERIODS {
        let cases: Vec<Case> = PHI0S
            .iter()
            .map(|&phi0| Case::new(phi0, AMPLITUDE, t))
            .collect();
        let (family, lost) = profile_family(NAME, &cases, style)?;
        measurements.extend(collapse_measurements(&family, tag, X_FAR));
        missing.extend(lost);
        families.push(family);
    }
    let caption: Vec<Case> = PERIODS
        .iter()
        .flat_map(|&(t, _, _)| PHI0S.map(|phi0| Case::new(phi0, CAPTION_AMPLITUDE, t)))
        .collect();
    let solved = caption
        .par_iter()
        .map(|&case| Ok((case, solve(NAME, case, series_only())?)))
        .collect::<Result<Vec<(Case, Outcome)>, FigureError>>()?;
    for (case, outcome) in &solved {
        let (value, what) = match outcome {
            Outcome::Solved(_) => (1.0, "solved".to_string()),
            Outcome::NoSolution(e) => (0.0, format!("no solution: {e}")),
        };
        measurements.push(measurement(
            format!(
                "caption_A={}_phi0={}_T={}pi",
                case.amplitude, case.phi0, case.period_pi
            ),
            value,
            format!("the caption's case {}: {what}", case.label()),
        ));
    }
    measurements.extend(missing);
    Ok(Figure {
        name: NAME,
        title: "Figure 10: mid-cycle Δφ profiles for three relaxed porosities (A = 0.01)".into(),
        columns: 2,
        panels: profile_panels(&families, label),
        table: None,
        measurements,
    })
}
