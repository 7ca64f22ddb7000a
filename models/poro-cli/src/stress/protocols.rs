//! The history cases of the stability map: loading protocols other than the periodic
//! displacement sine (`docs/stability.md`, "Sampling design").
//!
//! Protocol axes: (control, waveform) ∈ {displacement sine (pre-loaded: offset > 0, else it
//! is a periodic case), displacement ramp-hold, stress sine, stress step, stress ramp-hold};
//! drainage ∈ {piston, wall, both}; offset ∈ {0, o} with o = ½ min(A, φ0 − A) (so that the
//! largest compression, o + A < φ0, or load stays admissible); formulation ∈ {eulerian,
//! lagrangian}. The ramp time of a ramp-hold is T; a sine runs two periods (t_end = 2T); a
//! step or ramp-hold runs to equilibrium.
//!
//! **Full**: every admissible combination of the protocol axes (27 stress and displacement
//! combinations × 2 formulations = 54), twice, 108 cases; case `j` of them takes the
//! (φ0, A) pair `7j mod 31` (7 is prime to 31: the first 31 cases visit every pair), T number
//! `j mod 7`, law pair `j mod 12` and method `(j + ⌊j/12⌋) mod 6`, as the periodic map; then
//! the 6 **linear-limit** cases (stress step, linear elasticity, constant permeability,
//! φ0 = 0.5, S = 1e-3, every drainage × formulation), where Terzaghi's curve is the exact check.
//!
//! **Quick**: the 5 (control, waveform) pairs × the 3 drainages (15 cases; offset
//! `⌊k/3⌋ + k` mod 2 except the displacement sine, always pre-loaded; formulation
//! `⌊k/5⌋ + k` mod 2), so that every pair of control, waveform and drainage occurs, with the
//! (φ0, A) pair, law pair and method rotated as in the full map and T number `2 + k mod 5`
//! (T ≥ 0.01π: at shorter periods a sine with a large load needs degrees near 400, up to a
//! minute, which the full map runs); then the 3 Eulerian linear-limit cases, one per
//! drainage.
//!
//! **Tables** (`waveform = table`), after those cases in each map so that the ids and
//! rotations of the others stay as they were: the table of a case samples the ramp-hold of
//! the same case, load offset + A w(t) with w the ramp of ramp time τ = T, at rows
//! t ∈ {0, τ/4, τ/2, 3τ/4, τ − τ/2²⁰, τ, 3τ/2, 2τ} (the table holds A w, the offset is added
//! as for any waveform; [`table_text`]). The monotone cubic through collinear rows is the line
//! and through equal rows the constant, so it is the ramp-hold (to the rows' rounding, times
//! 2²⁰ through the corner interval's secant: ≤ 2²⁰ ε A) except on the interval
//! [τ − τ/2²⁰, τ] next to the corner, where its slopes are A/τ and 0 and it departs from the
//! ramp by at most 4A/(27 · 2²⁰) < 1.5e-7 A (the Hermite cubic's largest departure from its
//! chord, 4/27 of slope × interval). The map writes the table to `DIR/tables/case-<id>.csv`
//! under its output directory (`--out`; the CI test passes a temporary one).
//! **Full**: the 2 controls × 3 drainages × 2 offsets × 2 formulations (24 cases), case `i`
//! rotated as history case `108 + i` (the rotations continue). **Quick**: the displacement
//! table (rotation 15) and the stress table (rotation 16), each with the quick rule for
//! offset, formulation and drainage `k mod 3`. Its exact check (`super::history`): the table
//! run agrees with the ramp-hold run of the same case on the same grid, and reaches the
//! static settlement as the ramp-hold does.
//!
//! A unit test checks the coverage.

use super::design::{amplitude_pairs, law_pair, method, Case, PERIODS_OVER_PI};
use poroelastic::simulation::{Drainage, Formulation};
use poroelastic::{
    Control, ElasticityKind, ElasticitySpec, PermeabilityKind, PermeabilitySpec, WaveformKind,
};

