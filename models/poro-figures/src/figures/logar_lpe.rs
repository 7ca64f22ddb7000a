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

use super::study_support::{rms_figure, trend, RmsFigure, RmsPoint, RmsStudy};
use crate::model::{Figure, Quality, Series};
use crate::FigureError;

/// The slow range of T/π for the slope against T ("T ≳ 1").
pub const SLOW: (f64, f64) = (1.0, 10.0);
/// The fast range of T/π for the slope against T.
pub const FAST: (f64, f64) = (0.0, 0.05);

fn lpe(p: &RmsPoint) -> f64 {
    p.lpe
}

/// The 1/T line from the fastest case of the smallest A up to T = 1.
fn period_trends(study: &RmsStudy) -> Vec<Series> {
    let Some(first) = study.at_amplitude(study.amplitudes[0]).first().copied() else {
        return Vec::new();
    };
    let t_max = study.periods_pi[study.periods_pi.len() - 1] * std::f64::consts::PI;
    let x0 = first.case.period();
    vec![trend((x0, first.lpe), -1.0, (x0, t_max.min(1.0)), "∝ 1/T")]
}

/// Computes `logar-lpe`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    rms_figure(
        &RmsFigure {
            name: "logar-lpe",
            title: "Figure 3: RMS relative difference of φ(a, t) to linear poroelasticity",
            against: "lpe",
            value: lpe,
            ranges: [SLOW, FAST],
            period_trends,
            amplitude_trend: (2.0, "∝ A²"),
        },
        quality,
    )
}
