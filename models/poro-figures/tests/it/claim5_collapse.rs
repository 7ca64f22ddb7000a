//! Claim 5 of docs/figures.md (figures 7 and 10, `a-impact`, `phi0-impact`): normalising the mid-cycle Δφ
//! profiles by Δφ^M collapses them across A and across φ0. Measured on the figures at
//! Quality::Quick by the collapse index (largest spread across the family over the largest
//! magnitude; 0 for identical curves).

use poro_figures::figures::build;
use poro_figures::model::{Figure, Quality};

/// Slow loading (T = 10π): at mid-cycle ȧ = 0, so the departure from the quasi-static value
/// Δφ/Δφ^M = −1 is second order in ω = 2π/T; linear theory gives |ω²(1/24 − 1/12 + 7/360)|
/// = ω²/45 ≈ 8.9e-4 at the piston. Bound 2e-3 (nonlinear corrections of relative size O(A)).
const SLOW_BOUND: f64 = 2e-3;

fn assert_collapse(figure: &Figure, raw_min: f64, normalised_max: f64) {
    let raw = figure.measurement("collapse_raw_FL").unwrap();
    let normalised = figure.measurement("collapse_normalised_FL").unwrap();
    assert!(raw > raw_min, "raw profiles spread {raw}");
    assert!(
        normalised < normalised_max,
        "normalised profiles spread {normalised}"
    );
    let slow = figure.measurement("max_deviation_from_qs_SL").unwrap();
    assert!(slow < SLOW_BOUND, "slow loading |Δφ/Δφ^M + 1| = {slow}");
    assert!(figure.measurement("collapse_normalised_SL").unwrap() < SLOW_BOUND);
}

#[test]
fn normalisation_collapses_profiles_across_amplitude() {
    // A = 0.002, 0.05, 0.2: the raw profiles differ ~100-fold (index 1 − 0.002/0.2 ≈ 0.99);
    // normalised, fast loading keeps a spread from the piston nonlinearity (measured 0.18 at
    // Full): the paper's "nearly collapse" is asserted as an index below 0.25, four times
    // below the raw one.
    let figure = build("a-impact", Quality::Quick).unwrap();
    assert_collapse(&figure, 0.9, 0.25);
}

#[test]
fn normalisation_collapses_profiles_across_relaxed_porosity() {
    // φ0 = 0.25, 0.5, 0.75 at A = 0.01: raw Δφ^M differs about threefold (index ≈ 0.67);
    // normalised, fast loading leaves the spread of the piston nonlinearity, which grows with
    // the strain ∝ (1 − φ0)-weighted A√(π/T) (measured 0.08 at Full, = Quick): asserted below
    // 0.15, a quarter of the raw index.
    let figure = build("phi0-impact", Quality::Quick).unwrap();
    assert_collapse(&figure, 0.6, 0.15);
    // The caption's A = 0.1 has no solution at T = 0.1π for φ0 = 0.25 and 0.5.
    assert_eq!(
        figure
            .measurement("caption_A=0.1_phi0=0.25_T=0.1pi")
            .unwrap(),
        0.0
    );
    assert_eq!(
        figure
            .measurement("caption_A=0.1_phi0=0.75_T=0.1pi")
            .unwrap(),
        1.0
    );
}
