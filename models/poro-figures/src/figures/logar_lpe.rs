//! Figure 3 of the paper (`logar-lpe`, label fig:logar_lpe): RMS relative difference of
//! φ(a, t) over one periodic cycle between the full numerical solution and the
//! linear-poroelastic solution, against T for fixed A (left) and against A for fixed T
//! (right), φ0 = 0.75, A = 0.02–0.2, T = 0.001π–10π (log–log).
//!
//! The paper (§4.1) reads off: the difference scales like A² at fixed T (linear poroelasticity
//! is first order in the strain, so its error is second order), is insensitive to T for
//! T ≳ 1 and grows like 1/T for faster loading (the piston strain grows like A/√T, so its
//! square like A²/T). Measured here: the least-squares log–log slopes against A at each T,
//! and against T at each A over the slow (T ≥ π) and fast (T ≤ 0.05π) ranges. Cases without
//! a solution (large A at short T) are left out and listed as measurements.

use super::study_support::{
    amplitude_slopes, period_slope, rms_panels, rms_study, trend, RmsPoint,
};
use crate::model::{Figure, Quality};
use crate::FigureError;

const NAME: &str = "logar-lpe";

/// The slow range of T/π for the slope against T ("T ≳ 1").
pub const SLOW: (f64, f64) = (1.0, 10.0);
/// The fast range of T/π for the slope against T.
pub const FAST: (f64, f64) = (0.0, 0.05);

fn lpe(p: &RmsPoint) -> f64 {
    p.lpe
}

/// Computes `logar-lpe`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let study = rms_study(NAME, quality)?;
    let what = "the RMS relative difference to lpe";
    let mut measurements = amplitude_slopes(&study, lpe, what);
    for &a in &study.amplitudes {
        measurements.extend(period_slope(&study, lpe, what, a, SLOW, "slow"));
        measurements.extend(period_slope(&study, lpe, what, a, FAST, "fast"));
    }
    measurements.extend(study.max_cycles());
    measurements.extend(study.missing.iter().cloned());
    let (mut left, mut right) = rms_panels(&study, lpe, "RMS relative difference to lpe");
    if let Some(first) = study.at_amplitude(study.amplitudes[0]).first() {
        let t_max = study.periods_pi[study.periods_pi.len() - 1] * std::f64::consts::PI;
        let x0 = first.case.period();
        left.series
            .push(trend((x0, first.lpe), -1.0, (x0, t_max.min(1.0)), "∝ 1/T"));
    }
    if let Some(first) = study
        .at_period(study.periods_pi[study.periods_pi.len() - 1])
        .first()
    {
        let a_max = study.amplitudes[study.amplitudes.len() - 1];
        let x0 = first.case.amplitude;
        right
            .series
            .push(trend((x0, first.lpe), 2.0, (x0, a_max), "∝ A²"));
    }
    Ok(Figure {
        name: NAME,
        title: "Figure 3: RMS relative difference of φ(a, t) to linear poroelasticity".into(),
        columns: 2,
        panels: vec![left, right],
        table: None,
        measurements,
    })
}
