//! Claim 6 of docs/figures.md (appendix C, figure 14): the transient decays like e^{−π² t}, with a rate that
//! drifts with the amplitude A.
//!
//! The rate is measured on δ(t), the RMS relative difference of φ(X, t) and φ(X, t + T) on 11
//! Lagrangian points, from one run from rest (`transition::transient`, Quality::Quick:
//! Chebyshev degree 32, rtol 1e-8). Linearising ∂J/∂t = ∂X(D_L(J) ∂X J) about a uniform state
//! J̄ gives the slowest mode cos πX with rate π² D_L(J̄), D_L(1) = 1 and, for Hencky with
//! Kozeny–Carman at φ0 = 0.75, D_L(1 − ε) = 1 + ε + O(ε²); for fast loading the bulk sits at
//! the mean compression J̄ = 1 − A/2, so the per-cycle rate is π²(1 + A/2 + O(A²)).
//!
//! Numerical error of a measured rate: the per-cycle rate ln(δ(t)/δ(t + T))/T is exact for one
//! Floquet mode; the second mode is e^{−3π²·0.25} ≈ 6e-4 of the first at the window start
//! t = 0.25, and the window ends at δ = 1e-7, four decades above the ~1e-11 plateau of δ
//! (integration noise), so the rate is accurate to ~1e-3 relative; the degree-32 grid resolves
//! the smooth slow mode far below that.

use approx::abs_diff_eq;
use poro_figures::figures::transition::{mean_compression_rate, transient};
use poro_figures::Quality;
use std::f64::consts::PI;

const PHI0: f64 = 0.75;
const PI2: f64 = PI * PI;

fn cycle_rate(amplitude: f64, period: f64) -> f64 {
    let r = transient(PHI0, amplitude, period, Quality::Quick).unwrap();
    assert!(r.cycle_rate.is_finite(), "no whole cycle in the fit window");
    r.cycle_rate
}

#[test]
fn small_amplitude_decays_at_pi_squared() {
    // A = 0.01, T = 0.1π: the drift A/2 = 0.5 % plus the ~0.1 % measurement error is within 1 %.
    let rate = cycle_rate(0.01, 0.1 * PI);
    assert!(
        abs_diff_eq!(rate / PI2, 1.0, epsilon = 0.01),
        "rate/π² = {}",
        rate / PI2
    );
    // And it is the uniform-state rate at the mean compression, π² D_L(1 − A/2), to the
    // O(A²) ≈ 1e-4 remainder plus the 1e-3 measurement error.
    let uniform = mean_compression_rate(PHI0, 0.01).unwrap();
    assert!(
        abs_diff_eq!(rate / uniform, 1.0, epsilon = 2e-3),
        "rate/π² = {}, D_L(1 − A/2) = {}",
        rate / PI2,
        uniform / PI2
    );
}

#[test]
fn rate_drifts_linearly_with_amplitude() {
    // First order in A: (rate − π²) ∝ A, so the drift at A = 0.05 is five times that at
    // A = 0.01; the O(A²) term changes the ratio by ~10 % at A = 0.05 (the drift at A = 0.2
    // is 2/3 of linear), and the measurement error of each drift (~1e-3 of π² against drifts of
    // 5e-3 and 2.5e-2) adds up to 20 % of the ratio at A = 0.01: allow ±25 %.
    let period = 0.1 * PI;
    let small = cycle_rate(0.01, period) / PI2 - 1.0;
    let larger = cycle_rate(0.05, period) / PI2 - 1.0;
    let ratio = larger / small;
    assert!(
        abs_diff_eq!(ratio / 5.0, 1.0, epsilon = 0.25),
        "drift ratio {ratio}"
    );
    // At the paper's largest amplitude the decay is still e^{−π² t} within 10 % (the paper's
    // "confirms the exponential decay"), and the drift (first order A/2 = 10 %) is resolved:
    // more than 3 %, thirty times the measurement error.
    let large = cycle_rate(0.2, period) / PI2 - 1.0;
    assert!(large > 0.03 && large < 0.1, "drift at A = 0.2: {large}");
}

#[test]
fn slow_loading_transient_decays_before_the_layer_is_compressed() {
    // T = 4π: the transient is gone by t ≈ 1.3, when a(t) = (A/2)(1 − cos(t/2)) ≤ 0.02, so the
    // rate over the window is π² D_L(1 − a) within D_L(0.98) − 1 ≈ 2 % of π².
    let r = transient(PHI0, 0.2, 4.0 * PI, Quality::Quick).unwrap();
    assert!(
        abs_diff_eq!(r.rate / PI2, 1.0, epsilon = 0.02),
        "rate/π² = {}",
        r.rate / PI2
    );
}
