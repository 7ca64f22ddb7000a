//! The covering part of the stability map: cases over every axis at once, chosen so that every
//! admissible pair of axis values occurs (a strength-2 covering array), and as evenly as a
//! greedy choice makes it.
//!
//! Axes and their values ([`AXES`]): φ0 (5 values, [`PHI0`]); the amplitude (A, or the load S
//! under stress control: the 6 of [`AMPLITUDES`] and 0.9 φ0, kept where below φ0 and, for
//! 0.9 φ0, below 0.5, as in [`super::design::amplitude_pairs`]); the offset (none, or ½ min(A, φ0 − A),
//! [`offset_of`]); T/π (7 values, [`PERIODS_OVER_PI`]); the elasticity law (7:
//! [`ELASTICITY_SPECS`], the paper's four, neo-Hookean with Λ/G = 2, and Holmes–Mow with its
//! default and a stiffer β); the permeability law (6: [`PERMEABILITY_SPECS`], the paper's
//! three, a power law with n = 5 and Holmes–Mow with its default and other exponents); the
//! protocol (7: displacement sine, ramp-hold and table; stress sine, step, ramp-hold and table);
//! the drainage (3); the material (homogeneous, or the two-layer stack of [`super::stack`]);
//! the discretisation (2); the integrator (3); the formulation (Eulerian, Lagrangian).
//!
//! **Admissible** ([`statically_admissible`], then [`admitted`]): A < φ0; a layered material is
//! run on Lagrangian finite volumes (the only form it is built for), and not under displacement
//! control drained at both ends (which needs a stack symmetric under X → 1 − X, as the map's is
//! not: `Layered::mirror_symmetric`); and `poro run` accepts the
//! case (its scenario resolves and its protocol is built against its laws: a load a law cannot
//! carry is refused, as a step of the displacement is, which the protocol axis does not offer).
//! A table's admissibility is that of the ramp-hold it samples ([`super::protocols`]).
//!
//! **Construction** (in the manner of the AETG greedy method: Cohen, Dalal, Fredman & Patton,
//! *The AETG system*, IEEE TSE 23(7), 1997): for each new case, the least-covered admissible
//! pair of values is fixed, the other axes are filled in a random order, each with the value
//! whose pairs with the values already chosen have occurred least (weight 1/(1 + count)²,
//! random tie-breaks), among [`CANDIDATES`] such candidates the admitted one of largest total
//! weight is kept. A pair that no candidate with it admits after [`PAIR_ATTEMPTS`] random fills
//! is set aside as infeasible (the unit test lists how many). The random numbers are
//! SplitMix64 (Steele, Lea & Flood, *Fast splittable pseudorandom number generators*,
//! OOPSLA 2014) from a fixed seed, so the design is the same on every machine.

use super::design::{Case, AMPLITUDES, PERIODS_OVER_PI, PHI0};
use super::protocols::offset_of;
use crate::scenario::{Discretisation, Integrator};
use poroelastic::simulation::{Drainage, Formulation};
use poroelastic::{Control, ElasticitySpec, PermeabilitySpec, WaveformKind};

/// The elasticity laws of the covering cases (written forms).
pub const ELASTICITY_SPECS: [&str; 7] = [
    "linear",
    "hencky",
    "neo-hookean",
    "neo-hookean:lambda_over_g=2",
    "log-neo-hookean",
    "holmes-mow",
    "holmes-mow:beta=2",
];
/// The permeability laws of the covering cases (written forms).
pub const PERMEABILITY_SPECS: [&str; 6] = [
    "kozeny-carman",
    "power-law",
    "power-law:n=5",
    "constant",
    "holmes-mow",
    "holmes-mow:kappa=2,m=2",
];
/// The (control, waveform) pairs of the covering cases.
pub const PROTOCOLS: [(Control, WaveformKind); 7] = [
    (Control::Displacement, WaveformKind::Sine),
    (Control::Displacement, WaveformKind::RampHold),
    (Control::Displacement, WaveformKind::Table),
    (Control::Stress, WaveformKind::Sine),
    (Control::Stress, WaveformKind::Step),
    (Control::Stress, WaveformKind::RampHold),
    (Control::Stress, WaveformKind::Table),
];
const FORMULATIONS: [Formulation; 2] = [Formulation::Eulerian, Formulation::Lagrangian];

