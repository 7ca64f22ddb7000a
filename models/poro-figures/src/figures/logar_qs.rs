//! Figure 4 of the paper (`logar-qs`, label fig:logar_qs): RMS relative difference of
//! φ(a, t) over one periodic cycle between the full numerical solution and the nonlinear
//! quasi-static solution φ_qs = (φ0 − a)/(1 − a), against T for fixed A (left) and against A
//! for fixed T (right), φ0 = 0.75, A = 0.02–0.2, T = 0.001π–10π (log–log).
//!
//! The paper (§4.1) reads off: the difference scales like 1/T for T ≳ 1 (the first
//! non-quasi-static correction is of order ȧ ~ A/T), like 1/√T for shorter periods (the
//! deformation is confined to the piston layer of width √T, where the strain is ~A/√T), and
//! like A. Measured here: the least-squares log–log slopes against A at each T, and against T
//! at each A over the slow (T ≥ π) and fast (T ≤ 0.05π) ranges. The A × T runs are those of
//! figure 3. Cases without a solution are left out and listed as measurements.

use super::study_support::{
    amplitude_slopes, period_slope, rms_panels, rms_study, trend, RmsPoint,
};
use crate::model::{Figure, Quality};
use crate::FigureError;

const NAME: &str = "logar-qs";

/// The slow range of T/π for the slope against T ("T ≳ 1").
pub const SLOW: (f64, f64) = (1.0, 10.0);
/// The fast range of T/π for the slope against T.
pub const FAST: (f64, f64) = (0.0, 0.05);

fn qs(p: &RmsPoint) -> f64 {
    p.qs
}

/// Computes `logar-qs`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let study = rms_study(NAME, quality)?;
    let what = "the RMS relative difference to qs";
    let mut measurements = amplitude_slopes(&study, qs, what);
    for &a in &study.amplitudes {
        measurements.extend(period_slope(&study, qs, what, a, SLOW, "slow"));
        measurements.extend(period_slope(&study, qs, what, a, FAST, "fast"));
    }
    measurements.extend(study.max_cycles());
    measurements.extend(study.missing.iter().cloned());
    let (mut left, mut right) = rms_panels(&study, qs, "RMS relative difference to qs");
    let slow = study.at_amplitude(study.amplitudes[0]);
    if let (Some(first), Some(last)) = (slow.first(), slow.last()) {
        let (t_lo, t_hi) = (first.case.period(), last.case.period());
        left.series
            .push(trend((t_hi, last.qs), -1.0, (1.0, t_hi), "∝ 1/T"));
        left.series
            .push(trend((t_lo, first.qs), -0.5, (t_lo, 1.0), "∝ 1/√T"));
    }
    if let Some(first) = study
        .at_period(study.periods_pi[study.periods_pi.len() - 1])
        .first()
    {
        let a_max = study.amplitudes[study.amplitudes.len() - 1];
        let x0 = first.case.amplitude;
        right
            .series
            .push(trend((x0, first.qs), 1.0, (x0, a_max), "∝ A"));
    }
    Ok(Figure {
        name: NAME,
        title: "Figure 4: RMS relative difference of φ(a, t) to the quasi-static solution".into(),
        columns: 2,
        panels: vec![left, right],
        table: None,
        measurements,
    })
}
