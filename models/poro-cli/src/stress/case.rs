//! One case of the stability map: run it with `poro run`'s defaults, verify the result, and
//! when the defaults fail try the suggested correction.
//!
//! A result is **verified** when, on the last cycle,
//! - every output is finite and the porosity lies in (0, 1) at the piston, mid-layer and wall
//!   at every sample and on the 11 × 101 profile grid;
//! - the mass identity ∫φ dx = φ0 − a(t) holds to [`MASS_TOL`] relative to φ0 − A (the state
//!   is integrated in the deviation from the exact total, so only round-off remains);
//! - the periodic regime is reached (cycle-to-cycle RMS below the default tolerance, or at the
//!   integrator's noise floor, `mol_time::cycles`), by `poro run`'s default
//!   `periodic = auto`: integration from rest for short transients, Newton–Krylov shooting
//!   when the transient is estimated to exceed 10 cycles (T ≲ 0.06π); column `regime`
//!   (`transient`, `shooting` or `noise-floor`);
//! - a second run at a coarser resolution (2/3 of the Chebyshev degree, half the cells) agrees
//!   in φ(a, t) over the last cycle to [`AGREEMENT_TOL`] RMS relative, or, where it does not,
//!   a finer one (1.5 × the degree, twice the cells) does. Both runs are periodic and compared
//!   at equal phase. With monotone convergence the default's error is below the coarse
//!   difference, and about the fine difference (the fine run's own error is smaller); the fine
//!   check is needed under spectral convergence, where the coarse run's error can be 40× the
//!   default's. Column `check_n` names the resolution that verified.
//!
//! The defaults are `poro run`'s, including the a posteriori check of a default finite-volume
//! grid (`crate::refine`): the verified run and column `n` are those of the refined grid when
//! the check refined it.
//!
//! Outcomes: `pass` (defaults verified), `corrected` (defaults failed, the correction of
//! [`corrections`] verified), `error` (a typed error, with the advice of
//! `poroelastic::diagnosis::explain_failure`), and `defect` for what must never happen: a panic,
//! a non-finite output or a porosity outside (0, 1) in a result the model returned.

pub use super::confirm::Closure;
use super::confirm::Rerun;
use super::design::Case;
use crate::plan::Plan;
use crate::refine::run_checked;
use crate::scenario::{PiNumber, Scenario, ScenarioError, ScenarioFile};
use mol_core::metrics::rms_relative;
use mol_time::cycles::CycleStop;
use poroelastic::diagnosis::not_periodic_advice;
use poroelastic::diagnosis::warnings::run_warnings;
use poroelastic::simulation::{Grid, RunResult, RunSettings};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::Instant;

/// Mass identity, relative to φ0 − A: round-off of sums over ≤ 400 nodes accumulated over the
/// steps (measured ≤ 1e-13 on the map).
pub const MASS_TOL: f64 = 1e-10;
/// Agreement of φ(a, t) between the default and the coarse resolution. The default target is
/// 1e-6 (`docs/model-defaults.md`); the coarse run (2/3 of the degree, half the cells: second
/// order, 4× the error) is allowed ten times that.
pub const AGREEMENT_TOL: f64 = 1e-5;

/// Budgets of one run.
#[derive(Debug, Clone, Copy)]
pub struct Budget {
    /// Cycle budget when integrating until periodic (period integrations when shooting).
    pub max_cycles: usize,
    /// Integrator steps (accepted + rejected) per run.
    pub max_steps: usize,
    /// Wall-clock seconds per run (`RunSettings::max_seconds`; `None`: unlimited).
    pub max_seconds: Option<f64>,
}

/// How a case ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Class {
    /// The defaults verified.
    Pass,
    /// The defaults failed; the correction verified.
    Corrected,
    /// A typed error (with advice).
    Error,
    /// Returned results that fail a check (mass, agreement) even after the correction.
    Unverified,
    /// A panic, a non-finite output or a porosity outside (0, 1) in a returned result.
    Defect,
}

impl Class {
    /// The name in `stress.csv`.
    pub fn name(self) -> &'static str {
        match self {
            Class::Pass => "pass",
            Class::Corrected => "corrected",
            Class::Error => "error",
            Class::Unverified => "unverified",
            Class::Defect => "defect",
        }
    }
}

