//! The sampled product of the stability map.
//!
//! Axes (`docs/stability.md`): φ0 ∈ {0.1, 0.25, 0.5, 0.75, 0.9}; A ∈ {1e-4, 1e-3, 0.01, 0.05, 0.1, 0.2} ∪
//! {0.9 φ0 where that is below 0.5}, kept only where A < φ0 (A ≥ φ0 closes the pores at once and
//! is refused as input); T/π ∈ {1e-4, 1e-3, 0.01, 0.1, 1, 10, 100}; the 12 elasticity ×
//! permeability pairs; the discretisations (Chebyshev, finite volumes) × integrators (BDF,
//! Radau IIA, SDIRK), 6 methods.
//!
//! These are the **periodic cases** (the displacement sine from rest, to its periodic regime),
//! with the drainage (piston, wall, both) as a further axis; the **history cases** (the other
//! protocols, offsets, formulations) follow them in each map ([`super::protocols`]).
//!
//! **Full map**: every admissible (φ0, A) pair (31) crossed with every T (7), 217 periodic
//! cases; case `i` of that list gets law pair `i mod 12` and method `(i + ⌊i/12⌋) mod 6`, a
//! rotation (as in a Latin square) under which consecutive blocks of 72 cases meet every law
//! × method combination once, so each of the 12 × 6 combinations occurs 3 times and every law
//! pair meets every T and every φ0; drainage `⌊i/7⌋ mod 3` (one per (φ0, A) pair, so every
//! drainage meets every T, and every φ0 through its 5 to 7 amplitudes).
//!
//! **Quick map** (CI, `--quick`): 42 periodic cases. Case `i` takes T number `i mod 7`, the
//! (φ0, A) pair number `(5 i) mod 31` (5 is prime to 31, so the first 31 cases visit every pair
//! once), law pair `i mod 12`, discretisation `⌊i/2⌋ mod 2`, integrator `i mod 3` and drainage
//! `⌊i/7⌋ mod 3`. Every value of every axis occurs (checked by a unit test).

use crate::scenario::{Discretisation, Integrator};
use poroelastic::simulation::{Drainage, Formulation};
use poroelastic::{
    Control, ElasticityKind, ElasticitySpec, PermeabilityKind, PermeabilitySpec, WaveformKind,
};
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
/// Periodic cases of the quick map.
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
    /// Elasticity law with its parameters.
    pub elasticity: ElasticitySpec,
    /// Permeability law with its parameters.
    pub permeability: PermeabilitySpec,
    /// Discretisation.
    pub discretisation: Discretisation,
    /// Integrator.
    pub integrator: Integrator,
    /// What the piston prescribes (A and the offset are loads under stress control).
    pub control: Control,
    /// The waveform.
    pub waveform: WaveformKind,
    /// Which ends drain.
    pub drainage: Drainage,
    /// The static pre-load (0: none).
    pub offset: f64,
    /// The formulation (`None`: `poro run`'s default).
    pub formulation: Option<Formulation>,
    /// Whether the material is the two-layer stack of [`super::stack::layer_tables`] (`false`:
    /// homogeneous).
    pub layered: bool,
}

impl Case {
    /// T.
    pub fn period(&self) -> f64 {
        self.period_over_pi * PI
    }

    /// Whether the case is run to its periodic regime (the displacement sine from rest).
    pub fn is_periodic(&self) -> bool {
        self.control == Control::Displacement
            && self.waveform == WaveformKind::Sine
            && self.offset == 0.0
            && !self.layered
    }

    /// Whether Terzaghi's curve is the case's exact check: a small load step on a layer of
    /// linear elasticity and constant permeability, from rest.
    pub fn linear_limit(&self) -> bool {
        self.control == Control::Stress
            && self.waveform == WaveformKind::Step
            && self.offset == 0.0
            && self.elasticity == ElasticitySpec::new(ElasticityKind::Linear)
            && self.permeability == PermeabilitySpec::new(PermeabilityKind::Constant)
            && !self.layered
            && self.amplitude <= super::protocols::LINEAR_LOAD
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
pub(crate) fn law_pair(k: usize) -> (ElasticityKind, PermeabilityKind) {
    let k = k % (ELASTICITY.len() * PERMEABILITY.len());
    (
        ELASTICITY[k / PERMEABILITY.len()],
        PERMEABILITY[k % PERMEABILITY.len()],
    )
}

/// Method `k` of the 6 (discretisation-major).
pub(crate) fn method(k: usize) -> (Discretisation, Integrator) {
    let k = k % (DISCRETISATIONS.len() * INTEGRATORS.len());
    (
        DISCRETISATIONS[k / INTEGRATORS.len()],
        INTEGRATORS[k % INTEGRATORS.len()],
    )
}

/// Periodic case `id`.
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
        elasticity: ElasticitySpec::new(laws.0),
        permeability: PermeabilitySpec::new(laws.1),
        discretisation: numerics.0,
        integrator: numerics.1,
        control: Control::Displacement,
        waveform: WaveformKind::Sine,
        drainage: Drainage::ALL[(id / PERIODS_OVER_PI.len()) % Drainage::ALL.len()],
        offset: 0.0,
        formulation: None,
        layered: false,
    }
}

