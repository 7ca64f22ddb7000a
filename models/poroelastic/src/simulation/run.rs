//! One run of the model to the periodic regime (or for a fixed number of cycles), and what is
//! measured on its last cycle.
//!
//! The system is the chosen formulation ([`Formulation`](super::Formulation)) on the chosen discretisation, built by
//! the spatial layer (`mol_space::MethodOfLines`, conserved state `h φ` for the Eulerian form so
//! that `∫ φ dx = φ0 − a` holds to round-off, and in the deviation from the exact total
//! (`shifted`) so that it holds in time as well), integrated from the relaxed state by the chosen
//! integrator cycle by cycle (`mol_time::cycles::run_cycles`), or, with
//! [`PeriodicMethod::Shooting`] (or `Auto` for a long transient), by Newton–Krylov shooting on
//! the period map (`mol_time::periodic::shoot`, with the invariants of [`super::periodic`]),
//! which stops on the same criterion. A ramped loading ([`crate::Ramped`]) is first integrated
//! through its ramp, up to the first cycle boundary at or after [`Loading::settled_time`]; the
//! periodic stage (either method, or the fixed number of cycles) starts there. [`run_from`]
//! starts from a given state instead of rest (the periodic state of a nearby case, for the
//! continuation in the amplitude of [`super::continuation`]). The state is sampled by dense
//! output at `samples` equally spaced phases of each cycle (first and last at the cycle's
//! ends); only two cycles of samples are kept. Periodicity is the RMS relative cycle-to-cycle
//! difference of the porosity at the nodes, at equal phases (for the Eulerian state `hφ`, `h`
//! is equal at equal phase; the Lagrangian `J` is mapped to φ = 1 − (1 − φ0)/J).
//!
//! On the last cycle: the piston and probe series (`cycle.csv`), the profiles at
//! `t_frac = 0, 0.1, …, 1` on evenly spaced `X` (`profiles.csv`, only when asked for), the
//! extremes, the mass error and the energy balance
//!
//! ```text
//!     W = −∮ σ'(a, t) ȧ dt,      Φ = ∮ ∫ v_s²/k dx dt,
//! ```
//!
//! both by the trapezoidal rule on the equally spaced samples of the cycle, which converges
//! spectrally for a periodic integrand. In the periodic regime `W = Φ` up to the
//! discretisation's error in Φ; on finite volumes the scheme's own dissipation `∮ D_h dt`
//! ([`super::discrete_energy`], same rule) equals `W` up to the periodicity and the time
//! integration on any grid.

use super::fields::PointFields;
use super::model::{check_probes, Model, Sample};
use super::periodic::{invariants, PeriodicMethod, PeriodicReport};
use super::settings::RunSettings;
use crate::analytic::Scales;
use crate::constitutive::{Constitutive, Elasticity, Permeability};
use crate::loading::Loading;
use crate::PoroError;
use mol_time::cycles::{rms_relative_difference, run_cycles_within, CycleReport, CycleStop};
use mol_time::periodic::{shoot, ShootingSettings};
use mol_time::{Stats, Stepper, WallClock};
use std::time::Instant;

/// One sample of the last cycle.
pub type CycleSample = Sample;

/// A profile of the last cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct ProfileSnapshot {
    /// Fraction of the cycle, 0 to 1.
    pub t_frac: f64,
    /// Time.
    pub t: f64,
    /// Fields at evenly spaced X.
    pub points: Vec<PointFields>,
}

/// Minimum and maximum of a series.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Minimum.
    pub min: f64,
    /// Maximum.
    pub max: f64,
}

impl Range {
    fn of(values: impl Iterator<Item = f64>) -> Self {
        values.fold(
            Range {
                min: f64::INFINITY,
                max: f64::NEG_INFINITY,
            },
            |r, v| Range {
                min: r.min.min(v),
                max: r.max.max(v),
            },
        )
    }
}