/// The (control, waveform) pairs of the history cases.
pub const PROTOCOLS: [(Control, WaveformKind); 5] = [
    (Control::Displacement, WaveformKind::Sine),
    (Control::Displacement, WaveformKind::RampHold),
    (Control::Stress, WaveformKind::Sine),
    (Control::Stress, WaveformKind::Step),
    (Control::Stress, WaveformKind::RampHold),
];
/// The (control, waveform) pairs of the table cases (the table applies to both controls).
pub const TABLE_PROTOCOLS: [(Control, WaveformKind); 2] = [
    (Control::Displacement, WaveformKind::Table),
    (Control::Stress, WaveformKind::Table),
];
/// The row before the ramp's corner sits at τ − τ/`TABLE_CORNER_GAP` (a power of two).
pub const TABLE_CORNER_GAP: f64 = 1_048_576.0;
/// The formulations of the history cases.
pub const FORMULATIONS: [Formulation; 2] = [Formulation::Eulerian, Formulation::Lagrangian];
/// The quick history cases take T ≥ 0.01π (T number 2 on): two periods of a sine at
/// T ≤ 1e-3π with a large load need degrees near 400 (up to a minute); the full map has them.
const QUICK_FIRST_PERIOD: usize = 2;
/// The load of the linear-limit cases (Terzaghi's curve within 1.5 S).
pub const LINEAR_LOAD: f64 = 1e-3;
/// The relaxed porosity of the linear-limit cases.
const LINEAR_PHI0: f64 = 0.5;

/// The offset of a pre-loaded case: ½ min(A, φ0 − A).
pub fn offset_of(phi0: f64, amplitude: f64) -> f64 {
    0.5 * amplitude.min(phi0 - amplitude)
}

/// The rows `t,value` of the table of `case` (module documentation): its ramp-hold's
/// A w(t), ramp time τ = T, sampled on [0, 2τ] with a row on the corner t = τ.
pub fn table_text(case: &Case) -> String {
    let tau = case.period();
    let times = [
        0.0,
        0.25 * tau,
        0.5 * tau,
        0.75 * tau,
        tau - tau / TABLE_CORNER_GAP,
        tau,
        1.5 * tau,
        2.0 * tau,
    ];
    let mut text = String::from("t,value\n");
    for t in times {
        let value = case.amplitude * (t / tau).min(1.0);
        text.push_str(&format!("{t:e},{value:e}\n"));
    }
    text
}

/// One history case with the rotations of the other axes for index `j`, T number
/// `first_period + j mod (7 − first_period)`.
fn rotated(
    j: usize,
    first_period: usize,
    (control, waveform): (Control, WaveformKind),
    drainage: Drainage,
    loaded: bool,
    formulation: Formulation,
) -> Case {
    let pairs = amplitude_pairs();
    let (phi0, amplitude) = pairs[(7 * j) % pairs.len()];
    let (elasticity, permeability) = law_pair(j);
    let (discretisation, integrator) = method(j + j / 12);
    Case {
        id: 0,
        phi0,
        amplitude,
        period_over_pi: PERIODS_OVER_PI[first_period + j % (PERIODS_OVER_PI.len() - first_period)],
        elasticity: ElasticitySpec::new(elasticity),
        permeability: PermeabilitySpec::new(permeability),
        discretisation,
        integrator,
        control,
        waveform,
        drainage,
        offset: if loaded {
            offset_of(phi0, amplitude)
        } else {
            0.0
        },
        formulation: Some(formulation),
        layered: false,
    }
}

/// The linear-limit case of `drainage` and `formulation`, with method number `k`.
fn linear_limit(k: usize, drainage: Drainage, formulation: Formulation) -> Case {
    let (discretisation, integrator) = method(k);
    Case {
        id: 0,
        phi0: LINEAR_PHI0,
        amplitude: LINEAR_LOAD,
        period_over_pi: 1.0,
        elasticity: ElasticitySpec::new(ElasticityKind::Linear),
        permeability: PermeabilitySpec::new(PermeabilityKind::Constant),
        discretisation,
        integrator,
        control: Control::Stress,
        waveform: WaveformKind::Step,
        drainage,
        offset: 0.0,
        formulation: Some(formulation),
        layered: false,
    }
}