/// The outcome of a case, with its verification numbers.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The case.
    pub case: Case,
    /// How it ended.
    pub class: Class,
    /// The resolution of the verified (or last failed) run.
    pub n: usize,
    /// The correction applied (empty unless corrected).
    pub correction: String,
    /// Cycles integrated (period integrations when shooting).
    pub cycles: usize,
    /// `transient`, `shooting` or `noise-floor`.
    pub regime: &'static str,
    /// Last cycle-to-cycle RMS relative difference.
    pub periodic_rms: f64,
    /// Mass error relative to φ0 − A.
    pub mass_rel: f64,
    /// Smallest porosity of the result.
    pub phi_min: f64,
    /// Largest porosity of the result.
    pub phi_max: f64,
    /// RMS relative difference of φ(a, t) to the check run (coarse, or fine when the coarse
    /// one disagrees).
    pub agreement: f64,
    /// Resolution of that check run (0 when nothing was verified).
    pub check_n: usize,
    /// Wall-clock time of the case.
    pub wall_seconds: f64,
    /// The typed error and advice (errors), or why the defaults were not verified (corrected).
    pub message: String,
    /// The protocol's exact check (`settlement`, `terzaghi`; empty for none).
    pub exact_check: &'static str,
    /// Its error (NaN for none).
    pub exact_error: f64,
    /// Warnings of the verified run (`poroelastic::diagnosis::warnings`; 0 when none ran).
    pub warnings: usize,
    /// Where the error says the pores close: when, and on which grid.
    pub closure: Option<Closure>,
    /// The second integrator's run of a closure ([`super::confirm`]; empty for none).
    pub confirmation: String,
}

/// A verified run's numbers.
struct Verified {
    n: usize,
    cycles: usize,
    regime: &'static str,
    periodic_rms: f64,
    mass_rel: f64,
    phi_min: f64,
    phi_max: f64,
    agreement: f64,
    check_n: usize,
    warnings: usize,
}

/// Why a run was not verified.
pub(super) enum Failure {
    /// The model returned a typed error (message with advice), and where it says that the
    /// pores close, when and on which grid.
    Typed(String, Option<Closure>),
    /// The run returned but a check failed (the message gives the numbers).
    Unverified(String),
    /// Panic, NaN or porosity outside (0, 1) in a returned result.
    Defect(String),
}

/// The scenario of a case; an invalid one is a defect of the design (it is reported, not run).
pub(super) fn scenario(case: &Case) -> Result<Scenario, ScenarioError> {
    ScenarioFile {
        phi0: Some(case.phi0),
        amplitude: Some(case.amplitude),
        period: Some(PiNumber::Number(case.period())),
        elasticity: Some(case.elasticity),
        permeability: Some(case.permeability),
        discretisation: Some(case.discretisation),
        integrator: Some(case.integrator),
        drainage: Some(case.drainage),
        formulation: case.formulation,
        ..ScenarioFile::default()
    }
    .resolve()
}

/// The coarse grid of the agreement check.
pub(super) fn coarse(grid: &Grid) -> Grid {
    match *grid {
        Grid::Chebyshev(n) => Grid::Chebyshev((2 * n).div_ceil(3)),
        Grid::FiniteVolume(n) => Grid::FiniteVolume(n / 2),
        Grid::FiniteVolumeClustered(n, beta) => Grid::FiniteVolumeClustered(n / 2, beta),
    }
}

/// The fine grid of the agreement check, when the coarse one disagrees: 1.5 × the Chebyshev
/// degree, twice the cells (none beyond `MAX_N`).
pub(super) fn fine(grid: &Grid) -> Option<Grid> {
    let max = poroelastic::defaults::MAX_N;
    let finer = match *grid {
        Grid::Chebyshev(n) => Grid::Chebyshev(3 * n / 2),
        Grid::FiniteVolume(n) => Grid::FiniteVolume(2 * n),
        Grid::FiniteVolumeClustered(n, beta) => Grid::FiniteVolumeClustered(2 * n, beta),
    };
    (finer.resolution() <= max).then_some(finer)
}

