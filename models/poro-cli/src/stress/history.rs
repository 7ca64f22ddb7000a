//! One history case of the stability map (a loading protocol other than the periodic
//! displacement sine, `super::protocols`): run it as `poro run` does, verify the result, and
//! when the defaults fail try the corrections of [`super::case::corrections`].
//!
//! A result is **verified** when
//! - every output of every sample is finite and φ ∈ (0, 1) at the piston, mid-layer and base;
//! - the mass identity ∫φ dx = φ0 − a(t) holds relative to the smallest fluid content
//!   min_t (φ0 − a) on every sample after t = 0 (the state at t = 0 is the exact static
//!   pre-load, except that at a load step its profile is discontinuous at the drained end,
//!   which no nodal quadrature integrates, `docs/theory.md` §3.3): to round-off,
//!   [`MASS_TOL`], wherever the discretisation conserves exactly (finite volumes; the
//!   Lagrangian form, whose a is measured as 1 − ∫J dX; displacement control), and to the
//!   accuracy target [`AGREEMENT_TOL`] for the Eulerian creep system on Chebyshev points,
//!   whose Dirichlet node replaces its balance row: its defect is that row's residual times
//!   the node's weight, a truncation error (`docs/theory.md` §3.3);
//! - the protocol's exact check holds, where it has one: after a step or a ramp-hold the run
//!   reaches equilibrium and its final settlement equals the exact static one, a(∞) (stress
//!   control: σ'(J) = −S), to the equilibrium criterion's own bound
//!   `(rtol max(1, J∞) + atol + δ)/(1 − φ∞)²` (δ the mass defect; the Eulerian piston
//!   position is the integrated global, `docs/theory.md` §3.3); in the linear limit
//!   (`Case::linear_limit`) the degree of consolidation a(t)/a(∞) is Terzaghi's U(t) (U(4t)
//!   for `both`) within 1.5 S + 2e-5 over t ≥ 0.02 (the bound of the model's tests); a
//!   table case (its table samples the ramp-hold of the same case, `super::protocols`) passes
//!   the settlement check as the ramp-hold does, and its a(t), φ(a, t) and φ(1, t) agree with
//!   those of the ramp-hold run of the same case on the same grid, at the ramp-hold run's
//!   sample times after t = 0 (the table run's samples include them: the same uniform times,
//!   plus the table's knots, among them the corner τ), to [`AGREEMENT_TOL`]: the two loads
//!   differ by at most 4A/(27 · 2²⁰) < 1.5e-7 A, on one interval of length h = τ/2²⁰ before
//!   the corner. Under displacement control the rates differ there by up to A/τ, a flux
//!   impulse that the layer at a drained end answers more strongly than the position
//!   difference, which is why the interval is so short (measured: at h = τ/2¹⁶ two
//!   pre-loaded displacement tables near pore closure differed from their ramp-holds by
//!   2.7e-5 and 4.4e-5, at τ/2²⁰ by 2.1e-7 and 5.6e-7). The difference then measures the two
//!   integrations at the same tolerance, which the accuracy target bounds (as it bounds two
//!   resolutions);
//! - a run at a coarser resolution agrees to [`AGREEMENT_TOL`] in a(t), φ(a, t) and φ(1, t)
//!   after t = 0 (largest absolute difference: a is a position in units of L, φ a fraction,
//!   both O(1); a relative measure of a small settlement would measure the integration
//!   tolerance, rtol/S, not the resolution), or, where it does not, a finer one does (as for
//!   the periodic cases, `super::case`).
//!
//! The corrections are twice, then four times the resolution (a history run has uniform
//! cells: its layers sit at the drained ends and change with time, not at a cycle's boundary
//! layer), at most `MAX_N`.
//! A typed error carries what to change ([`advice`]).

use super::case::{escalate, Budget, Class, Closure, Failure, Outcome, AGREEMENT_TOL, MASS_TOL};
use super::confirm::Rerun;
use super::design::Case;
use crate::error::CliError;
use crate::protocol_run::{self, ProtocolRun};
use crate::scenario::{PiNumber, Scenario, ScenarioError, ScenarioFile};
use mol_time::SolverError;
use poroelastic::simulation::{Drainage, Formulation, Grid};
use poroelastic::{PoroError, WaveformKind};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Terzaghi's degree of consolidation of a layer drained at one end (drainage length 1, unit
/// consolidation coefficient), `1 − Σ_m (2/M²) e^{−M² t}`, `M = (2m + 1)π/2`.
pub fn terzaghi(t: f64) -> f64 {
    (0..200).fold(1.0, |u, m| {
        let big_m = (2 * m + 1) as f64 * std::f64::consts::FRAC_PI_2;
        u - 2.0 / (big_m * big_m) * (-big_m * big_m * t).exp()
    })
}