/// Extremes over the last cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extremes {
    /// Δφ(a, t).
    pub dphi_piston: Range,
    /// q_f(a, t).
    pub qf_piston: Range,
    /// σ'(a, t).
    pub sigma_piston: Range,
    /// Δφ at the wall.
    pub dphi_right: Range,
    /// q_f at X = 0.5.
    pub qf_mid: Range,
    /// σ' at the wall.
    pub sigma_right: Range,
}

/// Energy balance over the last cycle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    /// Piston work −∮ σ(t) da against the total stress σ = σ' − p (σ'(a, t) when the piston
    /// drains).
    pub work_per_cycle: f64,
    /// Darcy dissipation ∮∫ w²/k dx dt, w = φ(v_f − v_s) (= −v_s for the paper's drainage),
    /// of the reconstructed fields: equal to the work up to the discretisation's error in it.
    pub dissipation_per_cycle: f64,
    /// The scheme's own dissipation ∮ D_h dt (`super::discrete_energy`), equal to the work up
    /// to the periodicity of the state and the time integration on any finite-volume grid;
    /// for Chebyshev collocation the continuous one.
    pub discrete_dissipation_per_cycle: f64,
}

/// The outcome of a run.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// Cycles integrated, the ramp's included.
    pub cycles: usize,
    /// Cycles of the ramp (0 without one), integrated before the periodic stage.
    pub ramp_cycles: usize,
    /// Cycle-to-cycle RMS relative difference of the last cycle (NaN after one cycle).
    pub periodic_rms: f64,
    /// Whether the periodic criterion was met.
    pub converged: bool,
    /// Whether it was met at the integrator's cycle-to-cycle noise floor (below 10× the
    /// tolerance and no longer decreasing; `mol_time::cycles`) rather than below the tolerance.
    pub noise_floor: bool,
    /// Cycle-to-cycle differences of every cycle from the second.
    pub history: Vec<f64>,
    /// Integrator statistics.
    pub stats: Stats,
    /// Wall-clock time of the integration and post-processing.
    pub wall_seconds: f64,
    /// Samples of the last cycle.
    pub samples: Vec<CycleSample>,
    /// Profiles of the last cycle (empty unless asked for).
    pub profiles: Vec<ProfileSnapshot>,
    /// Extremes over the last cycle.
    pub extremes: Extremes,
    /// max |∫ φ dx − exact| over the samples of the last cycle.
    pub mass_error: f64,
    /// Energy balance over the last cycle.
    pub energy: Energy,
    /// How the periodic regime was reached and what it cost.
    pub periodic: PeriodicReport,
    /// The integrated state at the start of the last cycle (a cycle boundary, where a = 0, so
    /// it is a valid start of [`run_from`] for any amplitude at the same φ0, laws and grid).
    pub start_state: Vec<f64>,
}

const PROFILE_FRACTIONS: usize = 10;

/// Runs the model with the constitutive pair `constitutive` and loading `loading`, from rest.
pub fn run<E, K, L>(
    constitutive: Constitutive<E, K>,
    loading: L,
    settings: &RunSettings,
) -> Result<RunResult, PoroError>
where
    E: Elasticity,
    K: Permeability,
    L: Loading + Clone,
{
    run_from(constitutive, loading, settings, None)
}