/// The corrections tried in turn when the defaults fail: twice the Chebyshev degree; for
/// finite volumes twice the cells clustered with β = 3 (at most `MAX_N`; none when the default
/// is already `MAX_N` cells with β = 3).
pub fn corrections(grid: &Grid) -> Vec<(Grid, String)> {
    let max = poroelastic::defaults::MAX_N;
    match *grid {
        Grid::Chebyshev(n) => {
            let m = (2 * n).min(max);
            vec![(Grid::Chebyshev(m), format!("chebyshev n = {m}"))]
        }
        Grid::FiniteVolume(n) | Grid::FiniteVolumeClustered(n, _) => {
            let m = (2 * n).min(max);
            let finer = Grid::FiniteVolumeClustered(m, 3.0);
            if finer == *grid {
                Vec::new()
            } else {
                vec![(finer, format!("finite-volume clustered β = 3, n = {m}"))]
            }
        }
    }
}

/// Runs `plan` (with the a posteriori finite-volume check of `crate::refine` when
/// `plan.refine`), catching panics; returns the result and the grid it was computed on.
fn guarded(plan: &Plan) -> Result<(RunResult, Grid), Failure> {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        run_checked(plan)
            .map(|(r, refinement)| (r, refinement.map_or(plan.settings.grid, |x| x.to)))
            .map_err(|failed| {
                let message = failed.explain(plan.constitutive);
                let closure = Closure::of(&failed.error, &message, failed.settings.grid);
                (message, closure)
            })
    }));
    match outcome {
        Ok(Ok(result)) => Ok(result),
        Ok(Err((message, closure))) => Err(Failure::Typed(message, closure)),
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

/// Porosities of a result (piston, middle, wall at every sample; the profile grid).
fn porosities(result: &RunResult) -> impl Iterator<Item = f64> + '_ {
    let samples = result
        .samples
        .iter()
        .flat_map(|s| [s.piston.phi, s.middle.phi, s.wall.phi]);
    let profiles = result
        .profiles
        .iter()
        .flat_map(|p| p.points.iter().map(|q| q.phi));
    samples.chain(profiles)
}

fn all_finite(result: &RunResult) -> bool {
    let e = &result.extremes;
    let ranges = [
        e.dphi_piston,
        e.qf_piston,
        e.sigma_piston,
        e.dphi_right,
        e.qf_mid,
        e.sigma_right,
    ];
    ranges
        .iter()
        .all(|r| r.min.is_finite() && r.max.is_finite())
        && result.energy.work_per_cycle.is_finite()
        && result.energy.dissipation_per_cycle.is_finite()
        && result.mass_error.is_finite()
        && result.profiles.iter().all(|p| {
            p.points.iter().all(|q| {
                [q.x, q.phi, q.u_s, q.v_s, q.v_f, q.q_f, q.sigma, q.p]
                    .iter()
                    .all(|v| v.is_finite())
            })
        })
}

fn piston_series(result: &RunResult) -> Vec<f64> {
    result.samples.iter().map(|s| s.piston.phi).collect()
}