/// The periodic cases, then the history cases numbered after them.
fn with_history(mut cases: Vec<Case>, history: Vec<Case>) -> Vec<Case> {
    for mut c in history {
        c.id = cases.len();
        cases.push(c);
    }
    cases
}

/// The periodic cases of the full map (217).
fn full_periodic() -> Vec<Case> {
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

/// The periodic cases of the quick map (42).
fn quick_periodic() -> Vec<Case> {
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

/// `cases` followed by the covering cases that `covering` numbers from their count.
fn with_covering(mut cases: Vec<Case>, covering: impl Fn(usize) -> Vec<Case>) -> Vec<Case> {
    let more = covering(cases.len());
    cases.extend(more);
    cases
}

/// The full map: 217 periodic cases, 138 history cases (24 of them tables), then the 660
/// covering cases of [`super::covering`].
pub fn full() -> Vec<Case> {
    with_covering(
        with_history(full_periodic(), super::protocols::full()),
        super::covering::full,
    )
}

/// The quick map: 42 periodic cases, 20 history cases (2 of them tables), then 8 covering
/// cases.
pub fn quick() -> Vec<Case> {
    with_covering(
        with_history(quick_periodic(), super::protocols::quick()),
        super::covering::quick,
    )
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
                    .any(|c| c.elasticity.kind() == e && c.permeability.kind() == p),
                "{e} {p}"
            );
        }
        for d in DISCRETISATIONS {
            assert!(cases.iter().any(|c| c.discretisation == d), "{d}");
        }
        for m in INTEGRATORS {
            assert!(cases.iter().any(|c| c.integrator == m), "{m}");
        }
        for d in Drainage::ALL {
            for t in PERIODS_OVER_PI {
                assert!(
                    cases
                        .iter()
                        .any(|c| c.drainage == d && c.period_over_pi == t),
                    "{d} T = {t}π"
                );
            }
        }
        assert!(cases
            .iter()
            .all(|c| c.amplitude < c.phi0 && c.is_periodic()));
    }

    #[test]
    fn both_maps_cover_every_axis_value() {
        // 31 pairs: φ0 = 0.1 has 4 common amplitudes + 0.09; 0.25 and 0.5 have 6 + 0.9φ0;
        // 0.75 and 0.9 have 6 (0.9φ0 ≥ 0.5).
        assert_eq!(amplitude_pairs().len(), 5 + 7 + 7 + 6 + 6);
        let full = full_periodic();
        assert_eq!(full.len(), 31 * 7);
        covers(&full);
        for d in Drainage::ALL {
            for phi0 in PHI0 {
                assert!(full.iter().any(|c| c.drainage == d && c.phi0 == phi0));
            }
        }
        // Every law × method combination occurs 3 times in the full map.
        for k in 0..12 {
            for m in 0..6 {
                let (e, p) = law_pair(k);
                let (d, i) = method(m);
                let n = full
                    .iter()
                    .filter(|c| {
                        c.elasticity.kind() == e
                            && c.permeability.kind() == p
                            && c.discretisation == d
                            && c.integrator == i
                    })
                    .count();
                assert!(n >= 3, "{e} {p} {d} {i}: {n}");
            }
        }
        let quick = quick_periodic();
        assert!(quick.len() >= 40);
        covers(&quick);
        // The maps number their cases in order: the periodic cases, the history cases (none
        // periodic), then the covering cases.
        let maps = [
            (
                super::full(),
                full.len(),
                super::super::protocols::full().len(),
            ),
            (
                super::quick(),
                quick.len(),
                super::super::protocols::quick().len(),
            ),
        ];
        for (map, periodic, history) in maps {
            assert!(map.iter().enumerate().all(|(i, c)| c.id == i));
            assert!(map[..periodic].iter().all(Case::is_periodic));
            assert!(!map[periodic..periodic + history]
                .iter()
                .any(Case::is_periodic));
        }
    }
}