/// [`run`] from the integrated state `initial` at t = 0 (`None`: rest), e.g. the
/// [`RunResult::start_state`] of another run on the same grid.
pub fn run_from<E, K, L>(
    constitutive: Constitutive<E, K>,
    loading: L,
    settings: &RunSettings,
    initial: Option<&[f64]>,
) -> Result<RunResult, PoroError>
where
    E: Elasticity,
    K: Permeability,
    L: Loading + Clone,
{
    let start = Instant::now();
    let period = loading.period().ok_or(PoroError::NotPeriodic)?;
    check_probes(&settings.outputs.probes)?;
    if settings.samples < 3 {
        return Err(PoroError::InvalidSetting {
            name: "samples",
            value: settings.samples as f64,
            allowed: ">= 3 (the energy balance needs two distinct phases besides the repeated end)",
        });
    }
    let method = match settings.stop {
        CycleStop::Periodic { tolerance, .. } => settings.periodic.resolve(period, tolerance),
        CycleStop::Fixed(cycles) if settings.periodic == PeriodicMethod::Shooting => {
            return Err(PoroError::ShootingWithFixedCycles { cycles });
        }
        CycleStop::Fixed(_) => PeriodicMethod::Transient,
    };
    let model = Model::drained(
        constitutive,
        loading.clone(),
        settings.formulation,
        settings.drainage,
        &settings.grid,
    )?;
    let sys = model.system();
    let mut options = model.options(&settings.options);
    // The wall-clock budget bounds every step of every path (transient, shooting).
    let budget = settings
        .max_seconds
        .map(|seconds| WallClock { start, seconds });
    options.wall_clock = budget.or(options.wall_clock);
    let mut stepper =
        settings
            .method
            .build(sys, 0.0, initial.unwrap_or(model.initial_state()), &options)?;
    let ramp_cycles = integrate_ramp(&mut stepper, sys, &loading, period, budget)?;
    let m = settings.samples;
    let sample_phases: Vec<f64> = (0..m).map(|k| k as f64 / (m - 1) as f64).collect();
    let profile_phases: Vec<f64> = if settings.outputs.profiles {
        (0..=PROFILE_FRACTIONS)
            .map(|j| j as f64 / PROFILE_FRACTIONS as f64)
            .collect()
    } else {
        Vec::new()
    };
    let phases = merge_phases(&sample_phases, &profile_phases);
    // Cycle-to-cycle differences of the porosity (spec: "RMS relative difference of φ"):
    // states at equal phase, mapped to φ-equivalent values by the model.
    let measure = |current: &[Vec<f64>], previous: &[Vec<f64>]| {
        let porosity = |states: &[Vec<f64>]| -> Vec<Vec<f64>> {
            states
                .iter()
                .zip(&phases)
                .map(|(z, p)| model.porosity_values(p * period, z))
                .collect()
        };
        rms_relative_difference(&porosity(current), &porosity(previous))
    };
    let (report, periodic) = match (method, settings.stop) {
        (
            PeriodicMethod::Shooting,
            CycleStop::Periodic {
                tolerance,
                max_cycles,
            },
        ) => {
            let shooting = ShootingSettings {
                max_period_integrations: max_cycles.max(2),
                invariants: invariants(sys),
                ..ShootingSettings::with_tolerance(tolerance)
            };
            let r = shoot(
                &mut stepper,
                sys,
                &options,
                period,
                &phases,
                &shooting,
                measure,
            )?;
            let periodic = PeriodicReport {
                method,
                newton_iterations: r.newton_iterations,
                krylov_iterations: r.krylov_iterations,
                period_integrations: r.period_integrations,
            };
            let report = CycleReport {
                cycles: r.period_integrations,
                periodic_rms: r.periodic_rms,
                history: r.history,
                converged: r.converged,
                noise_floor: false,
                times: r.times,
                states: r.states,
            };
            (report, periodic)
        }
        _ => {
            let report = run_cycles_within(
                &mut stepper,
                sys,
                period,
                &phases,
                settings.stop,
                measure,
                budget,
            )?;
            let periodic = PeriodicReport {
                method: PeriodicMethod::Transient,
                newton_iterations: 0,
                krylov_iterations: 0,
                period_integrations: report.cycles,
            };
            (report, periodic)
        }
    };

    let scales = Scales::new(&settings.parameters);
    let profile_points = settings.outputs.profile_points.max(2);
    let x_points: Vec<f64> = (0..profile_points)
        .map(|i| i as f64 / (profile_points - 1) as f64)
        .collect();
    let mean = scales.mean_porosity;
    let mut samples = Vec::with_capacity(m);
    let mut profiles = Vec::with_capacity(profile_phases.len());
    for ((&phase, &t), z) in phases.iter().zip(&report.times).zip(&report.states) {
        if contains_phase(&sample_phases, phase) {
            samples.push(model.sample(t, z, mean, &settings.outputs.probes)?);
        }
        if contains_phase(&profile_phases, phase) {
            let points = model.with_profile(t, z, mean, |p| p.at_lagrangian(&x_points))?;
            profiles.push(ProfileSnapshot {
                t_frac: phase,
                t,
                points,
            });
        }
    }
    let extremes = Extremes {
        dphi_piston: Range::of(samples.iter().map(|s| s.piston.dphi)),
        qf_piston: Range::of(samples.iter().map(|s| s.piston.q_f)),
        sigma_piston: Range::of(samples.iter().map(|s| s.piston.sigma)),
        dphi_right: Range::of(samples.iter().map(|s| s.wall.dphi)),
        qf_mid: Range::of(samples.iter().map(|s| s.middle.q_f)),
        sigma_right: Range::of(samples.iter().map(|s| s.wall.sigma)),
    };
    let mass_error = samples
        .iter()
        .map(|s| s.mass_defect.abs())
        .fold(0.0, f64::max);
    let loading = sys.law().loading();
    let dt = period / (m - 1) as f64;
    // Periodic trapezoidal rule: the samples 0..m−1 cover the cycle once (the last repeats the first).
    // The piston works against the total stress σ = σ' − p (σ' itself where the piston drains).
    let work_per_cycle = -samples[..m - 1]
        .iter()
        .map(|s| (s.piston.sigma - s.piston.p) * loading.velocity(s.t))
        .sum::<f64>()
        * dt;
    let dissipation_per_cycle = samples[..m - 1]
        .iter()
        .map(|s| s.dissipation_rate)
        .sum::<f64>()
        * dt;
    let discrete_dissipation_per_cycle = samples[..m - 1]
        .iter()
        .map(|s| s.discrete_dissipation_rate)
        .sum::<f64>()
        * dt;
    let start_state = report.states.first().cloned().unwrap_or_default();
    Ok(RunResult {
        cycles: report.cycles + ramp_cycles,
        ramp_cycles,
        periodic_rms: report.periodic_rms,
        converged: report.converged,
        noise_floor: report.noise_floor,
        history: report.history,
        stats: *stepper.stats(),
        wall_seconds: start.elapsed().as_secs_f64(),
        samples,
        profiles,
        extremes,
        mass_error,
        energy: Energy {
            work_per_cycle,
            dissipation_per_cycle,
            discrete_dissipation_per_cycle,
        },
        periodic: PeriodicReport {
            period_integrations: periodic.period_integrations + ramp_cycles,
            ..periodic
        },
        start_state,
    })
}

