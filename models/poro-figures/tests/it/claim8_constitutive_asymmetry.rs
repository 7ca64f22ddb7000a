//! Claim 8 of docs/figures.md on figure 17 (`mechanics-constitutive`, φ0 = 0.75, A = 0.09, T = 0.03π) at
//! Quality::Quick: the flux asymmetry |min q_f(a, t)| / max q_f(a, t) over the periodic cycle.
//!
//! The paper (appendix E): the asymmetry exists even with linear elasticity and constant
//! permeability (kinematic nonlinearity: the moving boundary and D = (1 − φ)/(1 − φ0)), is
//! strongly amplified by Kozeny–Carman permeability and very gently moderated by Hencky
//! elasticity. Ours (Quick; Full agrees to < 2e-3, docs/figures.md): linear/constant 1.614,
//! Hencky/constant 1.597, linear/Kozeny–Carman 1.830, Hencky/Kozeny–Carman 1.722.
//!
//! Tolerances: q_f(a, t) = −(1 − φ(a, t)) ȧ, so the ratio depends only on φ(a, t) at the two
//! flux extremes, which the Quick numerics (degree ≥ 24 on a piston layer of width √T ≈ 0.3,
//! rtol 1e-6) give to ~1e-5, and on the sampling of the extremes (101 samples a cycle, the
//! flux varies by ≈ (πΔ)²/2 ≈ 5e-4 relative between samples near a peak). We pin each ratio
//! to ±0.005 (10 sampling errors); the orderings asserted differ by ≥ 0.017, ≥ 3 tolerances.

use approx::abs_diff_eq;
use poro_figures::figures::mechanics_constitutive;
use poro_figures::Quality;

#[test]
fn flux_asymmetry_is_kinematic_amplified_by_kozeny_carman_moderated_by_hencky() {
    let fig = mechanics_constitutive::figure(Quality::Quick).unwrap();
    let q = |e: &str, k: &str| fig.measurement(&format!("qf_asymmetry_{e}_{k}")).unwrap();
    let lin_const = q("linear", "constant");
    let hencky_const = q("hencky", "constant");
    let lin_kc = q("linear", "kozeny-carman");
    let hencky_kc = q("hencky", "kozeny-carman");
    for (v, ours) in [
        (lin_const, 1.614),
        (hencky_const, 1.597),
        (lin_kc, 1.830),
        (hencky_kc, 1.722),
    ] {
        assert!(abs_diff_eq!(v, ours, epsilon = 0.005), "{v} vs {ours}");
    }
    // Exists without constitutive nonlinearity: well above the symmetric value 1.
    assert!(lin_const > 1.5);
    // Kozeny–Carman amplifies it, for either elasticity.
    assert!(lin_kc > lin_const + 0.1 && hencky_kc > hencky_const + 0.1);
    // Hencky moderates it, for either permeability.
    assert!(hencky_kc < lin_kc && hencky_const < lin_const);
}
