//! Figure 8 of the paper (`different-a`): fast loading T = 0.1π, φ0 = 0.75 and A = 0.01,
//! 0.1, 0.2, one column each.
//!
//! Rows (caption): profiles of Δφ/Δφ^M against X at phases 0, 0.1, …, 1; q_f/q_f* against t at
//! X = 0, 0.1, …, 1; the σ'(a, t) phase portrait from rest to 20T.
//!
//! Measurements, per A (the text of §4.2: increasing A amplifies the asymmetry of Δφ and q_f at
//! the piston, the normalisation captures the leading-order effect of A, and σ'(a, t) shows
//! more hysteresis and larger normalised magnitudes as A grows):
//! - `dphi_asymmetry_A=…`, `qf_asymmetry_A=…`: |min| / max of Δφ(a, t) and q_f(a, t);
//! - `dphi_min_A=…`: min over the cycle of Δφ(a, t)/Δφ^M (collapse: O(1) for every A);
//! - `sigma_min_A=…`: min of σ'(a, t)/A;
//! - `loop_area_A=…`: −∮ σ' da / A²;
//! - `raw_range_ratio_{dphi,qf,sigma}`: the cycle range of the raw (unnormalised) piston value
//!   at the largest A over that at the smallest (the paper's "two orders of magnitude").

use crate::common::{
    column_figure, fluid_flux, loop_area, measurement, piston_asymmetries, porosity_change, Case,
    ColumnRuns, Row,
};
use crate::model::{Figure, Quality};
use crate::FigureError;
use poroelastic::simulation::{Extremes, Range};

const NAME: &str = "different-a";

/// Picks one field's range out of the extremes of a run.
type Pick = fn(&Extremes) -> Range;

/// Amplitudes of the columns.
pub fn amplitudes(quality: Quality) -> &'static [f64] {
    match quality {
        Quality::Full => &[0.01, 0.1, 0.2],
        Quality::Quick => &[0.01, 0.2],
    }
}

/// Computes `different-a`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let cases: Vec<(Case, String)> = amplitudes(quality)
        .iter()
        .map(|&a| (Case::paper(0.75, a, 0.1), format!("A = {a}")))
        .collect();
    let rows = [
        Row::Profile("Δφ/Δφ^M", "Δφ/Δφ^M", porosity_change),
        Row::TimeSeries("q_f/q_f^*", "q_f/q_f^*", fluid_flux),
        Row::Portrait,
    ];
    let (panels, runs) = column_figure(&cases, &rows, quality, NAME)?;
    let mut measurements = Vec::new();
    for r in &runs {
        let a = r.case.amplitude;
        let scales = r.case.scales(NAME)?;
        measurements.extend(piston_asymmetries(&format!("A={a}"), &r.periodic));
        measurements.extend([
            measurement(
                format!("dphi_min_A={a}"),
                r.periodic.extremes.dphi_piston.min / scales.porosity_change,
                "min of Δφ(a,t)/Δφ^M",
            ),
            measurement(
                format!("sigma_min_A={a}"),
                r.periodic.extremes.sigma_piston.min / a,
                "min of σ'(a,t)/A",
            ),
            measurement(
                format!("loop_area_A={a}"),
                loop_area(&r.periodic, a),
                "−∮σ' da / A² of the periodic loop",
            ),
        ]);
    }
    if let (Some(small), Some(large)) = (runs.first(), runs.last()) {
        let range = |r: &ColumnRuns, pick: Pick| {
            let x = pick(&r.periodic.extremes);
            x.max - x.min
        };
        let fields: [(&str, Pick); 3] = [
            ("dphi", |e| e.dphi_piston),
            ("qf", |e| e.qf_piston),
            ("sigma", |e| e.sigma_piston),
        ];
        let ratio = large.case.amplitude / small.case.amplitude;
        for (field, pick) in fields {
            measurements.push(measurement(
                format!("raw_range_ratio_{field}"),
                range(large, pick) / range(small, pick),
                format!(
                    "cycle range of the raw {field} at the piston at A = {} over that at A = {} \
                     (amplitude ratio {ratio})",
                    large.case.amplitude, small.case.amplitude
                ),
            ));
        }
    }
    Ok(Figure {
        name: NAME,
        title: "Figure 8: φ_0 = 0.75, T = 0.1π, three amplitudes (Hencky, Kozeny–Carman)".into(),
        columns: cases.len(),
        panels,
        table: None,
        measurements,
    })
}