/// The table file of `case` under the directory `tables` (`DIR/tables` of the map).
pub fn table_path(tables: &Path, case: &Case) -> PathBuf {
    tables.join(format!("case-{}.csv", case.id))
}

/// The scenario of `case` on `grid` (`None`: the default resolution), ending at `t_end`
/// (`None`: the protocol's own end: two periods of a sine, equilibrium otherwise); a table
/// is read from [`table_path`] under `tables`.
pub(super) fn scenario(
    case: &Case,
    tables: &Path,
    grid: Option<Grid>,
    t_end: Option<f64>,
) -> Result<Scenario, ScenarioError> {
    let sine = case.waveform == WaveformKind::Sine;
    ScenarioFile {
        phi0: (!case.layered).then_some(case.phi0),
        layer: case.layered.then(|| super::stack::layer_tables(case)),
        amplitude: Some(case.amplitude),
        period: Some(PiNumber::Number(case.period())),
        elasticity: Some(case.elasticity),
        permeability: Some(case.permeability),
        discretisation: Some(case.discretisation),
        integrator: Some(case.integrator),
        n: grid.map(|g| g.resolution()),
        formulation: case.formulation,
        control: Some(case.control),
        waveform: Some(case.waveform),
        ramp_time: (case.waveform == WaveformKind::RampHold).then(|| case.period()),
        table: (case.waveform == WaveformKind::Table)
            .then(|| table_path(tables, case).to_string_lossy().into_owned()),
        offset: (case.offset > 0.0).then_some(case.offset),
        t_end: t_end.or_else(|| sine.then(|| 2.0 * case.period())),
        drainage: Some(case.drainage),
        ..ScenarioFile::default()
    }
    .resolve()
}

/// A verified run's numbers.
struct Verified {
    n: usize,
    mass_rel: f64,
    phi_min: f64,
    phi_max: f64,
    agreement: f64,
    check_n: usize,
    exact_check: &'static str,
    exact_error: f64,
    warnings: usize,
}

/// Runs `case` on `grid` to `t_end`, catching panics.
fn guarded(
    case: &Case,
    tables: &Path,
    grid: Option<Grid>,
    t_end: Option<f64>,
    budget: &Budget,
) -> Result<ProtocolRun, Failure> {
    let scenario = scenario(case, tables, grid, t_end)
        .map_err(|e| Failure::Defect(format!("the design produced invalid input: {e}")))?;
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        protocol_run::run(&scenario, budget.max_seconds, None)
    }));
    match outcome {
        Ok(Ok(run)) => Ok(run),
        Ok(Err(CliError::Run { error, explanation })) => {
            let advice = advice(case, &scenario, &error);
            let message = if advice.is_empty() {
                explanation
            } else {
                format!("{explanation}; {advice}")
            };
            let closure = Closure::of(&error, &message, crate::protocol_run::grid(&scenario));
            Err(Failure::Typed(message, closure))
        }
        Ok(Err(other)) => Err(Failure::Defect(format!(
            "the design produced invalid input: {other}"
        ))),
        Err(payload) => {
            let what = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Err(Failure::Defect(format!("panic: {what}")))
        }
    }
}