/// Axis number of φ0 (positions in [`AXES`]).
pub const PHI: usize = 0;
/// Axis number: the amplitude level.
pub const AMPLITUDE: usize = 1;
/// Axis number: the offset (0: none).
pub const OFFSET: usize = 2;
/// Axis number: T/π.
pub const PERIOD: usize = 3;
/// Axis number: the elasticity law.
pub const ELASTICITY: usize = 4;
/// Axis number: the permeability law.
pub const PERMEABILITY: usize = 5;
/// Axis number: the (control, waveform) pair.
pub const PROTOCOL: usize = 6;
/// Axis number: the drainage.
pub const DRAINAGE: usize = 7;
/// Axis number: the material (0: homogeneous, 1: layered).
pub const LAYERED: usize = 8;
/// Axis number: the discretisation.
pub const DISCRETISATION: usize = 9;
/// Axis number: the integrator.
pub const INTEGRATOR: usize = 10;
/// Axis number: the formulation.
pub const FORMULATION: usize = 11;
/// The number of values of each axis (in the order of the module documentation).
pub const AXES: [usize; 12] = [
    PHI0.len(),
    AMPLITUDES.len() + 1,
    2,
    PERIODS_OVER_PI.len(),
    ELASTICITY_SPECS.len(),
    PERMEABILITY_SPECS.len(),
    PROTOCOLS.len(),
    3,
    2,
    2,
    3,
    2,
];
/// The axes' names (for the coverage report).
pub const AXIS_NAMES: [&str; 12] = [
    "phi0",
    "amplitude",
    "offset",
    "period",
    "elasticity",
    "permeability",
    "protocol",
    "drainage",
    "material",
    "discretisation",
    "integrator",
    "formulation",
];
/// Covering cases of the full map.
pub const FULL_CASES: usize = 660;
/// Covering cases of the quick map: enough for every value of every axis.
pub const QUICK_CASES: usize = 8;
/// Candidates per case.
pub const CANDIDATES: usize = 12;
/// Random fills tried for a pair before it is set aside as infeasible.
pub const PAIR_ATTEMPTS: usize = 60;
const SEED: u64 = 0x5eed_2026_0001;

/// One choice of a value on every axis (`None`: not chosen yet).
type Choice = [Option<usize>; 12];
/// A pair of axis values: (axis a, its value, axis b, its value), a < b.
type Pair = (usize, usize, usize, usize);

/// SplitMix64 (module documentation).
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, n).
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The amplitude of level `level` at φ0 (`None` where inadmissible).
fn amplitude(phi0: f64, level: usize) -> Option<f64> {
    let a = match AMPLITUDES.get(level) {
        Some(&a) => a,
        // 0.9 φ0, rounded to 12 digits so that it prints as written.
        None => {
            let a = (0.9 * phi0 * 1e12).round() / 1e12;
            if a >= 0.5 {
                return None;
            }
            a
        }
    };
    (a < phi0).then_some(a)
}

/// Whether the values chosen so far satisfy the constraints between them (module
/// documentation), before `poro run` is asked.
pub fn statically_admissible(choice: &Choice) -> bool {
    if let (Some(p), Some(l)) = (choice[PHI], choice[AMPLITUDE]) {
        if amplitude(PHI0[p], l).is_none() {
            return false;
        }
    }
    if choice[LAYERED] == Some(1) {
        let fv = Discretisation::ALL
            .iter()
            .position(|&d| d == Discretisation::FiniteVolume);
        let lagrangian = FORMULATIONS
            .iter()
            .position(|&f| f == Formulation::Lagrangian);
        if choice[DISCRETISATION].is_some_and(|d| Some(d) != fv)
            || choice[FORMULATION].is_some_and(|f| Some(f) != lagrangian)
        {
            return false;
        }
        // Displacement control drained at both ends needs a stack symmetric under
        // X → 1 − X (`Layered::mirror_symmetric`), which the map's stack is not.
        let both = Drainage::ALL.iter().position(|&d| d == Drainage::Both);
        let displacement = choice[PROTOCOL].map(|p| PROTOCOLS[p].0 == Control::Displacement);
        if choice[DRAINAGE] == both && displacement == Some(true) {
            return false;
        }
    }
    true
}

