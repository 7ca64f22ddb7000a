//! Property tests of the paper's constitutive laws (proptest; the first four elasticity and
//! three permeability kinds, `e in 0..4`, `p in 0..3`; the exponential Holmes–Mow laws, finite
//! only up to their J_max, are checked in `holmes_mow.rs` and `constitutive.rs`): on random φ0
//! and φ in (0, 1),
//!
//! - every value and derivative is finite on (0, 1), and values outside (0, 1) are refused;
//! - σ'(φ0) = 0, dσ'/dφ(φ0) = 1/(1 − φ0) (σ'_J(1) = 1 and dJ/dφ = J²/(1 − φ0)), k(φ0) = 1;
//! - σ' is increasing in φ (for Hencky only below φ_e = 1 − (1 − φ0)/e, where its stiffness
//!   (1 − ln J)/J² changes sign; beyond, the diffusivity is refused), k is increasing
//!   (non-decreasing for the constant law), and D = (1 − φ) k σ'_φ > 0 wherever σ'_φ > 0;
//! - the analytic first and second derivatives agree with central differences.
//!
//! Difference tolerance: with δ = min(φ, 1 − φ) the distance to the singularities of the laws
//! (powers of φ and of 1/(1 − φ)), the step is h = 1e-4 δ. The truncation error is
//! h²|f'''|/6 with |f'''| ≲ C|f|/δ³ for these rational/log laws (C ≲ 100 for the powers ≤ 3
//! involved), i.e. ≲ 2e-7 |f|/δ; the round-off is ε|f|/h ≈ 2.2e-12 |f|/δ. The check
//! |fd − f'| ≤ 1e-6 (|f'| + |f|/δ) therefore has a margin of 5 over the truncation bound, and
//! fails for any wrong coefficient (an O(1) relative change in f').

use poroelastic::constitutive::{
    Elasticity, ElasticityKind, ElasticityLaw, Permeability, PermeabilityKind, PermeabilityLaw,
};
use poroelastic::StandardConstitutive;
use proptest::prelude::*;

fn elasticity(k: usize, phi0: f64) -> ElasticityLaw {
    ElasticityLaw::new(ElasticityKind::ALL[k], phi0).unwrap()
}

fn permeability(k: usize, phi0: f64) -> PermeabilityLaw {
    PermeabilityLaw::new(PermeabilityKind::ALL[k], phi0).unwrap()
}

/// Largest φ at which σ' is increasing: 1 for every law but Hencky (J < e).
fn monotone_limit(k: usize, phi0: f64) -> f64 {
    if ElasticityKind::ALL[k] == ElasticityKind::Hencky {
        1.0 - (1.0 - phi0) / std::f64::consts::E
    } else {
        1.0
    }
}