/// Integrates through the ramp of `loading` up to the first cycle boundary at or after its
/// [`Loading::settled_time`] (none without a ramp); returns the number of cycles that took.
fn integrate_ramp<St: Stepper, S: mol_core::OdeSystem + ?Sized>(
    stepper: &mut St,
    sys: &S,
    loading: &impl Loading,
    period: f64,
    budget: Option<WallClock>,
) -> Result<usize, PoroError> {
    let settled = loading.settled_time();
    if !(settled > 0.0) {
        return Ok(0);
    }
    // N·T/T may round just above N: a relative slack of 1e-9 keeps it N.
    let cycles = (settled / period * (1.0 - 1e-9)).ceil() as usize;
    let end = cycles as f64 * period;
    while stepper.t() < end {
        if let Some(b) = &budget {
            b.check(stepper.t())?;
        }
        stepper.step(sys, end)?;
    }
    Ok(cycles)
}

/// Phases closer than this are the same phase.
const PHASE_MATCH: f64 = 1e-12;

fn contains_phase(list: &[f64], phase: f64) -> bool {
    list.iter().any(|&p| (p - phase).abs() < PHASE_MATCH)
}

/// The sorted union of two increasing phase lists.
fn merge_phases(a: &[f64], b: &[f64]) -> Vec<f64> {
    let mut all: Vec<f64> = a.iter().chain(b).copied().collect();
    all.sort_by(f64::total_cmp);
    all.dedup_by(|x, y| (*x - *y).abs() < PHASE_MATCH);
    all
}