/// The case of a complete `choice` with id `id` (`None` where a value is inadmissible).
fn case_of(id: usize, choice: &[usize; 12]) -> Option<Case> {
    let phi0 = PHI0[choice[PHI]];
    let amplitude = amplitude(phi0, choice[AMPLITUDE])?;
    let (control, waveform) = PROTOCOLS[choice[PROTOCOL]];
    Some(Case {
        id,
        phi0,
        amplitude,
        period_over_pi: PERIODS_OVER_PI[choice[PERIOD]],
        elasticity: ElasticitySpec::parse(ELASTICITY_SPECS[choice[ELASTICITY]]).ok()?,
        permeability: PermeabilitySpec::parse(PERMEABILITY_SPECS[choice[PERMEABILITY]]).ok()?,
        discretisation: Discretisation::ALL[choice[DISCRETISATION]],
        integrator: Integrator::ALL[choice[INTEGRATOR]],
        control,
        waveform,
        drainage: Drainage::ALL[choice[DRAINAGE]],
        offset: if choice[OFFSET] == 1 {
            offset_of(phi0, amplitude)
        } else {
            0.0
        },
        formulation: Some(FORMULATIONS[choice[FORMULATION]]),
        layered: choice[LAYERED] == 1,
    })
}

/// Whether `poro run` accepts `case`: its scenario resolves and its protocol is built against
/// its laws (a table as the ramp-hold it samples, whose file the map writes later).
pub fn admitted(case: &Case) -> bool {
    if case.is_periodic() {
        return super::case::scenario(case)
            .ok()
            .is_some_and(|s| crate::plan::Plan::new(&s).is_ok());
    }
    let mut ramp = case.clone();
    if ramp.waveform == WaveformKind::Table {
        ramp.waveform = WaveformKind::RampHold;
    }
    let Ok(scenario) = super::history::scenario(&ramp, std::path::Path::new(""), None, None) else {
        return false;
    };
    if case.layered {
        crate::layered::material(&scenario)
            .and_then(|layers| crate::layered::protocol(&scenario, &layers))
            .is_ok()
    } else {
        poroelastic::StandardConstitutive::from_specs(
            &scenario.laws.elasticity,
            &scenario.laws.permeability,
            scenario.phi0,
        )
        .map_err(crate::error::CliError::Model)
        .and_then(|constitutive| crate::protocol_run::protocol(&scenario, &constitutive))
        .is_ok()
    }
}

/// The value of `axis` that `case` takes (`None`: none of the axis's values, as a
/// periodic case of the structured part, whose formulation is `poro run`'s default).
pub fn value(case: &Case, axis: usize) -> Option<usize> {
    match axis {
        PHI => PHI0.iter().position(|&p| p == case.phi0),
        AMPLITUDE => {
            (0..AXES[AMPLITUDE]).position(|l| amplitude(case.phi0, l) == Some(case.amplitude))
        }
        OFFSET => Some(usize::from(case.offset > 0.0)),
        PERIOD => PERIODS_OVER_PI
            .iter()
            .position(|&t| t == case.period_over_pi),
        ELASTICITY => ELASTICITY_SPECS
            .iter()
            .position(|s| ElasticitySpec::parse(s).ok() == Some(case.elasticity)),
        PERMEABILITY => PERMEABILITY_SPECS
            .iter()
            .position(|s| PermeabilitySpec::parse(s).ok() == Some(case.permeability)),
        PROTOCOL => PROTOCOLS
            .iter()
            .position(|&p| p == (case.control, case.waveform)),
        DRAINAGE => Drainage::ALL.iter().position(|&d| d == case.drainage),
        LAYERED => Some(usize::from(case.layered)),
        DISCRETISATION => Discretisation::ALL
            .iter()
            .position(|&d| d == case.discretisation),
        INTEGRATOR => Integrator::ALL.iter().position(|&i| i == case.integrator),
        _ => FORMULATIONS
            .iter()
            .position(|&f| Some(f) == case.formulation),
    }
}

/// The pairs of axis values, numbered: pair (a, va, b, vb) with a < b.
struct Pairs {
    /// Offset of the block of axes (a, b) in the flat numbering.
    offsets: [[usize; 12]; 12],
    count: usize,
}

