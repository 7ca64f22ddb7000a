//! Table 1 (`table-tpe`) against the published table: the printed inputs appear unchanged, the
//! recomputed T_pe = μL²/(k0 M) (μ = 1e-3 Pa s) rounds to the printed "≈" values, and the
//! recomputed T̃ = 1/(f T_pe) ranges agree with the printed ones to their rounding.

use approx::{abs_diff_eq, assert_abs_diff_eq};
use poro_figures::figures::build;
use poro_figures::Quality;

#[test]
fn printed_inputs_and_recomputed_times() {
    let figure = build("table-tpe", Quality::Quick).unwrap();
    let table = figure.table.as_ref().unwrap();
    // One row per loading regime: brain 1, cartilage 2, disc 3, scaffold 1.
    assert_eq!(table.rows.len(), 7);
    assert!(table.rows.iter().all(|r| r.len() == table.header.len()));
    // The published inputs of the brain row (L, Ã, φ0, k0, M, T_pe, f).
    let brain = &table.rows[0];
    for (cell, printed) in brain.iter().zip([
        "Brain ECM",
        "",
        "2e-4",
        "0.1 – 0.2",
        "0.2",
        "2e-15",
        "2e3",
        "≈ 1e1",
    ]) {
        assert_eq!(cell, printed);
    }
    // Published T_pe, printed to one significant figure: the recomputed value must round to
    // it, i.e. lie within half a unit of its leading digit.
    for (tissue, printed) in [
        ("Brain ECM", 10.0_f64),
        ("Cartilage", 1e2),
        ("Intervertebral disc (annulus fibrosus)", 5e4),
        ("Cartilage scaffold (bioreactor)", 4e3),
    ] {
        let computed = figure
            .measurement(&format!("t_pe_seconds_{tissue}"))
            .unwrap();
        let half_unit = 0.5 * 10f64.powf(printed.log10().floor());
        assert!(
            abs_diff_eq!(computed, printed, epsilon = half_unit),
            "{tissue}: T_pe = {computed} vs printed ≈ {printed}"
        );
    }
    // Published T̃/π ranges: brain, cartilage and disc agree to the one-significant-figure
    // rounding of their first digit (≤ 7 %: 0.1061 vs 0.1 is the largest, brain at 0.3 Hz).
    for tissue in [
        "Brain ECM",
        "Cartilage",
        "Intervertebral disc (annulus fibrosus)",
    ] {
        let d = figure
            .measurement(&format!("period_max_relative_deviation_{tissue}"))
            .unwrap();
        assert!(d < 0.07, "{tissue}: T̃ deviates by {d}");
    }
    // The scaffold row prints 1e-4π – 0.1π, but its own T_pe = 4e3 s gives
    // 1/(f T_pe)/π = 7.96e-5 – 0.0796: the paper rounded up by 25 % (recorded in the gallery).
    let scaffold = figure
        .measurement("period_max_relative_deviation_Cartilage scaffold (bioreactor)")
        .unwrap();
    // Both ends: 1 − (1/(0.001 · 4000))/π / 0.1 = 1 − 0.25/(0.1π).
    assert_abs_diff_eq!(
        scaffold,
        (1.0 - 0.25 / (0.1 * std::f64::consts::PI)),
        epsilon = 1e-12
    );
}
