//! The adaptive Gauss–Kronrod quadrature against exact integrals.

use approx::{abs_diff_eq, assert_abs_diff_eq};
use poroelastic::analytic::fresnel::fresnel;
use poroelastic::analytic::quadrature::{integrate, integrate_from, QuadratureOptions};
use poroelastic::PoroError;

#[test]
fn kronrod_rule_is_exact_to_degree_22() {
    // One piece suffices: K15 integrates x^22 exactly, so the result is 1/23 to rounding.
    let opts = QuadratureOptions {
        abs_tol: 1.0,
        rel_tol: 1.0,
        initial_pieces: 1,
    };
    let v = integrate(|x| x.powi(22), 0.0, 1.0, opts).unwrap();
    assert_abs_diff_eq!(v, 1.0 / 23.0, epsilon = 1e-16);
}

#[test]
fn oscillatory_and_peaked_integrals_reach_the_tolerance() {
    // ∫₀ᶻ cos(πt²/2) dt = C(z): two independent methods agree to 1e-14 at z = 6 (18 cycles).
    let opts = QuadratureOptions {
        abs_tol: 1e-15,
        rel_tol: 1e-15,
        initial_pieces: 4,
    };
    let c = integrate(
        |t| (std::f64::consts::FRAC_PI_2 * t * t).cos(),
        0.0,
        6.0,
        opts,
    )
    .unwrap();
    assert!(abs_diff_eq!(c, fresnel(6.0).0, epsilon = 1e-14), "{c}");
    // ∫₀¹ e^{−x²/(4·1e-8)} dx = √(π·1e-8) (to e^{−2.5e7}): a 1e-4-wide peak at 0, which a
    // uniform start never samples (its nearest node is at 4e-3), so graded break points are
    // given, as the early-time solution does for its boundary layers.
    let f = |x: f64| (-x * x / 4e-8).exp();
    let exact = (std::f64::consts::PI * 1e-8).sqrt();
    let breaks = [0.0, 1e-5, 1e-4, 1e-3, 1.0];
    let v = integrate_from(f, &breaks, QuadratureOptions::default()).unwrap();
    assert_abs_diff_eq!(v, exact, epsilon = 1e-15);
    assert_eq!(
        integrate(f, 0.5, 0.5, QuadratureOptions::default()).unwrap(),
        0.0
    );
}

#[test]
fn divergent_integrals_are_typed_errors() {
    // ∫₀¹ dx/x diverges: bisection towards 0 exhausts the subinterval budget.
    let r = integrate(|x| 1.0 / x, 0.0, 1.0, QuadratureOptions::default());
    assert!(matches!(r, Err(PoroError::NotConverged { .. })), "{r:?}");
}
