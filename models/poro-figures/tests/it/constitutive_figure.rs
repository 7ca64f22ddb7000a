//! Figure 12 (`constitutive`): every plotted law is normalised at φ0 (σ'(φ0) = 0, k(φ0) = 1,
//! D(φ0) = 1 for all eight pairs; docs/theory.md), stress and permeability increase
//! with φ (σ'_φ > 0 and k_φ > 0 for every law in compression), and D is positive and vanishes as
//! φ → 0 (appendix A: "vanishing smoothly"). D itself need not be monotone: Hencky with the
//! power law has D(0.5) = 1.003 > D(φ0), its stiffening outweighing the permeability loss.

use approx::abs_diff_eq;
use poro_figures::figures::build;
use poro_figures::Quality;

#[test]
fn laws_are_normalised_and_monotone() {
    let figure = build("constitutive", Quality::Quick).unwrap();
    assert_eq!(figure.panels.len(), 3);
    let expected_at_phi0 = [0.0, 1.0, 1.0];
    let counts = [4, 2, 8];
    for ((panel, at_phi0), count) in figure.panels.iter().zip(expected_at_phi0).zip(counts) {
        assert_eq!(panel.series.len(), count, "{}", panel.title);
        for s in &panel.series {
            let label = s.label.as_deref().unwrap_or("");
            let &(phi, y) = s.points.last().unwrap();
            assert!(
                abs_diff_eq!(phi, 0.75, epsilon = 1e-15),
                "{label}: last φ = {phi}"
            );
            // The laws are evaluated in closed form: the normalisation holds to round-off.
            assert!(
                abs_diff_eq!(y, at_phi0, epsilon = 1e-12),
                "{}: {label}({phi}) = {y}",
                panel.title
            );
            if panel.title.contains("diffusivity") {
                continue;
            }
            for w in s.points.windows(2) {
                assert!(
                    w[1].1 > w[0].1,
                    "{}: {label} not increasing at φ = {}",
                    panel.title,
                    w[0].0
                );
            }
        }
    }
    // D(0.005) ≤ (1 − φ) k σ'_φ with k ≤ 27 (φ/φ0)³ · … : below 1e-3 for every pair.
    for s in &figure.panels[2].series {
        let first = s.points[0].1;
        assert!(
            first > 0.0 && first < 1e-3,
            "{:?}: D(0.005) = {first}",
            s.label
        );
    }
}
