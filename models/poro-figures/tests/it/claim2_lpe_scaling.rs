//! Claim 2 of docs/figures.md (figure 3, `logar-lpe`): the RMS relative difference of φ(a, t) between the
//! full model and linear poroelasticity scales like A² at fixed T, is insensitive to T for
//! T ≳ 1, and grows like 1/T for faster loading. Measured on the figure at Quality::Quick
//! (A = 0.02, 0.05, 0.1; T = 0.01π … 10π; φ0 = 0.75).
//!
//! Tolerance ±0.2 on every exponent: linear poroelasticity is the first order of
//! an expansion in the piston strain ε ≈ A√(π/T) (≈ A for T ≳ 1), so its error is
//! ε²(1 + O(ε)) and a fitted exponent differs from its limit by O(ε). For T ≥ 0.1π and
//! A ≤ 0.05, ε ≤ 0.16, so the A-exponent between the two smallest amplitudes is 2 ± 0.2;
//! the T-exponents are fitted at A = 0.02 (ε ≤ 0.2 at T = 0.01π).

use approx::abs_diff_eq;
use poro_figures::figures::build;
use poro_figures::model::Quality;

#[test]
fn lpe_difference_scales_like_a_squared_flat_for_slow_and_one_over_t_for_fast_loading() {
    let figure = build("logar-lpe", Quality::Quick).unwrap();
    for t in ["0.1", "0.3", "1", "3", "10"] {
        let slope = figure
            .measurement(&format!("slope_A_small_T={t}pi"))
            .unwrap();
        assert!(
            abs_diff_eq!(slope, 2.0, epsilon = 0.2),
            "A-exponent at T = {t}π: {slope}"
        );
    }
    // T ≳ 1: insensitive to T (exponent 0; measured −0.04 at A = 0.02).
    let slow = figure.measurement("slope_T_slow_A=0.02").unwrap();
    assert!(slow.abs() < 0.2, "T-exponent for T ≥ π: {slow}");
    // Fast loading, T ≤ 0.05π: 1/T (measured −0.96 at A = 0.02).
    let fast = figure.measurement("slope_T_fast_A=0.02").unwrap();
    assert!(
        abs_diff_eq!(fast + 1.0, 0.0, epsilon = 0.2),
        "T-exponent for T ≤ 0.05π: {fast}"
    );
    // The paper's cases A = 0.1 at T = 0.01π have no solution (pores close at the piston).
    assert!(figure
        .measurement("no_solution_phi0=0.75_A=0.1_T=0.01pi")
        .is_ok());
}
