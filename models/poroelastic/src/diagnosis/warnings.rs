//! Warnings about results that completed but mean nothing physically: values outside the
//! range where the constitutive laws are defined, or a linearised run outside its regime.
//!
//! A run's outputs (the piston porosity of `cycle.csv` or `history.csv`, the probes of
//! `probes.csv`, the points of `profiles.csv`) are checked for
//!
//! * **porosity outside (0, 1)** ([`WarningKind::PorosityOutOfRange`], every formulation): the
//!   laws are defined for 0 < φ < 1 only (equivalently J = (1 − φ0)/(1 − φ) > 1 − φ0, the
//!   solid volume fraction 1 − φ in (0, 1)). The Eulerian and Lagrangian forms refuse such a
//!   state at the nodes, but a value between nodes (an interpolated profile) can still leave the
//!   range; the linearised form never refuses, since its φ is not tied to a law.
//! * **strain beyond the small-strain bound** ([`WarningKind::SmallStrain`], the linearised
//!   formulation): the linearised model solves for the compressive strain
//!   ψ = (φ0 − φ)/(1 − φ0) = −∂u_s/∂x (`docs/theory.md` §4) on the fixed domain, with linear
//!   elasticity and constant permeability. The terms it drops are of relative size |ψ|: the
//!   porosity φ = 1 − (1 − φ0)/J with J = 1 − ψ is φ0 − (1 − φ0)ψ(1 + ψ + …), the domain
//!   [a, 1] of length 1 − a is taken as [0, 1], and the permeability of a Kozeny–Carman or
//!   exponential law changes by a factor 1 + O(ψ). With |ψ| ≤ [`SMALL_STRAIN_BOUND`] = 0.05
//!   these corrections are at most 5 % of the values computed; beyond it the run is outside
//!   the regime of the linear theory. The bound is in terms of Δφ as well:
//!   |φ − φ0| ≤ 0.05 (1 − φ0).
//!
//! Each warning names the quantity, its worst value, where and when it occurs and the bound
//! it breaks ([`Warning::message`]); [`run_warnings`] checks a run to the periodic regime,
//! [`history_warnings`] the samples of a history run.

use crate::simulation::model::Sample;
use crate::simulation::{Formulation, PointFields, RunResult};
use serde::Serialize;

/// The largest compressive or tensile strain |ψ| = |φ − φ0|/(1 − φ0) of a linearised run in its
/// regime (module documentation).
pub const SMALL_STRAIN_BOUND: f64 = 0.05;

/// What a warning is about (serialised as its [`WarningKind::name`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WarningKind {
    /// A porosity outside (0, 1), where the laws are undefined.
    PorosityOutOfRange,
    /// A linearised run's strain beyond [`SMALL_STRAIN_BOUND`].
    SmallStrain,
}

impl WarningKind {
    /// The machine-readable name: `porosity_out_of_range`, `small_strain`.
    pub fn name(self) -> &'static str {
        match self {
            WarningKind::PorosityOutOfRange => "porosity_out_of_range",
            WarningKind::SmallStrain => "small_strain",
        }
    }
}

/// A physically meaningless value in a completed run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Warning {
    /// What it is about.
    pub kind: WarningKind,
    /// The quantity: `phi` or `strain` (ψ = (φ0 − φ)/(1 − φ0)).
    pub quantity: &'static str,
    /// Its worst value in the outputs.
    pub value: f64,
    /// The bound it breaks: 0 or 1 for φ, ±[`SMALL_STRAIN_BOUND`] for the strain.
    pub bound: f64,
    /// The Lagrangian coordinate X where it occurs.
    #[serde(rename = "X")]
    pub lagrangian: f64,
    /// The time where it occurs.
    pub t: f64,
    /// The output file that holds the value.
    pub file: &'static str,
    /// The sentence printed: quantity, value, place and time, the admissible range.
    pub message: String,
}

/// One value of the outputs, where and when, and in which file.
#[derive(Debug, Clone, Copy)]
struct Located<'a> {
    point: &'a PointFields,
    t: f64,
    file: &'static str,
}

fn sample_points<'a>(
    samples: &'a [Sample],
    series: &'static str,
) -> impl Iterator<Item = Located<'a>> + 'a {
    samples.iter().flat_map(move |s| {
        std::iter::once(Located {
            point: &s.piston,
            t: s.t,
            file: series,
        })
        .chain(s.probes.iter().map(move |point| Located {
            point,
            t: s.t,
            file: "probes.csv",
        }))
    })
}