/// What to change after `error` ended the run of `case` (empty when the error says it).
pub fn advice(case: &Case, scenario: &Scenario, error: &PoroError) -> String {
    let PoroError::Integration(solver) = error else {
        return String::new();
    };
    let refused = match solver {
        SolverError::StepSizeTooSmall {
            last_refusal: Some(r),
            t,
            ..
        } => Some((r.value, *t)),
        SolverError::PersistentRefusal { refusal, t, .. } => Some((refusal.value, *t)),
        _ => None,
    };
    if let Some((value, t)) = refused {
        let phi = match scenario.formulation {
            Formulation::Lagrangian => 1.0 - (1.0 - case.phi0) / value,
            _ => value,
        };
        let slower = match case.waveform {
            WaveformKind::Sine => "lengthen T",
            WaveformKind::RampHold | WaveformKind::Table => "lengthen the ramp",
            _ => "ramp the load (ramp-hold)",
        };
        return if phi < case.phi0 {
            format!(
                "the pores close at the piston (φ = {phi:.3e} refused at t = {t:.4e}): reduce \
                 the amplitude or {slower}"
            )
        } else if phi >= 1.0 {
            format!(
                "the solid fraction vanishes at the piston (φ = {phi} refused at t = \
                 {t:.4e}): reduce the amplitude or {slower}"
            )
        } else {
            format!(
                "the layer at the piston is stretched to φ = {phi:.4} at t = {t:.4e}, beyond \
                 where the diffusivity of these laws is positive: reduce the amplitude or use \
                 another elasticity law"
            )
        };
    }
    match solver {
        SolverError::StepSizeTooSmall { t, .. }
        | SolverError::NewtonFailure { t, .. }
        | SolverError::NonFinite { t, .. } => format!(
            "the steps collapsed at t = {t:.4e} without a refused state: the layer at a \
             drained end is steeper than n = {} resolves; use a finer grid (twice n) or finite \
             volumes",
            scenario.n
        ),
        SolverError::WallClock { t, seconds } => format!(
            "the wall-clock budget ({seconds} s) ran out at t = {t:.4e}; raise max-seconds or \
             use a coarser resolution"
        ),
        SolverError::TooManySteps { max_steps, .. } => format!(
            "the step budget ({max_steps} steps) ran out; raise the budget or shorten t_end"
        ),
        _ => String::new(),
    }
}

/// Whether every output of every sample is finite.
fn all_finite(run: &ProtocolRun) -> bool {
    run.result.mass_error.is_finite()
        && run.result.samples.iter().all(|s| {
            s.a.is_finite()
                && [s.piston, s.middle, s.wall].iter().all(|f| {
                    [f.x, f.phi, f.u_s, f.v_s, f.v_f, f.q_f, f.sigma, f.p]
                        .iter()
                        .all(|v| v.is_finite())
                })
        })
}

