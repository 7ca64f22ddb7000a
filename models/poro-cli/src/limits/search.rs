//! The largest admissible amplitude at one period, by bisection and by continuation.
//!
//! For the scenario's φ0, laws and numerics at period T:
//!
//! - **from rest**, `A_rest`: the largest A for which `poro run` (full amplitude from rest,
//!   until periodic) keeps φ > 0. A run that breaks down (`poroelastic::simulation::is_breakdown`:
//!   the porosity leaving (0, 1), or the step size collapsing as it does) is above the limit.
//!   Bisection in log A: starting at φ0/2, halved until a run succeeds, then the geometric mean
//!   of the bracket `[lo, hi]` (lo succeeds, hi fails; A = φ0 is inadmissible by definition)
//!   until `hi/lo ≤ 1 + resolution`. `A_rest = lo`. A start from rest breaks down in the first
//!   compression, so larger A only make it worse: the bracket is a bracket.
//! - **periodic**, `A_periodic`: the largest A up to which the branch of periodic states with
//!   φ > 0 is followed by continuation in the amplitude
//!   (`poroelastic::simulation::continue_in_amplitude`: shooting from the periodic state of the
//!   previous amplitude) from `A_rest/(1 + resolution)`, with its smallest relative step equal to
//!   `resolution`. A periodic state at `A_rest` exists (the run from rest reached it), so
//!   `A_periodic ≥ A_rest`.

use crate::error::CliError;
use crate::plan::Plan;
use crate::refine::run_once;
use crate::scenario::{PiNumber, Scenario, ScenarioFile};
use poroelastic::simulation::{continue_in_amplitude, is_breakdown, ContinuationSettings};
use std::time::Instant;

/// The relative resolution of both limits (1 %).
pub const RESOLUTION: f64 = 0.01;

/// Smallest amplitude tried from rest: below it the search gives up (no admissible amplitude).
pub const SMALLEST_AMPLITUDE: f64 = 1e-6;

/// The limits at one period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    /// The period T.
    pub period: f64,
    /// The largest amplitude a run from rest survives (bisection to [`RESOLUTION`]).
    pub a_max_from_rest: f64,
    /// The smallest amplitude found to break down from rest.
    pub a_fail_from_rest: f64,
    /// The largest amplitude with a periodic state reached by continuation.
    pub a_max_periodic: f64,
    /// The lowest piston porosity of the periodic cycle at `a_max_periodic`.
    pub phi_min_periodic: f64,
    /// Runs (from rest) and continuation steps spent.
    pub runs: usize,
}

/// The scenario `file` at amplitude `a` and period `t`, running until periodic.
pub fn scenario_at(file: &ScenarioFile, a: f64, t: f64) -> Result<Scenario, CliError> {
    Ok(file
        .clone()
        .overridden_by(ScenarioFile {
            amplitude: Some(a),
            period: Some(PiNumber::Number(t)),
            cycles: Some(0),
            ..ScenarioFile::default()
        })
        .resolve()?)
}

/// One search: the scenario file, and the wall-clock budget of the whole search (every run
/// gets what is left of it; `None`: each run has the default budget of `poro run`).
#[derive(Debug, Clone)]
pub struct Search<'a> {
    /// φ0, laws and numerics.
    pub file: &'a ScenarioFile,
    /// Seconds for the whole search.
    pub budget: Option<f64>,
    started: Instant,
}

impl<'a> Search<'a> {
    /// A search of `file` within `budget` seconds (`None`: no overall budget).
    pub fn new(file: &'a ScenarioFile, budget: Option<f64>) -> Self {
        Self {
            file,
            budget,
            started: Instant::now(),
        }
    }

    /// The plan of a run at (a, t), with what is left of the budget.
    fn plan(&self, a: f64, t: f64) -> Result<Plan, CliError> {
        let plan = Plan::new(&scenario_at(self.file, a, t)?)?;
        Ok(match self.budget {
            Some(b) => {
                let left = b - self.started.elapsed().as_secs_f64();
                plan.with_max_seconds(Some(left.max(f64::MIN_POSITIVE)))
            }
            None => plan,
        })
    }

    /// Whether `poro run` at (a, t) from rest keeps φ > 0 (`Ok(false)`: it breaks down; any
    /// other failure, the budget's included, is an error).
    pub fn survives_from_rest(&self, a: f64, t: f64) -> Result<bool, CliError> {
        let plan = self.plan(a, t)?;
        match run_once(&plan.settings, plan.constitutive, 0) {
            Ok(result) => Ok(result.converged),
            Err(failed) if is_breakdown(&failed.error) => Ok(false),
            Err(failed) => Err(CliError::Run {
                explanation: failed.error.to_string(),
                error: failed.error,
            }),
        }
    }

    /// The bracket `(lo, hi, runs)` of the largest amplitude a run from rest survives at `t`.
    pub fn from_rest_bracket(&self, t: f64) -> Result<(f64, f64, usize), CliError> {
        let phi0 = scenario_at(self.file, SMALLEST_AMPLITUDE, t)?.phi0;
        let mut hi = phi0;
        let mut lo: Option<f64> = None;
        let mut runs = 0;
        loop {
            let a = match lo {
                None => 0.5 * hi,
                Some(lo) if hi / lo <= 1.0 + RESOLUTION => return Ok((lo, hi, runs)),
                Some(lo) => (lo * hi).sqrt(),
            };
            if a < SMALLEST_AMPLITUDE {
                return Err(CliError::out_of_range(
                    "amplitude",
                    a,
                    format!(
                        "an amplitude above {SMALLEST_AMPLITUDE:e} that a run from rest \
                         survives at T = {t:e}"
                    ),
                ));
            }
            runs += 1;
            if self.survives_from_rest(a, t)? {
                lo = Some(a);
            } else {
                hi = a;
            }
        }
    }

    /// Both limits at period `t` (module documentation).
    pub fn limit_at(&self, t: f64) -> Result<Limit, CliError> {
        let (lo, hi, runs) = self.from_rest_bracket(t)?;
        let plan = self.plan(lo, t)?;
        let phi0 = plan.settings.parameters.phi0();
        let target = phi0 * (1.0 - RESOLUTION);
        let cont = ContinuationSettings {
            min_step: RESOLUTION,
            ..ContinuationSettings::starting_at(lo / (1.0 + RESOLUTION))
        };
        let found = continue_in_amplitude(plan.constitutive, &plan.settings, target, &cont)
            .map_err(|error| CliError::Run {
                explanation: format!("continuation in the amplitude at T = {t:e}: {error}"),
                error,
            })?;
        let phi_min = found
            .result
            .samples
            .iter()
            .map(|s| s.piston.phi)
            .fold(f64::INFINITY, f64::min);
        Ok(Limit {
            period: t,
            a_max_from_rest: lo,
            a_fail_from_rest: hi,
            a_max_periodic: found.reached.max(lo),
            phi_min_periodic: phi_min,
            runs: runs + found.steps.len(),
        })
    }
}

/// Both limits at period `t` for `file`, without an overall budget.
pub fn limit_at(file: &ScenarioFile, t: f64) -> Result<Limit, CliError> {
    Search::new(file, None).limit_at(t)
}