impl Pairs {
    fn new() -> Self {
        let mut offsets = [[0; 12]; 12];
        let mut count = 0;
        for a in 0..12 {
            for b in a + 1..12 {
                offsets[a][b] = count;
                count += AXES[a] * AXES[b];
            }
        }
        Self { offsets, count }
    }

    fn index(&self, a: usize, va: usize, b: usize, vb: usize) -> usize {
        let (a, va, b, vb) = if a < b {
            (a, va, b, vb)
        } else {
            (b, vb, a, va)
        };
        self.offsets[a][b] + va * AXES[b] + vb
    }

    /// The pair of number `k`.
    fn pair(&self, k: usize) -> Pair {
        for a in 0..12 {
            for b in a + 1..12 {
                let start = self.offsets[a][b];
                if k < start + AXES[a] * AXES[b] {
                    let r = k - start;
                    return (a, r / AXES[b], b, r % AXES[b]);
                }
            }
        }
        unreachable!("pair number {k} beyond {}", self.count)
    }
}

/// The weight of a pair that has occurred `count` times.
fn weight(count: u32) -> f64 {
    1.0 / ((1.0 + count as f64) * (1.0 + count as f64))
}

/// A random completion of `fixed` (module documentation), or `None` when some axis has no
/// statically admissible value left.
fn fill(fixed: Choice, pairs: &Pairs, counts: &[u32], rng: &mut SplitMix64) -> Option<[usize; 12]> {
    let mut choice = fixed;
    let mut order: Vec<usize> = (0..12).filter(|&a| choice[a].is_none()).collect();
    for i in (1..order.len()).rev() {
        order.swap(i, rng.below(i + 1));
    }
    for axis in order {
        let mut best: Option<(f64, usize)> = None;
        for v in 0..AXES[axis] {
            let mut trial = choice;
            trial[axis] = Some(v);
            if !statically_admissible(&trial) {
                continue;
            }
            let score: f64 = (0..12)
                .filter_map(|b| choice[b].map(|vb| weight(counts[pairs.index(axis, v, b, vb)])))
                .sum::<f64>()
                + 1e-6 * rng.unit();
            if best.is_none_or(|(s, _)| score > s) {
                best = Some((score, v));
            }
        }
        choice[axis] = Some(best?.1);
    }
    let mut full = [0; 12];
    for (f, c) in full.iter_mut().zip(choice) {
        *f = c?;
    }
    Some(full)
}

/// The pairs of a complete choice.
fn pairs_of(choice: &[usize; 12], pairs: &Pairs) -> Vec<usize> {
    let mut out = Vec::with_capacity(66);
    for a in 0..12 {
        for b in a + 1..12 {
            out.push(pairs.index(a, choice[a], b, choice[b]));
        }
    }
    out
}

/// The statically admissible pairs (each with the other axes unset).
fn feasible_pairs(pairs: &Pairs) -> Vec<bool> {
    (0..pairs.count)
        .map(|k| {
            let (a, va, b, vb) = pairs.pair(k);
            let mut c: Choice = [None; 12];
            c[a] = Some(va);
            c[b] = Some(vb);
            statically_admissible(&c)
        })
        .collect()
}

