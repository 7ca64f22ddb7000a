//! The sampled product of the stability map.
//!
//! Axes (`docs/stability.md`): φ0 ∈ {0.1, 0.25, 0.5, 0.75, 0.9}; A ∈ {1e-4, 1e-3, 0.01, 0.05, 0.1, 0.2} ∪
//! {0.9 φ0 where that is below 0.5}, kept only where A < φ0 (A ≥ φ0 closes the pores at once and
//! is refused as input); T/π ∈ {1e-4, 1e-3, 0.01, 0.1, 1, 10, 100}; the 12 elasticity ×
//! permeability pairs; the discretisations (Chebyshev, finite volumes) × integrators (BDF,
//! Radau IIA, SDIRK), 6 methods.
//!
//! **Full map**: every admissible (φ0, A) pair (31) crossed with every T (7), 217 physical
//! cases; case `i` of that list gets law pair `i mod 12` and method `(i + ⌊i/12⌋) mod 6`, a
//! rotation (as in a Latin square) under which consecutive blocks of 72 cases meet every law
//! × method combination once, so each of the 12 × 6 combinations occurs 3 times and every law
//! pair meets every T and every φ0.
//!
//! **Quick map** (CI, `--quick`): 42 cases. Case `i` takes T number `i mod 7`, the (φ0, A) pair
//! number `(5 i) mod 31` (5 is prime to 31, so the first 31 cases visit every pair once), law
//! pair `i mod 12`, discretisation `⌊i/2⌋ mod 2` and integrator `i mod 3`. Every value of every
//! axis occurs (checked by a unit test).

use crate::scenario::{Discretisation, Integrator};
use poroelastic::{ElasticityKind, PermeabilityKind};
use std::f64::consts::PI;

/// The paper's elasticity laws (the map of `docs/stability.md`; the Holmes–Mow laws, added
/// later, are not in it).
const ELASTICITY: [ElasticityKind; 4] = [
    ElasticityKind::Linear,
    ElasticityKind::Hencky,
    ElasticityKind::NeoHookean,
    ElasticityKind::LogNeoHookean,
];
/// The paper's permeability laws (as [`ELASTICITY`]).
const PERMEABILITY: [PermeabilityKind; 3] = [
    PermeabilityKind::KozenyCarman,
    PermeabilityKind::PowerLaw,
    PermeabilityKind::Constant,
];
const DISCRETISATIONS: [Discretisation; 2] = Discretisation::ALL;
const INTEGRATORS: [Integrator; 3] = Integrator::ALL;

/// Relaxed porosities.
pub const PHI0: [f64; 5] = [0.1, 0.25, 0.5, 0.75, 0.9];
/// Amplitudes common to every φ0 (where below φ0).
pub const AMPLITUDES: [f64; 6] = [1e-4, 1e-3, 0.01, 0.05, 0.1, 0.2];
/// Periods in units of π.
pub const PERIODS_OVER_PI: [f64; 7] = [1e-4, 1e-3, 0.01, 0.1, 1.0, 10.0, 100.0];
/// Cases of the quick map.
pub const QUICK_CASES: usize = 42;

/// One case of the map.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Index in its map.
    pub id: usize,
    /// Relaxed porosity φ0.
    pub phi0: f64,
    /// Peak compression A.
    pub amplitude: f64,
    /// T/π.
    pub period_over_pi: f64,
    /// Elasticity law.
    pub elasticity: ElasticityKind,
    /// Permeability law.
    pub permeability: PermeabilityKind,
    /// Discretisation.
    pub discretisation: Discretisation,
    /// Integrator.
    pub integrator: Integrator,
}

impl Case {
    /// T.
    pub fn period(&self) -> f64 {
        self.period_over_pi * PI
    }
}

/// The admissible (φ0, A) pairs, φ0 ascending then A ascending.
pub fn amplitude_pairs() -> Vec<(f64, f64)> {
    let mut pairs = Vec::new();
    for phi0 in PHI0 {
        let mut amps: Vec<f64> = AMPLITUDES.iter().copied().filter(|&a| a < phi0).collect();
        // 0.9 φ0, rounded to 12 digits so that it prints as written (0.09, not 0.09000000000000001).
        let extra = (0.9 * phi0 * 1e12).round() / 1e12;
        if extra < 0.5 {
            amps.push(extra);
        }
        amps.sort_by(f64::total_cmp);
        pairs.extend(amps.into_iter().map(|a| (phi0, a)));
    }
    pairs
}

