//! Figure 5 of the paper (`different-t`): φ0 = 0.75, A = 0.1 and T = 0.03π, 0.1π (fast
//! loading, FL), π and 10π (slow loading, SL), one column each.
//!
//! Rows (caption, plus the fourth row the text of §4.1 describes): profiles of u_s/A and of
//! Δφ/Δφ^M against X at phases 0, 0.1, …, 1; q_f/q_f* against t at X = 0, 0.1, …, 1; the
//! σ'(a, t) phase portrait from rest to 20T.
//!
//! Measurements, per T (claim 4 and the text):
//! - `width_T=…`: the localisation width of the cyclic deformation
//!   ([`crate::common::localisation_width`]) and `width_over_sqrtT_T=…` (FL localises within
//!   ~√T of the piston);
//! - `dphi_asymmetry_T=…`, `qf_asymmetry_T=…`: |min| / max over the cycle of Δφ(a, t) and
//!   q_f(a, t) (1 for a symmetric response; the paper: progressively more symmetric as T grows);
//! - `wall_dphi_range_T=…`: max − min of Δφ(1, t)/Δφ^M (the far field becomes static for FL);
//! - `max_wall_sigma_T=…`: max over the cycle of σ'(1, t)/A (FL: the right "remains
//!   compressed throughout the cycle", σ' < 0);
//! - `loop_area_T=…`: −∮ σ' da / A² (hysteresis decreasing with T).

use crate::common::{
    column_figure, displacement, fluid_flux, localisation_width, loop_area, measurement,
    pi_multiple, piston_asymmetries, porosity_change, Case, Row,
};
use crate::model::{Figure, Quality};
use crate::FigureError;

const NAME: &str = "different-t";

/// T/π of the columns.
pub fn periods(quality: Quality) -> &'static [f64] {
    match quality {
        Quality::Full => &[0.03, 0.1, 1.0, 10.0],
        Quality::Quick => &[0.03, 1.0],
    }
}

/// Computes `different-t`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let cases: Vec<(Case, String)> = periods(quality)
        .iter()
        .map(|&t| {
            (
                Case::paper(0.75, 0.1, t),
                if t == 1.0 {
                    "T = π".to_string()
                } else {
                    format!("T = {t}π")
                },
            )
        })
        .collect();
    let rows = [
        Row::Profile("u_s/A", "u_s/A", displacement),
        Row::Profile("Δφ/Δφ^M", "Δφ/Δφ^M", porosity_change),
        Row::TimeSeries("q_f/q_f^*", "q_f/q_f^*", fluid_flux),
        Row::Portrait,
    ];
    let (panels, runs) = column_figure(&cases, &rows, quality, NAME)?;
    let mut measurements = Vec::new();
    for r in &runs {
        let t = pi_multiple(r.case.period);
        let s = &r.periodic.samples;
        let scales = r.case.scales(NAME)?;
        let width = localisation_width(&r.periodic);
        let wall: Vec<f64> = s
            .iter()
            .map(|s| s.wall.dphi / scales.porosity_change)
            .collect();
        let wall_max = wall.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let wall_min = wall.iter().cloned().fold(f64::INFINITY, f64::min);
        measurements.extend([
            measurement(
                format!("width_T={t}pi"),
                width,
                "X where the cycle range of Δφ falls to 1/e of its piston value",
            ),
            measurement(
                format!("width_over_sqrtT_T={t}pi"),
                width / r.case.period.sqrt(),
                "localisation width / √T",
            ),
        ]);
        measurements.extend(piston_asymmetries(&format!("T={t}pi"), &r.periodic));
        measurements.extend([
            measurement(
                format!("wall_dphi_range_T={t}pi"),
                wall_max - wall_min,
                "max − min over the cycle of Δφ(1,t)/Δφ^M",
            ),
            measurement(
                format!("max_wall_sigma_T={t}pi"),
                r.periodic.extremes.sigma_right.max / r.case.amplitude,
                "max over the cycle of σ'(1,t)/A (< 0: the wall stays compressed)",
            ),
            measurement(
                format!("loop_area_T={t}pi"),
                loop_area(&r.periodic, r.case.amplitude),
                "−∮σ' da / A² of the periodic loop",
            ),
        ]);
    }
    Ok(Figure {
        name: NAME,
        title: "Figure 5: φ_0 = 0.75, A = 0.1, four periods (Hencky, Kozeny–Carman)".into(),
        columns: cases.len(),
        panels,
        table: None,
        measurements,
    })
}
