//! Claim 3 of docs/figures.md (figure 4, `logar-qs`): the RMS relative difference of φ(a, t) between the
//! full model and the quasi-static solution scales like 1/T for T ≳ 1, like 1/√T for shorter
//! periods, and like A. Measured on the figure at Quality::Quick (A = 0.02, 0.05, 0.1;
//! T = 0.01π … 10π; φ0 = 0.75).
//!
//! Tolerance ±0.2 on every exponent. Slow loading: the departure from the
//! quasi-static state is the first term of an expansion in 1/T, the next is smaller by
//! O(1/T) ≤ 0.1 over T ≥ π. Fast loading: the departure is the piston layer of width √(T/π)
//! holding strain ε ≈ A√(π/T), and the finite depth and the nonlinearity change the exponent
//! by O(ε) ≤ 0.2 at A = 0.02. The A-exponent between the two smallest amplitudes deviates from
//! 1 by O(ε) as well.

use approx::abs_diff_eq;
use poro_figures::figures::build;
use poro_figures::model::Quality;

#[test]
fn qs_difference_scales_like_one_over_t_then_one_over_root_t_and_like_a() {
    let figure = build("logar-qs", Quality::Quick).unwrap();
    let slow = figure.measurement("slope_T_slow_A=0.02").unwrap();
    assert!(
        abs_diff_eq!(slow + 1.0, 0.0, epsilon = 0.2),
        "T-exponent for T ≥ π: {slow}"
    );
    let fast = figure.measurement("slope_T_fast_A=0.02").unwrap();
    assert!(
        abs_diff_eq!(fast + 0.5, 0.0, epsilon = 0.2),
        "T-exponent for T ≤ 0.05π: {fast}"
    );
    for t in ["0.01", "0.03", "0.1", "0.3", "1", "3", "10"] {
        let slope = figure
            .measurement(&format!("slope_A_small_T={t}pi"))
            .unwrap();
        assert!(
            abs_diff_eq!(slope, 1.0, epsilon = 0.2),
            "A-exponent at T = {t}π: {slope}"
        );
    }
}