/// Law pair `k` of the 12 (elasticity-major).
fn law_pair(k: usize) -> (ElasticityKind, PermeabilityKind) {
    let k = k % (ELASTICITY.len() * PERMEABILITY.len());
    (
        ELASTICITY[k / PERMEABILITY.len()],
        PERMEABILITY[k % PERMEABILITY.len()],
    )
}

/// Method `k` of the 6 (discretisation-major).
fn method(k: usize) -> (Discretisation, Integrator) {
    let k = k % (DISCRETISATIONS.len() * INTEGRATORS.len());
    (
        DISCRETISATIONS[k / INTEGRATORS.len()],
        INTEGRATORS[k % INTEGRATORS.len()],
    )
}

fn case(
    id: usize,
    (phi0, amplitude): (f64, f64),
    period_over_pi: f64,
    laws: (ElasticityKind, PermeabilityKind),
    numerics: (Discretisation, Integrator),
) -> Case {
    Case {
        id,
        phi0,
        amplitude,
        period_over_pi,
        elasticity: laws.0,
        permeability: laws.1,
        discretisation: numerics.0,
        integrator: numerics.1,
    }
}

/// The full map (217 cases).
pub fn full() -> Vec<Case> {
    let pairs = amplitude_pairs();
    let mut cases = Vec::new();
    for &pair in &pairs {
        for t in PERIODS_OVER_PI {
            let i = cases.len();
            cases.push(case(i, pair, t, law_pair(i), method(i + i / 12)));
        }
    }
    cases
}

/// The quick map (42 cases).
pub fn quick() -> Vec<Case> {
    let pairs = amplitude_pairs();
    (0..QUICK_CASES)
        .map(|i| {
            let numerics = (DISCRETISATIONS[(i / 2) % 2], INTEGRATORS[i % 3]);
            case(
                i,
                pairs[(5 * i) % pairs.len()],
                PERIODS_OVER_PI[i % 7],
                law_pair(i),
                numerics,
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn covers(cases: &[Case]) {
        for phi0 in PHI0 {
            assert!(cases.iter().any(|c| c.phi0 == phi0), "φ0 = {phi0}");
        }
        for (phi0, a) in amplitude_pairs() {
            assert!(
                cases.iter().any(|c| c.phi0 == phi0 && c.amplitude == a),
                "{phi0}, {a}"
            );
        }
        for t in PERIODS_OVER_PI {
            assert!(cases.iter().any(|c| c.period_over_pi == t), "T = {t}π");
        }
        for k in 0..12 {
            let (e, p) = law_pair(k);
            assert!(
                cases
                    .iter()
                    .any(|c| c.elasticity == e && c.permeability == p),
                "{e} {p}"
            );
        }
        for d in DISCRETISATIONS {
            assert!(cases.iter().any(|c| c.discretisation == d), "{d}");
        }
        for m in INTEGRATORS {
            assert!(cases.iter().any(|c| c.integrator == m), "{m}");
        }
        assert!(cases.iter().all(|c| c.amplitude < c.phi0));
    }

    #[test]
    fn both_maps_cover_every_axis_value() {
        // 31 pairs: φ0 = 0.1 has 4 common amplitudes + 0.09; 0.25 and 0.5 have 6 + 0.9φ0;
        // 0.75 and 0.9 have 6 (0.9φ0 ≥ 0.5).
        assert_eq!(amplitude_pairs().len(), 5 + 7 + 7 + 6 + 6);
        let full = full();
        assert_eq!(full.len(), 31 * 7);
        covers(&full);
        // Every law × method combination occurs 3 times in the full map.
        for k in 0..12 {
            for m in 0..6 {
                let (e, p) = law_pair(k);
                let (d, i) = method(m);
                let n = full
                    .iter()
                    .filter(|c| {
                        c.elasticity == e
                            && c.permeability == p
                            && c.discretisation == d
                            && c.integrator == i
                    })
                    .count();
                assert!(n >= 3, "{e} {p} {d} {i}: {n}");
            }
        }
        let quick = quick();
        assert!(quick.len() >= 40);
        covers(&quick);
    }
}