/// Whether the displacement sine of these protocol axes is a history run (pre-loaded).
fn admissible(protocol: (Control, WaveformKind), loaded: bool) -> bool {
    loaded || protocol != (Control::Displacement, WaveformKind::Sine)
}

/// The history cases of the full map (ids to be assigned by the caller).
pub fn full() -> Vec<Case> {
    let mut combos = Vec::new();
    for protocol in PROTOCOLS {
        for drainage in Drainage::ALL {
            for loaded in [false, true] {
                for formulation in FORMULATIONS {
                    if admissible(protocol, loaded) {
                        combos.push((protocol, drainage, loaded, formulation));
                    }
                }
            }
        }
    }
    let mut cases: Vec<Case> = combos
        .iter()
        .chain(&combos)
        .enumerate()
        .map(|(j, &(p, d, l, f))| rotated(j, 0, p, d, l, f))
        .collect();
    let mut k = 0;
    for drainage in Drainage::ALL {
        for formulation in FORMULATIONS {
            cases.push(linear_limit(k, drainage, formulation));
            k += 1;
        }
    }
    let mut i = 0;
    for protocol in TABLE_PROTOCOLS {
        for drainage in Drainage::ALL {
            for loaded in [false, true] {
                for formulation in FORMULATIONS {
                    let j = 2 * combos.len() + i;
                    cases.push(rotated(j, 0, protocol, drainage, loaded, formulation));
                    i += 1;
                }
            }
        }
    }
    cases
}

