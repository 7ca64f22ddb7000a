//! Claim 1 of docs/figures.md on figure 2 (`example`, φ0 = 0.75, A = 0.2, T = 0.3π) at Quality::Quick.
//!
//! The paper (§4 ¶3) says: the piston stress leads the piston motion by about 0.15T and the
//! wall stress lags it by a similar amount; the material at the piston is compressed during
//! most of loading and in mild tension during much of unloading; the σ'(a)–a loop encloses a
//! large area. Our measured values (Full and Quick agree to < 1e-5; see docs/figures.md):
//! lead 0.1285T, lag 0.1429T, 90 % of loading compressive, 63 % of unloading tensile, loop
//! area 1.93 A² (55 % of its bounding box).
//!
//! Tolerances: the lead and lag are the extreme times of 101 samples refined by a parabola,
//! whose error is O(Δ³) with Δ = 0.01 (≪ 1e-4); the Quick numerics (degree 24, rtol 1e-6,
//! periodic to 1e-5·T) change them by < 1e-5. We pin ours to ±0.005T, which still separates
//! them from the paper's "about 0.15T" by 4 tolerances: the paper's number is a reading of its
//! figure ("about"), and docs/figures.md explains the difference. The fractions count samples
//! of each half (49 interior samples), so they are pinned to ±1 sample (±0.021).

use approx::{abs_diff_eq, assert_abs_diff_eq};
use poro_figures::figures::example;
use poro_figures::Quality;

#[test]
fn stress_leads_at_the_piston_and_lags_at_the_wall_with_a_large_loop() {
    let fig = example::figure(Quality::Quick).unwrap();
    let lead = fig.measurement("piston_stress_lead").unwrap();
    let lag = fig.measurement("wall_stress_lag").unwrap();
    assert!(abs_diff_eq!(lead, 0.1285, epsilon = 0.005), "lead {lead}");
    assert!(abs_diff_eq!(lag, 0.1429, epsilon = 0.005), "lag {lag}");
    // "a similar amount": within 0.02T of each other, both of the paper's order 0.15T.
    assert_abs_diff_eq!(lead, lag, epsilon = 0.02);
    assert!((0.1..0.2).contains(&lead) && (0.1..0.2).contains(&lag));

    let compression = fig.measurement("loading_compression_fraction").unwrap();
    let tension = fig.measurement("unloading_tension_fraction").unwrap();
    assert!(
        abs_diff_eq!(compression, 0.898, epsilon = 0.021),
        "{compression}"
    );
    assert!(abs_diff_eq!(tension, 0.63, epsilon = 0.021), "{tension}");
    // "most of loading", "much of unloading".
    assert!(compression > 0.5 && tension > 0.5);

    // A large loop: the piston work per cycle (loop area) is 1.93 A²; the loop fills about half
    // of its bounding box (0 would be a non-hysteretic single curve). The work equals the
    // Darcy dissipation in the periodic regime (checked in the poroelastic crate); here ±1 %.
    let area = fig.measurement("loop_area").unwrap();
    assert!(abs_diff_eq!(area, 1.928, epsilon = 0.02), "{area}");
    assert!(fig.measurement("loop_fill").unwrap() > 0.4);
    // The minimum of Δφ(a, t) and v_f(a, t) exceed their maxima in magnitude (§4 ¶5).
    assert!(fig.measurement("dphi_piston_asymmetry").unwrap() > 1.2);
    assert!(fig.measurement("vf_piston_asymmetry").unwrap() > 1.2);
}
