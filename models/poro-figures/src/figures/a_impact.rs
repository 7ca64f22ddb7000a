//! Figure 7 of the paper (`a-impact`, label fig:A_impact): mid-cycle (t = T/2 of a periodic
//! cycle) profiles of Δφ against X for φ0 = 0.75 and five amplitudes A = 0.002–0.2 (dark to
//! light), at T = 0.1π (fast loading, solid) and T = 10π (slow loading, dashed); raw (left)
//! and normalised by Δφ^M = |(φ0 − A)/(1 − A) − ⟨φ̄⟩| (right).
//!
//! The paper (§4.2) reads off: slow-loading profiles are uniform and collapse onto
//! Δφ/Δφ^M = −1 by construction (Δφ^M is the quasi-static mid-cycle change); fast-loading
//! profiles nearly collapse onto a master curve, with the largest deviations near the piston.
//! Measured (claim 5 of docs/figures.md): the collapse index (largest spread across A over the largest
//! magnitude) of raw and normalised profiles, over all X and away
//! from the piston (X ≥ 0.1), and the largest |Δφ/Δφ^M + 1|.

use super::study_support::{collapse_measurements, profile_family, profile_panels, Case, PHI0};
use crate::model::{Figure, LineStyle, Quality};
use crate::FigureError;

const NAME: &str = "a-impact";

/// Fast and slow periods T/π with their line styles and tags.
const PERIODS: [(f64, LineStyle, &str); 2] = [
    (0.1, LineStyle::Solid, "FL"),
    (10.0, LineStyle::Dashed, "SL"),
];

/// Start of the far region, away from the piston layer (width √(T/π) ≈ 0.3 at T = 0.1π).
pub const X_FAR: f64 = 0.1;

fn amplitudes(quality: Quality) -> Vec<f64> {
    match quality {
        Quality::Full => vec![0.002, 0.01, 0.05, 0.1, 0.2],
        Quality::Quick => vec![0.002, 0.05, 0.2],
    }
}

fn label(case: &Case) -> String {
    format!("A = {}, T = {}π", case.amplitude, case.period_pi)
}

/// Computes `a-impact`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let mut families = Vec::new();
    let mut measurements = Vec::new();
    let mut missing = Vec::new();
    for &(t, style, tag) in &PERIODS {
        let cases: Vec<Case> = amplitudes(quality)
            .into_iter()
            .map(|a| Case::new(PHI0, a, t))
            .collect();
        let (family, lost) = profile_family(NAME, &cases, style)?;
        measurements.extend(collapse_measurements(&family, tag, X_FAR));
        missing.extend(lost);
        families.push(family);
    }
    measurements.extend(missing);
    Ok(Figure {
        name: NAME,
        title: "Figure 7: mid-cycle Δφ profiles for five amplitudes".into(),
        columns: 2,
        panels: profile_panels(&families, label),
        table: None,
        measurements,
    })
}
