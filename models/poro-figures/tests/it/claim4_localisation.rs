//! Claim 4 of docs/figures.md (figures 6 and 9, `localisation-t`, `localisation-a`): fast loading
//! (T ≲ 0.1π) localises the deformation within ~√T of the piston, the far field is in static
//! compression, and the loading/unloading asymmetry of Δφ(a, t) and q_f(a, t) (minima larger
//! in magnitude than maxima) grows with A. Measured on the figures at Quality::Quick.

use approx::abs_diff_eq;
use poro_figures::figures::build;
use poro_figures::model::Quality;

#[test]
fn fast_loading_localises_within_root_t_over_a_statically_compressed_far_field() {
    let figure = build("localisation-t", Quality::Quick).unwrap();
    // Stokes' second problem: the oscillation decays like e^{−√(π/T) X}, so the e-folding
    // width of the Δφ cycle range is √(T/π). At A = 0.001 the nonlinearity (strain
    // A√(π/T) ≤ 0.01) and the wall's reflection (e^{−2√(π/T)} ≤ 0.2 % for T ≤ 0.1π) are
    // below 1 %, and the interpolation between probes (spacing ≤ 0.05 near X = 0.3) is
    // within a few per cent: 5 %.
    for t in ["0.01", "0.03", "0.1"] {
        let ratio = figure
            .measurement(&format!("width_ratio_A=0.001_T={t}pi"))
            .unwrap();
        assert!(
            abs_diff_eq!(ratio, 1.0, epsilon = 0.05),
            "width/√(T/π) at T = {t}π: {ratio}"
        );
    }
    let slope = figure.measurement("width_slope_A=0.001").unwrap();
    assert!(
        abs_diff_eq!(slope, 0.5, epsilon = 0.05),
        "width ∝ T^{slope}"
    );
    // Far field at T = 0.01π: the wall sees the oscillation damped by ~2e^{−√(π/T)} ≈ 1e-4 of
    // the piston's (≈ 14 Δφ^M), i.e. < 0.01 Δφ^M; it is compressed by the mean strain A/2
    // (linear σ' = −ψ), σ'/A = −1/2 up to O(A) = 0.001 nonlinear corrections.
    assert!(figure.measurement("far_field_dphi_range_A=0.001").unwrap() < 0.01);
    for bound in ["max", "min"] {
        let s = figure
            .measurement(&format!("far_field_sigma_{bound}_A=0.001"))
            .unwrap();
        assert!(
            abs_diff_eq!(s + 0.5, 0.0, epsilon = 0.01),
            "σ'(1, t)/A {bound}: {s}"
        );
    }
    // Asymmetry: symmetric to O(strain) = O(0.003) at A = 0.001 (bound 0.01), clearly
    // loading-biased at A = 0.1 (measured 1.37 and 1.39 at T = 0.1π).
    for q in ["dphi", "qf"] {
        let small = figure
            .measurement(&format!("asymmetry_{q}_A=0.001_T=0.1pi"))
            .unwrap();
        let large = figure
            .measurement(&format!("asymmetry_{q}_A=0.1_T=0.1pi"))
            .unwrap();
        assert!(
            abs_diff_eq!(small, 1.0, epsilon = 0.01),
            "{q} asymmetry at A = 0.001: {small}"
        );
        assert!(large > 1.2, "{q} asymmetry at A = 0.1: {large}");
    }
}

#[test]
fn asymmetry_grows_with_amplitude_under_fast_loading() {
    let figure = build("localisation-a", Quality::Quick).unwrap();
    for q in ["dphi", "qf"] {
        let ratios: Vec<f64> = ["0.001", "0.002", "0.02", "0.2"]
            .iter()
            .map(|a| {
                figure
                    .measurement(&format!("asymmetry_{q}_A={a}_T=0.1pi"))
                    .unwrap()
            })
            .collect();
        assert!(
            ratios.windows(2).all(|w| w[1] > w[0]),
            "{q} asymmetry not increasing in A: {ratios:?}"
        );
        // Minima larger in magnitude than maxima at large A (measured ≈ 2 at A = 0.2).
        assert!(ratios[3] > 1.5, "{q} asymmetry at A = 0.2: {}", ratios[3]);
    }
    // Small deformations: the normalised extremes no longer depend on A. Between A = 0.001
    // and 0.002 they change by O(ΔA√(π/T)) ≈ 0.003; bound 0.01.
    assert!(figure.measurement("small_A_change_T=0.1pi").unwrap() < 0.01);
}