fn close(fd: f64, exact: f64, scale: f64) -> bool {
    (fd - exact).abs() <= 1e-6 * (exact.abs() + scale)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn every_law_is_finite_on_the_open_interval(
        phi0 in 0.01f64..0.99, phi in 1e-12f64..(1.0 - 1e-12), e in 0usize..4, p in 0usize..3,
    ) {
        let s = elasticity(e, phi0).response(phi).unwrap();
        prop_assert!(s.value.is_finite() && s.first.is_finite() && s.second.is_finite());
        let k = permeability(p, phi0).response(phi).unwrap();
        prop_assert!(k.value.is_finite() && k.first.is_finite());
        prop_assert!(k.value > 0.0, "k({phi}) = {}", k.value);
    }

    #[test]
    fn porosities_outside_the_interval_are_refused(
        phi0 in 0.01f64..0.99, phi in prop_oneof![-10.0f64..=0.0, 1.0f64..10.0],
        e in 0usize..4, p in 0usize..3,
    ) {
        let message = elasticity(e, phi0).response(phi).unwrap_err().to_string();
        prop_assert!(message.contains("outside the domain (0, 1)"), "{message}");
        prop_assert!(permeability(p, phi0).response(phi).is_err());
        prop_assert!(elasticity(e, phi0).response(f64::NAN).is_err());
    }

    #[test]
    fn relaxed_state_normalisation(phi0 in 0.01f64..0.99, e in 0usize..4, p in 0usize..3) {
        let s = elasticity(e, phi0).response(phi0).unwrap();
        // Round-off of ln J / J and 1 − 1/J at J = 1 ± ε: a few ulps.
        prop_assert!(s.value.abs() < 1e-14, "σ'(φ0) = {}", s.value);
        let expected = 1.0 / (1.0 - phi0);
        prop_assert!((s.first - expected).abs() < 1e-12 * expected, "{} vs {expected}", s.first);
        let k = permeability(p, phi0).permeability(phi0).unwrap();
        prop_assert!((k - 1.0).abs() < 1e-13, "k(φ0) = {k}");
    }

    #[test]
    fn stress_and_permeability_increase_with_porosity(
        phi0 in 0.01f64..0.99, u in 0.0f64..1.0, v in 0.0f64..1.0, e in 0usize..4, p in 0usize..3,
    ) {
        let top = monotone_limit(e, phi0);
        let (lo, hi) = (u.min(v) * top, u.max(v) * top);
        prop_assume!(lo > 1e-9 && hi < 1.0 - 1e-9 && hi - lo > 1e-9);
        let law = elasticity(e, phi0);
        prop_assert!(law.stress(lo).unwrap() < law.stress(hi).unwrap());
        prop_assert!(law.stress_derivative(lo).unwrap() > 0.0);
        let k = permeability(p, phi0);
        if PermeabilityKind::ALL[p] == PermeabilityKind::Constant {
            prop_assert_eq!(k.permeability(lo).unwrap(), k.permeability(hi).unwrap());
        } else {
            prop_assert!(k.permeability(lo).unwrap() < k.permeability(hi).unwrap());
            prop_assert!(k.permeability_derivative(lo).unwrap() > 0.0);
        }
        let c = StandardConstitutive::from_names(
            ElasticityKind::ALL[e].name(), PermeabilityKind::ALL[p].name(), phi0).unwrap();
        prop_assert!(c.diffusivity(lo).unwrap() > 0.0);
    }

    #[test]
    fn derivatives_match_central_differences(
        phi0 in 0.01f64..0.99, phi in 1e-3f64..(1.0 - 1e-3), e in 0usize..4, p in 0usize..3,
    ) {
        let delta = phi.min(1.0 - phi);
        let h = 1e-4 * delta;
        let law = elasticity(e, phi0);
        let (m, c, pl) = (law.response(phi - h).unwrap(), law.response(phi).unwrap(),
            law.response(phi + h).unwrap());
        let fd1 = (pl.value - m.value) / (2.0 * h);
        prop_assert!(close(fd1, c.first, c.value.abs() / delta), "σ'_φ {fd1} vs {}", c.first);
        let fd2 = (pl.first - m.first) / (2.0 * h);
        prop_assert!(close(fd2, c.second, c.first.abs() / delta), "σ'_φφ {fd2} vs {}", c.second);
        let k = permeability(p, phi0);
        let (km, kc, kp) = (k.response(phi - h).unwrap(), k.response(phi).unwrap(),
            k.response(phi + h).unwrap());
        let fdk = (kp.value - km.value) / (2.0 * h);
        prop_assert!(close(fdk, kc.first, kc.value / delta), "k_φ {fdk} vs {}", kc.first);
        // D' of the pair, where D > 0 (Hencky refuses beyond φ_e).
        let pair = StandardConstitutive::from_names(
            ElasticityKind::ALL[e].name(), PermeabilityKind::ALL[p].name(), phi0).unwrap();
        if let (Ok(dm), Ok(dc), Ok(dp)) = (pair.diffusivity_with_derivative(phi - h),
            pair.diffusivity_with_derivative(phi), pair.diffusivity_with_derivative(phi + h)) {
            let fdd = (dp.value - dm.value) / (2.0 * h);
            prop_assert!(close(fdd, dc.first, dc.value / delta), "D' {fdd} vs {}", dc.first);
        }
    }
}