/// `n` covering cases numbered from `first_id`, with `admit` deciding what `poro run` accepts
/// (and `restrict` further, for the quick map); returns them and the pairs set aside as
/// infeasible.
fn generate(n: usize, first_id: usize, restrict: impl Fn(&Case) -> bool) -> (Vec<Case>, Vec<Pair>) {
    let pairs = Pairs::new();
    let mut counts = vec![0u32; pairs.count];
    let mut open = feasible_pairs(&pairs);
    let mut rng = SplitMix64(SEED);
    let mut cases = Vec::with_capacity(n);
    let mut set_aside = Vec::new();
    let accept =
        |choice: &[usize; 12], id| case_of(id, choice).filter(|c| restrict(c) && admitted(c));
    while cases.len() < n {
        // The least-covered open pair (ties broken at random).
        let mut target: Option<(u32, u64, usize)> = None;
        for k in (0..pairs.count).filter(|&k| open[k]) {
            let key = (counts[k], rng.next());
            if target.is_none_or(|(c, r, _)| key < (c, r)) {
                target = Some((key.0, key.1, k));
            }
        }
        let Some((_, _, k)) = target else { break };
        let (a, va, b, vb) = pairs.pair(k);
        let mut fixed: Choice = [None; 12];
        fixed[a] = Some(va);
        fixed[b] = Some(vb);
        let id = first_id + cases.len();
        let mut best: Option<(f64, [usize; 12], Case)> = None;
        let mut tries = 0;
        while tries < PAIR_ATTEMPTS && (best.is_none() || tries < CANDIDATES) {
            tries += 1;
            let Some(choice) = fill(fixed, &pairs, &counts, &mut rng) else {
                break;
            };
            let Some(case) = accept(&choice, id) else {
                continue;
            };
            let score: f64 = pairs_of(&choice, &pairs)
                .iter()
                .map(|&p| weight(counts[p]))
                .sum();
            if best.as_ref().is_none_or(|(s, _, _)| score > *s) {
                best = Some((score, choice, case));
            }
        }
        match best {
            Some((_, choice, case)) => {
                for p in pairs_of(&choice, &pairs) {
                    counts[p] += 1;
                }
                cases.push(case);
            }
            None => {
                open[k] = false;
                set_aside.push((a, va, b, vb));
            }
        }
    }
    (cases, set_aside)
}

/// The covering cases of the full map, numbered from `first_id`.
pub fn full(first_id: usize) -> Vec<Case> {
    generate(FULL_CASES, first_id, |_| true).0
}

/// The covering cases of the quick map, numbered from `first_id`: T ≥ 0.01π for a history run
/// (as the quick history cases, `super::protocols`), so that CI stays within its minute.
pub fn quick(first_id: usize) -> Vec<Case> {
    generate(QUICK_CASES, first_id, |c| {
        c.is_periodic() || c.period_over_pi >= PERIODS_OVER_PI[2]
    })
    .0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_covering_cases_meet_every_admissible_pair() {
        let (cases, set_aside) = generate(FULL_CASES, 0, |_| true);
        assert_eq!(cases.len(), FULL_CASES);
        let pairs = Pairs::new();
        let feasible = feasible_pairs(&pairs);
        let mut counts = vec![0usize; pairs.count];
        for c in &cases {
            assert!(admitted(c), "{c:?}");
            let choice: [usize; 12] = std::array::from_fn(|a| value(c, a).unwrap());
            for p in pairs_of(&choice, &pairs) {
                counts[p] += 1;
            }
        }
        let uncovered: Vec<_> = (0..pairs.count)
            .filter(|&k| feasible[k] && counts[k] == 0)
            .map(|k| pairs.pair(k))
            .collect();
        // Every statically admissible pair occurs unless `poro run` refuses every case with it.
        assert_eq!(uncovered, set_aside, "uncovered pairs");
        for &(a, va, b, vb) in &set_aside {
            eprintln!("set aside: {} {va} × {} {vb}", AXIS_NAMES[a], AXIS_NAMES[b]);
        }
        // The pairs set aside are those of a load no law carries at the largest amplitudes;
        // every other pair occurs at least twice.
        assert!(set_aside.len() <= 10, "{} set aside", set_aside.len());
        let least = (0..pairs.count)
            .filter(|&k| feasible[k] && counts[k] > 0)
            .map(|k| counts[k])
            .min();
        assert!(
            least >= Some(2),
            "least-covered pair occurs {least:?} times"
        );
    }

    #[test]
    fn the_quick_map_meets_every_value_of_every_axis() {
        assert_eq!(quick(0).len(), QUICK_CASES);
        let map = super::super::design::quick();
        for (axis, &size) in AXES.iter().enumerate() {
            for v in 0..size {
                assert!(
                    map.iter().any(|c| value(c, axis) == Some(v)),
                    "{} value {v} missing",
                    AXIS_NAMES[axis]
                );
            }
        }
    }

    #[test]
    fn the_design_is_the_same_on_every_call() {
        assert_eq!(quick(7), quick(7));
        assert!(quick(7).iter().enumerate().all(|(i, c)| c.id == 7 + i));
    }
}