/// Runs `grid` and its coarse check; verifies.
fn attempt(
    case: &Case,
    scenario: &Scenario,
    grid: Grid,
    budget: &Budget,
    refine: bool,
) -> Result<Verified, (usize, Failure)> {
    let fail = |f| (grid.resolution(), f);
    let mut base = Plan::new(scenario).map_err(|e| fail(Failure::Typed(e.to_string(), None)))?;
    base.settings.options.max_steps = budget.max_steps;
    base.settings.max_seconds = budget.max_seconds;
    base.settings.stop = CycleStop::Periodic {
        tolerance: scenario.periodic_tol,
        max_cycles: budget.max_cycles,
    };
    let on = |grid: Grid, refine: bool| Plan {
        settings: RunSettings {
            grid,
            ..base.settings.clone()
        },
        refine,
        ..base.clone()
    };
    let (primary, grid) = guarded(&on(grid, refine)).map_err(fail)?;
    let n = grid.resolution();
    let fail = |f| (n, f);
    if !all_finite(&primary) {
        return Err(fail(Failure::Defect("non-finite output".into())));
    }
    let (phi_min, phi_max) = porosities(&primary)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !(phi_min > 0.0 && phi_max < 1.0) {
        return Err(fail(Failure::Defect(format!(
            "porosity in [{phi_min}, {phi_max}] outside (0, 1) in a returned result"
        ))));
    }
    let mass_rel = primary.mass_error / (case.phi0 - case.amplitude);
    if !(mass_rel <= MASS_TOL) {
        return Err(fail(Failure::Unverified(format!(
            "mass identity off by {mass_rel:.2e} relative (tolerance {MASS_TOL:e})"
        ))));
    }
    if !primary.converged {
        return Err(fail(Failure::Typed(
            not_periodic_advice(
                primary.cycles,
                primary.periodic_rms,
                scenario.periodic_tol,
                scenario.period,
            ),
            None,
        )));
    }
    let agree = |grid: Grid| -> Result<f64, (usize, Failure)> {
        let (check, _) = guarded(&on(grid, false)).map_err(|f| match f {
            Failure::Typed(m, _) => fail(Failure::Unverified(format!(
                "the check run ({}) failed: {m}",
                grid.resolution()
            ))),
            other => fail(other),
        })?;
        rms_relative(&piston_series(&primary), &piston_series(&check)).map_err(|e| {
            fail(Failure::Unverified(format!(
                "φ(a, t) of the check run ({}) cannot be compared: {e}",
                grid.resolution()
            )))
        })
    };
    let coarse_grid = coarse(&grid);
    let mut check_n = coarse_grid.resolution();
    let mut agreement = agree(coarse_grid)?;
    if !(agreement <= AGREEMENT_TOL) {
        // The coarse run's own error can exceed the tolerance while the default's does not
        // (spectral convergence: degree 32 vs 48 differ by 2.1e-5 where 48 is within 4.7e-7 of
        // degree 128); a finer run's difference bounds the default's error directly.
        let coarse_message = format!(
            "φ(a, t) differs from the coarse run ({check_n}) by {agreement:.2e} RMS relative \
             (tolerance {AGREEMENT_TOL:e}): under-resolved"
        );
        let finer = fine(&grid).ok_or_else(|| fail(Failure::Unverified(coarse_message.clone())))?;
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
        cycles: primary.cycles,
        regime: if primary.noise_floor {
            "noise-floor"
        } else {
            primary.periodic.method.name()
        },
        periodic_rms: primary.periodic_rms,
        mass_rel,
        phi_min,
        phi_max,
        agreement,
        check_n,
        warnings: run_warnings(&primary, scenario.formulation, scenario.phi0).len(),
    })
}

/// The run of the periodic `case` on `grid` alone (no checks), for [`super::confirm`].
pub(super) fn rerun(case: &Case, grid: Grid, budget: &Budget) -> Rerun {
    let plan = match scenario(case).map(|s| (Plan::new(&s), s)) {
        Ok((Ok(plan), s)) => Plan {
            settings: RunSettings {
                grid,
                max_seconds: budget.max_seconds,
                stop: CycleStop::Periodic {
                    tolerance: s.periodic_tol,
                    max_cycles: budget.max_cycles,
                },
                ..plan.settings.clone()
            },
            refine: false,
            ..plan
        },
        Ok((Err(e), _)) => return Rerun::Failed(e.to_string()),
        Err(e) => return Rerun::Failed(e.to_string()),
    };
    let mut plan = plan;
    plan.settings.options.max_steps = budget.max_steps;
    match guarded(&plan) {
        Ok(_) => Rerun::Completed,
        Err(Failure::Typed(_, Some(closure))) => Rerun::Closed(closure),
        Err(Failure::Typed(m, None) | Failure::Unverified(m) | Failure::Defect(m)) => {
            Rerun::Failed(m)
        }
    }
}