/// The history cases of the quick map.
pub fn quick() -> Vec<Case> {
    let mut cases = Vec::new();
    for (p, protocol) in PROTOCOLS.into_iter().enumerate() {
        for (d, drainage) in Drainage::ALL.into_iter().enumerate() {
            let k = 3 * p + d;
            let loaded = (k / 3 + k) % 2 == 1 || !admissible(protocol, false);
            let formulation = FORMULATIONS[(k / 5 + k) % 2];
            cases.push(rotated(
                k,
                QUICK_FIRST_PERIOD,
                protocol,
                drainage,
                loaded,
                formulation,
            ));
        }
    }
    for (k, drainage) in Drainage::ALL.into_iter().enumerate() {
        cases.push(linear_limit(2 * k, drainage, Formulation::Eulerian));
    }
    for (i, protocol) in TABLE_PROTOCOLS.into_iter().enumerate() {
        let k = 3 * PROTOCOLS.len() + i;
        let drainage = Drainage::ALL[k % Drainage::ALL.len()];
        let loaded = (k / 3 + k) % 2 == 1;
        let formulation = FORMULATIONS[(k / 5 + k) % 2];
        cases.push(rotated(
            k,
            QUICK_FIRST_PERIOD,
            protocol,
            drainage,
            loaded,
            formulation,
        ));
    }
    cases
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every value of every protocol axis, and every pair of control, waveform, drainage,
    /// offset and formulation that the protocols admit, occurs.
    fn covers(cases: &[Case], pairs_of_formulation: bool) {
        for (control, waveform) in PROTOCOLS {
            for drainage in Drainage::ALL {
                assert!(
                    cases.iter().any(|c| c.control == control
                        && c.waveform == waveform
                        && c.drainage == drainage),
                    "{control} {waveform} {drainage}"
                );
            }
            for loaded in [false, true] {
                if admissible((control, waveform), loaded) {
                    assert!(
                        cases.iter().any(|c| c.control == control
                            && c.waveform == waveform
                            && (c.offset > 0.0) == loaded),
                        "{control} {waveform} offset {loaded}"
                    );
                }
            }
        }
        for control in Control::ALL {
            for formulation in FORMULATIONS {
                assert!(
                    cases
                        .iter()
                        .any(|c| c.control == control && c.formulation == Some(formulation)),
                    "{control} {formulation}"
                );
            }
        }
        if pairs_of_formulation {
            for drainage in Drainage::ALL {
                for formulation in FORMULATIONS {
                    assert!(cases.iter().any(|c| c.drainage == drainage
                        && c.formulation == Some(formulation)
                        && c.control == Control::Stress));
                }
            }
        }
        for c in cases {
            assert!(
                c.amplitude < c.phi0 && c.offset + c.amplitude < c.phi0,
                "{c:?}"
            );
            assert!(!c.is_periodic(), "{c:?}");
        }
        for drainage in Drainage::ALL {
            assert!(
                cases
                    .iter()
                    .any(|c| c.linear_limit() && c.drainage == drainage),
                "{drainage}"
            );
        }
    }

    #[test]
    fn the_history_cases_cover_every_protocol_axis() {
        let full = full();
        assert_eq!(full.len(), 2 * 54 + 6 + 24);
        covers(&full, true);
        // Every table combination of control, drainage, offset and formulation occurs.
        for (control, waveform) in TABLE_PROTOCOLS {
            for drainage in Drainage::ALL {
                for loaded in [false, true] {
                    for formulation in FORMULATIONS {
                        assert!(
                            full.iter().any(|c| c.control == control
                                && c.waveform == waveform
                                && c.drainage == drainage
                                && (c.offset > 0.0) == loaded
                                && c.formulation == Some(formulation)),
                            "{control} {waveform} {drainage} {loaded} {formulation}"
                        );
                    }
                }
            }
        }
        // The rotated axes meet every value too.
        for (phi0, a) in amplitude_pairs() {
            assert!(full.iter().any(|c| c.phi0 == phi0 && c.amplitude == a));
        }
        for t in PERIODS_OVER_PI {
            assert!(full.iter().any(|c| c.period_over_pi == t));
        }
        let quick = quick();
        assert_eq!(quick.len(), 20);
        covers(&quick, false);
        for (control, waveform) in TABLE_PROTOCOLS {
            assert!(
                quick
                    .iter()
                    .any(|c| c.control == control && c.waveform == waveform),
                "{control} {waveform}"
            );
        }
    }

    /// The table's monotone cubic is the ramp-hold to the rows' rounding away from the
    /// corner's last interval, and within 4A/(27 · 2²⁰) on it.
    #[test]
    fn a_table_reproduces_its_ramp_hold() {
        let case = quick()
            .into_iter()
            .find(|c| c.waveform == WaveformKind::Table)
            .expect("a table case");
        let tau = case.period();
        let a = case.amplitude;
        let cubic = poroelastic::protocol::parse_table("case.csv", &table_text(&case))
            .expect("the table parses");
        assert_eq!(cubic.knots().len(), 8);
        assert_eq!(cubic.knots()[5], tau);
        let gap = tau / TABLE_CORNER_GAP;
        let (mut off_corner, mut on_corner) = (0.0_f64, 0.0_f64);
        for k in 0..=40_000 {
            let t = 2.0 * tau * k as f64 / 40_000.0;
            let ramp = a * (t / tau).min(1.0);
            let error = (cubic.evaluate(t).0 - ramp).abs();
            if t > tau - gap && t < tau {
                on_corner = on_corner.max(error);
            } else {
                off_corner = off_corner.max(error);
            }
        }
        for k in 0..=1000 {
            let t = tau - gap + gap * k as f64 / 1000.0;
            let error = (cubic.evaluate(t).0 - a * (t / tau).min(1.0)).abs();
            on_corner = on_corner.max(error);
        }
        // Off the corner's interval the cubic is the ramp to the rows' rounding, which the
        // corner interval's secant magnifies by τ/h = TABLE_CORNER_GAP (it sets the slope at
        // τ − h): within TABLE_CORNER_GAP ε A, far below the corner's departure.
        let rounding = TABLE_CORNER_GAP * f64::EPSILON * a;
        assert!(off_corner <= rounding, "{off_corner:e} > {rounding:e}");
        let bound = 4.0 * a / (27.0 * TABLE_CORNER_GAP);
        assert!(
            on_corner <= bound * (1.0 + 1e-6),
            "{on_corner:e} > {bound:e}"
        );
        assert!(on_corner >= 0.99 * bound, "{on_corner:e} vs {bound:e}");
    }
}