/// A value and where it occurs.
type Found<'a> = Option<(f64, Located<'a>)>;

/// The smallest and the largest of `value` over `points`, each with its place.
fn extremes<'a>(
    points: &[Located<'a>],
    value: impl Fn(&PointFields) -> f64,
) -> (Found<'a>, Found<'a>) {
    let mut lowest: Found<'a> = None;
    let mut highest: Found<'a> = None;
    for &p in points {
        let v = value(p.point);
        if lowest.is_none_or(|(m, _)| v < m) {
            lowest = Some((v, p));
        }
        if highest.is_none_or(|(m, _)| v > m) {
            highest = Some((v, p));
        }
    }
    (lowest, highest)
}

fn place(p: &Located<'_>) -> String {
    format!(
        "at X = {} (x = {:.4}), t = {:.6} ({})",
        p.point.lagrangian, p.point.x, p.t, p.file
    )
}

fn checked<'a>(
    points: impl Iterator<Item = Located<'a>>,
    formulation: Formulation,
    phi0: f64,
) -> Vec<Warning> {
    let points: Vec<Located<'a>> = points.collect();
    let mut warnings = Vec::new();
    let (low, high) = extremes(&points, |p| p.phi);
    let regime = match formulation {
        Formulation::Linearised => {
            "; the linearised formulation is outside its regime: use formulation = eulerian or \
             lagrangian, or a smaller amplitude"
        }
        _ => "",
    };
    for (found, bound, side) in [(low, 0.0, "below"), (high, 1.0, "above")] {
        let Some((value, at)) = found else { continue };
        let outside = if bound == 0.0 {
            !(value > 0.0)
        } else {
            !(value < 1.0)
        };
        if outside {
            warnings.push(Warning {
                kind: WarningKind::PorosityOutOfRange,
                quantity: "phi",
                value,
                bound,
                lagrangian: at.point.lagrangian,
                t: at.t,
                file: at.file,
                message: format!(
                    "porosity φ = {value:.4} {}, {side} the admissible range 0 < φ < 1 of the \
                     laws{regime}",
                    place(&at)
                ),
            });
        }
    }
    if formulation == Formulation::Linearised {
        let strain = |p: &PointFields| (phi0 - p.phi) / (1.0 - phi0);
        let (low, high) = extremes(&points, strain);
        let worst = [low, high]
            .into_iter()
            .flatten()
            .max_by(|a, b| a.0.abs().total_cmp(&b.0.abs()));
        if let Some((value, at)) = worst.filter(|(v, _)| !(v.abs() <= SMALL_STRAIN_BOUND)) {
            let bound = SMALL_STRAIN_BOUND.copysign(value);
            warnings.push(Warning {
                kind: WarningKind::SmallStrain,
                quantity: "strain",
                value,
                bound,
                lagrangian: at.point.lagrangian,
                t: at.t,
                file: at.file,
                message: format!(
                    "strain ψ = (φ0 − φ)/(1 − φ0) = {value:.4} (φ = {:.4}) {}, beyond the \
                     small-strain bound |ψ| ≤ {SMALL_STRAIN_BOUND} of the linearised \
                     formulation (|φ − φ0| ≤ {:.4}): its neglected terms are of relative size \
                     |ψ|; use formulation = eulerian or lagrangian, or a smaller amplitude",
                    at.point.phi,
                    place(&at),
                    SMALL_STRAIN_BOUND * (1.0 - phi0)
                ),
            });
        }
    }
    warnings
}

/// The warnings of a run to the periodic regime of `formulation` at relaxed porosity `phi0`:
/// its samples (`cycle.csv`, `probes.csv`) and profiles (`profiles.csv`).
pub fn run_warnings(result: &RunResult, formulation: Formulation, phi0: f64) -> Vec<Warning> {
    let profiles = result.profiles.iter().flat_map(|snapshot| {
        snapshot.points.iter().map(move |point| Located {
            point,
            t: snapshot.t,
            file: "profiles.csv",
        })
    });
    checked(
        sample_points(&result.samples, "cycle.csv").chain(profiles),
        formulation,
        phi0,
    )
}

/// The warnings of the samples of a history run (`history.csv`, `probes.csv`) of
/// `formulation` at relaxed porosity `phi0`.
pub fn history_warnings(samples: &[Sample], formulation: Formulation, phi0: f64) -> Vec<Warning> {
    checked(sample_points(samples, "history.csv"), formulation, phi0)
}