/// Runs one case: the defaults, then (if they fail other than by a defect) the correction; a
/// history case by `super::history`.
pub fn run_case(case: &Case, tables: &std::path::Path, budget: &Budget) -> Outcome {
    if !case.is_periodic() {
        return super::history::run_case(case, tables, budget);
    }
    let start = Instant::now();
    let outcome = |class, v: Option<Verified>, n, correction: String, message: String| {
        let v = v.unwrap_or(Verified {
            n,
            cycles: 0,
            regime: "",
            periodic_rms: f64::NAN,
            mass_rel: f64::NAN,
            phi_min: f64::NAN,
            phi_max: f64::NAN,
            agreement: f64::NAN,
            check_n: 0,
            warnings: 0,
        });
        Outcome {
            case: case.clone(),
            class,
            n: v.n,
            correction,
            cycles: v.cycles,
            regime: v.regime,
            periodic_rms: v.periodic_rms,
            mass_rel: v.mass_rel,
            phi_min: v.phi_min,
            phi_max: v.phi_max,
            agreement: v.agreement,
            check_n: v.check_n,
            wall_seconds: start.elapsed().as_secs_f64(),
            message,
            exact_check: "",
            exact_error: f64::NAN,
            warnings: v.warnings,
            closure: None,
            confirmation: String::new(),
        }
    };
    let scenario = match scenario(case) {
        Ok(s) => s,
        Err(e) => {
            let message = format!("the design produced invalid input: {e}");
            return outcome(Class::Defect, None, 0, String::new(), message);
        }
    };
    // `poro run`'s grid for these inputs (clustered finite volumes at short periods).
    let default_grid = match Plan::new(&scenario) {
        Ok(plan) => plan.settings.grid,
        Err(e) => return outcome(Class::Error, None, scenario.n, String::new(), e.to_string()),
    };
    let n0 = default_grid.resolution();
    let first = attempt(case, &scenario, default_grid, budget, scenario.n_default);
    let ended = escalate(
        first,
        n0,
        corrections(&default_grid),
        |grid| attempt(case, &scenario, grid, budget, false),
        outcome,
    );
    let mut confirmed = super::confirm::confirm(ended, tables, budget);
    confirmed.wall_seconds = start.elapsed().as_secs_f64();
    confirmed
}

/// How a case ends from its first attempt `first` on the default grid of `n0` (cells or
/// degree): passed; else the first of the `finer` grids (with their names) whose attempt
/// passes, `Corrected`; else the failure that answers: a defect at once, a typed error of a
/// finer grid when the defaults were unverified, a typed error of the defaults when the finer
/// grids fail too. `outcome` makes the record (class, numbers, n, correction, message).
pub(super) fn escalate<V, G>(
    first: Result<V, (usize, Failure)>,
    n0: usize,
    finer: impl IntoIterator<Item = (G, String)>,
    mut attempt: impl FnMut(G) -> Result<V, (usize, Failure)>,
    mut outcome: impl FnMut(Class, Option<V>, usize, String, String) -> Outcome,
) -> Outcome {
    let first = match first {
        Ok(v) => return outcome(Class::Pass, Some(v), 0, String::new(), String::new()),
        Err((n, Failure::Defect(m))) => return outcome(Class::Defect, None, n, String::new(), m),
        Err((_, f)) => f,
    };
    let first_message = match &first {
        Failure::Typed(m, _) | Failure::Unverified(m) | Failure::Defect(m) => m.clone(),
    };
    let mut last = first;
    for (grid, name) in finer {
        match attempt(grid) {
            Ok(v) => return outcome(Class::Corrected, Some(v), 0, name, first_message),
            Err((n, Failure::Defect(m))) => return outcome(Class::Defect, None, n, name, m),
            Err((_, Failure::Typed(m, closure))) => {
                if !matches!(last, Failure::Typed(..)) {
                    last = Failure::Typed(format!("with {name}: {m}"), closure);
                }
            }
            Err((_, Failure::Unverified(m))) => {
                if let Failure::Unverified(_) = last {
                    last = Failure::Unverified(format!("{first_message}; with {name}: {m}"));
                }
            }
        }
    }
    match last {
        Failure::Typed(m, closure) => Outcome {
            closure,
            ..outcome(Class::Error, None, n0, String::new(), m)
        },
        Failure::Unverified(m) => outcome(Class::Unverified, None, n0, String::new(), m),
        Failure::Defect(m) => outcome(Class::Defect, None, n0, String::new(), m),
    }
}
