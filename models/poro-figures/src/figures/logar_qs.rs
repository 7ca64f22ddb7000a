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

use super::study_support::{rms_figure, trend, RmsFigure, RmsPoint, RmsStudy};
use crate::model::{Figure, LineStyle, Quality, Series};
use crate::FigureError;

/// The slow and fast ranges of T/π for the slopes against T: those of figure 3.
pub use super::logar_lpe::{FAST, SLOW};

fn qs(p: &RmsPoint) -> f64 {
    p.qs
}

/// The 1/T line above T = 1 and the 1/√T line below, through the slowest and the fastest case
/// of the smallest A.
fn period_trends(study: &RmsStudy) -> Vec<Series> {
    let slow = study.at_amplitude(study.amplitudes[0]);
    let (Some(first), Some(last)) = (slow.first(), slow.last()) else {
        return Vec::new();
    };
    let (t_lo, t_hi) = (first.case.period(), last.case.period());
    vec![
        trend((t_hi, last.qs), -1.0, (1.0, t_hi), "∝ 1/T (T > 1)"),
        trend((t_lo, first.qs), -0.5, (t_lo, 1.0), "∝ 1/√T (T < 1)").styled(LineStyle::Dashed),
    ]
}

/// Computes `logar-qs`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    rms_figure(
        &RmsFigure {
            name: "logar-qs",
            title: "Figure 4: RMS relative difference of φ(a, t) to the quasi-static solution",
            against: "qs",
            value: qs,
            ranges: [SLOW, FAST],
            period_trends,
            amplitude_trend: (1.0, "∝ A"),
        },
        quality,
    )
}
