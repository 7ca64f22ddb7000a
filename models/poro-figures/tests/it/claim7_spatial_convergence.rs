//! Claim 7 of docs/figures.md (appendix D, figure 15): with N = 300 Chebyshev points the RMS relative
//! difference of φ(a, t) to the N = 1000 solution is at the level of the 1e-8 time tolerance.
//!
//! Case: the right panel's hardest, φ0 = 0.75, A = 0.2, T = 0.1π (largest amplitude, so the
//! steepest piston layer), two cycles from rest for every N (the same trajectory, so the distance
//! to the periodic state cancels; `convergence_nx` module docs), rtol 1e-8. Two cycles of the
//! dense N = 1000 system cost ~13 s in release, the rest is cheap.
//!
//! What is asserted: N = 300 and N = 64 are both within rtol = 1e-8 of N = 1000 (Chebyshev
//! converges spectrally, so from N ≈ 64 on the spatial error is far below the time-integration
//! error, which is what the difference then measures); N = 16, which cannot resolve the piston
//! layer, is not (its difference is orders of magnitude above the tolerance), so the comparison
//! does detect spatial error.

use poro_figures::figures::convergence_nx::{curve, Plan};
use std::f64::consts::PI;

#[test]
fn n300_matches_n1000_at_the_time_tolerance() {
    let plan = Plan {
        reference: 1000,
        degrees: vec![16, 64, 300],
        max_cycles: 2,
    };
    let c = curve(0.2, 0.1 * PI, &plan).unwrap();
    assert_eq!(c.cycles, 2);
    assert!(c.failed.is_empty(), "failed: {:?}", c.failed);
    let at = |n: f64| c.points.iter().find(|p| p.0 == n).unwrap().1;
    let rtol = 1e-8;
    assert!(at(300.0) < rtol, "N = 300: {:e}", at(300.0));
    assert!(at(64.0) < rtol, "N = 64: {:e}", at(64.0));
    assert!(at(16.0) > 100.0 * rtol, "N = 16: {:e}", at(16.0));
}
