//! Figure 11 of the paper (`different-phi0`): A = 0.01, T = 0.1π and φ0 = 0.25, 0.5, 0.75,
//! one column each.
//!
//! Rows (caption): profiles of Δφ/Δφ^M against X at phases 0, 0.1, …, 1; the σ'(a, t) phase
//! portrait from rest to 20T. (The caption and the text of §4.3 agree on A = 0.01 here; it is
//! figure 10 whose caption says A = 0.1 while its text says A = 0.01.)
//!
//! Measurements, per φ0 (the text: the normalisation captures the primary impact of φ0 on Δφ
//! and on σ'(a, t)):
//! - `dphi_min_phi0=…`, `dphi_max_phi0=…`: extremes of Δφ(a, t)/Δφ^M;
//! - `sigma_min_phi0=…`: min of σ'(a, t)/A;
//! - `loop_area_phi0=…`: −∮ σ' da / A²;
//! - `dphi_collapse_spread`: the largest difference between the columns' normalised Δφ
//!   profiles at equal phase and X, over the largest |Δφ/Δφ^M| (0 for a perfect collapse).

use crate::common::{column_figure, loop_area, measurement, porosity_change, Case, Row};
use crate::model::{Figure, Quality};
use crate::FigureError;

const NAME: &str = "different-phi0";

/// Relaxed porosities of the columns.
pub fn porosities(quality: Quality) -> &'static [f64] {
    match quality {
        Quality::Full => &[0.25, 0.5, 0.75],
        Quality::Quick => &[0.25, 0.75],
    }
}

/// Computes `different-phi0`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let cases: Vec<(Case, String)> = porosities(quality)
        .iter()
        .map(|&p| (Case::paper(p, 0.01, 0.1), format!("φ_0 = {p}")))
        .collect();
    let rows = [
        Row::Profile("Δφ/Δφ^M", "Δφ/Δφ^M", porosity_change),
        Row::Portrait,
    ];
    let (panels, runs) = column_figure(&cases, &rows, quality, NAME)?;
    let mut measurements = Vec::new();
    let mut normalised = Vec::new();
    for r in &runs {
        let p = r.case.phi0;
        let scales = r.case.scales(NAME)?;
        let e = &r.periodic.extremes;
        normalised.push(
            r.periodic
                .profiles
                .iter()
                .flat_map(|snap| snap.points.iter().map(|q| q.dphi / scales.porosity_change))
                .collect::<Vec<f64>>(),
        );
        measurements.extend([
            measurement(
                format!("dphi_min_phi0={p}"),
                e.dphi_piston.min / scales.porosity_change,
                "min of Δφ(a,t)/Δφ^M",
            ),
            measurement(
                format!("dphi_max_phi0={p}"),
                e.dphi_piston.max / scales.porosity_change,
                "max of Δφ(a,t)/Δφ^M",
            ),
            measurement(
                format!("sigma_min_phi0={p}"),
                e.sigma_piston.min / r.case.amplitude,
                "min of σ'(a,t)/A",
            ),
            measurement(
                format!("loop_area_phi0={p}"),
                loop_area(&r.periodic, r.case.amplitude),
                "−∮σ' da / A² of the periodic loop",
            ),
        ]);
    }
    let scale = normalised
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    let mut spread = 0.0f64;
    for u in &normalised {
        for v in &normalised {
            for (x, y) in u.iter().zip(v) {
                spread = spread.max((x - y).abs());
            }
        }
    }
    measurements.push(measurement(
        "dphi_collapse_spread",
        spread / scale,
        "max difference of Δφ/Δφ^M between the columns at equal phase and X, over max |Δφ/Δφ^M|",
    ));
    Ok(Figure {
        name: NAME,
        title: "Figure 11: A = 0.01, T = 0.1π, three porosities (Hencky, Kozeny–Carman)".into(),
        columns: cases.len(),
        panels,
        table: None,
        measurements,
    })
}