/// The largest absolute difference after t = 0 of a(t), φ(a, t) and φ(1, t).
fn difference(run: &ProtocolRun, check: &ProtocolRun) -> Result<f64, String> {
    let (x, y) = (&run.result.samples, &check.result.samples);
    if x.len() != y.len() || x.iter().zip(y).any(|(p, q)| p.t != q.t) {
        return Err(format!(
            "the check run's samples ({}) are not those of the run ({})",
            y.len(),
            x.len()
        ));
    }
    let series: [fn(&poroelastic::simulation::model::Sample) -> f64; 3] =
        [|s| s.a, |s| s.piston.phi, |s| s.wall.phi];
    Ok(series
        .iter()
        .map(|f| {
            x.iter()
                .zip(y)
                .filter(|(p, _)| p.t > 0.0)
                .map(|(p, q)| (f(p) - f(q)).abs())
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max))
}

/// The largest absolute difference of a(t), φ(a, t) and φ(1, t) between the table run and
/// the ramp-hold run at the ramp-hold run's sample times after t = 0 (each a sample time of
/// the table run, module documentation).
fn ramp_difference(table: &ProtocolRun, ramp: &ProtocolRun) -> Result<f64, String> {
    let close = 1e-12 * ramp.result.t_end;
    let mut largest = 0.0_f64;
    for q in ramp.result.samples.iter().filter(|q| q.t > 0.0) {
        let p = table
            .result
            .samples
            .iter()
            .find(|p| (p.t - q.t).abs() <= close)
            .ok_or_else(|| {
                format!(
                    "the table run has no sample at the ramp-hold run's t = {}",
                    q.t
                )
            })?;
        for d in [
            p.a - q.a,
            p.piston.phi - q.piston.phi,
            p.wall.phi - q.wall.phi,
        ] {
            largest = largest.max(d.abs());
        }
    }
    Ok(largest)
}

/// The protocol's exact check (module documentation): its name and error, `Ok` within bound.
fn exact_check(case: &Case, run: &ProtocolRun, mass: f64) -> Result<(&'static str, f64), String> {
    let r = &run.result;
    if case.linear_limit() {
        let scale = if case.drainage == Drainage::Both {
            4.0
        } else {
            1.0
        };
        let error = r
            .samples
            .iter()
            .filter(|s| scale * s.t >= 0.02)
            .map(|s| (s.a / r.final_settlement - terzaghi(scale * s.t)).abs())
            .fold(0.0, f64::max);
        let bound = 1.5 * case.amplitude + 2e-5;
        return if error <= bound {
            Ok(("terzaghi", error))
        } else {
            Err(format!(
                "a(t)/a(∞) departs from Terzaghi's curve by {error:.2e} (bound {bound:.2e})"
            ))
        };
    }
    if !r.final_settlement.is_finite() {
        return Ok(("", f64::NAN));
    }
    let last = r.samples.last().map_or(f64::NAN, |s| s.a);
    let a = r.final_settlement;
    let j = 1.0 - a;
    let phi = (case.phi0 - a) / j;
    let o = &run.scenario;
    let bound = (o.rtol * j.max(1.0) + o.atol + mass) / ((1.0 - phi) * (1.0 - phi));
    let error = (last - a).abs();
    if r.at_equilibrium && error <= bound {
        Ok(("settlement", error))
    } else {
        Err(format!(
            "the final settlement {last} differs from the static a(∞) = {a} by {error:.2e} \
             (bound {bound:.2e}; at equilibrium: {})",
            r.at_equilibrium
        ))
    }
}

/// Runs `case` on `grid` and its check; verifies.
fn attempt(
    case: &Case,
    tables: &Path,
    grid: Option<Grid>,
    budget: &Budget,
) -> Result<Verified, (usize, Failure)> {
    let primary = guarded(case, tables, grid, None, budget).map_err(|f| (0, f))?;
    let n = primary.grid.resolution();
    let fail = |f| (n, f);
    if !all_finite(&primary) {
        return Err(fail(Failure::Defect("non-finite output".into())));
    }
    let samples = &primary.result.samples;
    let (phi_min, phi_max) = samples
        .iter()
        .flat_map(|s| [s.piston.phi, s.middle.phi, s.wall.phi])
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !(phi_min > 0.0 && phi_max < 1.0) {
        return Err(fail(Failure::Defect(format!(
            "porosity in [{phi_min}, {phi_max}] outside (0, 1) in a returned result"
        ))));
    }
    let later = samples.iter().filter(|s| s.t > 0.0);
    let mass = later
        .clone()
        .map(|s| s.mass_defect.abs())
        .fold(0.0, f64::max);
    let fluid = samples
        .iter()
        .map(|s| case.phi0 - s.a)
        .fold(f64::INFINITY, f64::min);
    let mass_rel = mass / fluid;
    let truncation = case.control == poroelastic::Control::Stress
        && primary.scenario.formulation == Formulation::Eulerian
        && matches!(primary.grid, Grid::Chebyshev(_));
    let tolerance = if truncation { AGREEMENT_TOL } else { MASS_TOL };
    if !(mass_rel <= tolerance) {
        return Err(fail(Failure::Unverified(format!(
            "mass identity off by {mass_rel:.2e} relative (tolerance {tolerance:e})"
        ))));
    }
    let (mut exact_check, mut exact_error) =
        exact_check(case, &primary, mass).map_err(|m| fail(Failure::Unverified(m)))?;
    let t_end = Some(primary.result.t_end);
    if case.waveform == WaveformKind::Table {
        let ramp_case = Case {
            waveform: WaveformKind::RampHold,
            ..case.clone()
        };
        let ramp =
            guarded(&ramp_case, tables, Some(primary.grid), t_end, budget).map_err(
                |f| match f {
                    Failure::Typed(m, _) => fail(Failure::Unverified(format!(
                        "the ramp-hold run of the table failed: {m}"
                    ))),
                    other => fail(other),
                },
            )?;
        let error = ramp_difference(&primary, &ramp).map_err(|m| fail(Failure::Unverified(m)))?;
        if !(error <= AGREEMENT_TOL) {
            return Err(fail(Failure::Unverified(format!(
                "the table run differs from its ramp-hold run by {error:.2e} (tolerance \
                 {AGREEMENT_TOL:e})"
            ))));
        }
        (exact_check, exact_error) = ("ramp-hold", error);
    }
    let agree = |grid: Grid| -> Result<f64, (usize, Failure)> {
        let check = guarded(case, tables, Some(grid), t_end, budget).map_err(|f| match f {
            Failure::Typed(m, _) => fail(Failure::Unverified(format!(
                "the check run ({}) failed: {m}",
                grid.resolution()
            ))),
            other => fail(other),
        })?;
        difference(&primary, &check).map_err(|m| fail(Failure::Unverified(m)))
    };
    let coarse_grid = super::case::coarse(&primary.grid);
    let mut check_n = coarse_grid.resolution();
    let mut agreement = agree(coarse_grid)?;
    if !(agreement <= AGREEMENT_TOL) {
        let coarse_message = format!(
            "the run differs from the coarse run ({check_n}) by {agreement:.2e} \
             (tolerance {AGREEMENT_TOL:e}): under-resolved"
        );
        let finer = super::case::fine(&primary.grid)
            .ok_or_else(|| fail(Failure::Unverified(coarse_message.clone())))?;
        let fine_agreement = agree(finer)?;
        if !(fine_agreement <= AGREEMENT_TOL) {
            return Err(fail(Failure::Unverified(format!(
                "{coarse_message}; the fine run ({}) by {fine_agreement:.2e}",
                finer.resolution()
            ))));
        }
        check_n = finer.resolution();
        agreement = fine_agreement;
    }
    Ok(Verified {
        n,
        mass_rel,
        phi_min,
        phi_max,
        agreement,
        check_n,
        exact_check,
        exact_error,
        warnings: primary.warnings().len(),
    })
}

/// The corrections of a history case, tried in turn: twice and four times the resolution,
/// within `MAX_N`.
fn finer(grid: &Grid) -> Vec<(Grid, String)> {
    [2, 4]
        .into_iter()
        .map(|k| k * grid.resolution())
        .filter(|&m| m <= poroelastic::defaults::MAX_N)
        .map(|m| match grid {
            Grid::Chebyshev(_) => (Grid::Chebyshev(m), format!("chebyshev n = {m}")),
            _ => (Grid::FiniteVolume(m), format!("finite-volume n = {m}")),
        })
        .collect()
}

/// The run of the history `case` on `grid` alone (no checks), for [`super::confirm`].
pub(super) fn rerun(case: &Case, tables: &Path, grid: Grid, budget: &Budget) -> Rerun {
    match guarded(case, tables, Some(grid), None, budget) {
        Ok(_) => Rerun::Completed,
        Err(Failure::Typed(_, Some(closure))) => Rerun::Closed(closure),
        Err(Failure::Typed(m, None) | Failure::Unverified(m) | Failure::Defect(m)) => {
            Rerun::Failed(m)
        }
    }
}

/// Runs one history case: the defaults, then (if they fail other than by a defect) the
/// corrections.
pub fn run_case(case: &Case, tables: &Path, budget: &Budget) -> Outcome {
    let start = Instant::now();
    let outcome = |class, v: Option<Verified>, n, correction: String, message: String| {
        let v = v.unwrap_or(Verified {
            n,
            mass_rel: f64::NAN,
            phi_min: f64::NAN,
            phi_max: f64::NAN,
            agreement: f64::NAN,
            check_n: 0,
            exact_check: "",
            exact_error: f64::NAN,
            warnings: 0,
        });
        Outcome {
            case: case.clone(),
            class,
            n: v.n,
            correction,
            cycles: 0,
            regime: "history",
            periodic_rms: f64::NAN,
            mass_rel: v.mass_rel,
            phi_min: v.phi_min,
            phi_max: v.phi_max,
            agreement: v.agreement,
            check_n: v.check_n,
            wall_seconds: start.elapsed().as_secs_f64(),
            message,
            exact_check: v.exact_check,
            exact_error: v.exact_error,
            warnings: v.warnings,
            closure: None,
            confirmation: String::new(),
        }
    };
    if case.waveform == WaveformKind::Table {
        let written = mol_io::create_dir(tables).and_then(|()| {
            mol_io::write_atomic(
                &table_path(tables, case),
                super::protocols::table_text(case).as_bytes(),
            )
        });
        if let Err(e) = written {
            let message = format!(
                "the table {} could not be written: {e}",
                table_path(tables, case).display()
            );
            return outcome(Class::Error, None, 0, String::new(), message);
        }
    }
    let default_grid = match scenario(case, tables, None, None) {
        Ok(s) => crate::protocol_run::grid(&s),
        Err(e) => {
            let message = format!("the design produced invalid input: {e}");
            return outcome(Class::Defect, None, 0, String::new(), message);
        }
    };
    let n0 = default_grid.resolution();
    let ended = escalate(
        attempt(case, tables, None, budget),
        n0,
        finer(&default_grid),
        |grid| attempt(case, tables, Some(grid), budget),
        outcome,
    );
    let mut confirmed = super::confirm::confirm(ended, tables, budget);
    confirmed.wall_seconds = start.elapsed().as_secs_f64();
    confirmed
}
