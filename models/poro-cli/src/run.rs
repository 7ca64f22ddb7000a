//! A run of a planned scenario, verified and refined (the third and fourth steps of parse →
//! scenario → plan → run → write): the model runs the plan, a default finite-volume grid is
//! checked a posteriori and rerun once on the refined grid when the check asks for it
//! (`crate::refine`), and a failure comes back as [`CliError::Run`] with the typed error and
//! what to change (`poroelastic::diagnosis::explain_failure`, which may ask a second
//! integrator within the wall-clock budget left).

use crate::error::CliError;
use crate::error_estimate::ErrorEstimate;
use crate::plan::Plan;
use crate::refine::{run_checked, Refinement};
use crate::scenario::Scenario;
use poroelastic::diagnosis::warnings::{run_warnings, Warning};
use poroelastic::simulation::{self, Grid};

/// A completed run.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// The scenario as run (`n` is the resolution of the result).
    pub scenario: Scenario,
    /// The grid of the result.
    pub grid: Grid,
    /// The first run's grid and estimate when the a posteriori check refined it.
    pub refinement: Option<Refinement>,
    /// What the model computed.
    pub model: simulation::RunResult,
    /// The a posteriori error estimate of a `--target-error` run (`crate::error_estimate`).
    pub error_estimate: Option<ErrorEstimate>,
}

/// Runs `plan` (made from `scenario`).
pub fn run(scenario: &Scenario, plan: &Plan) -> Result<RunResult, CliError> {
    let (model, refinement) = run_checked(plan).map_err(|failed| CliError::Run {
        explanation: failed.explain(plan.constitutive),
        error: failed.error,
    })?;
    let grid = refinement.as_ref().map_or(plan.settings.grid, |r| r.to);
    Ok(RunResult {
        scenario: Scenario {
            n: grid.resolution(),
            ..scenario.clone()
        },
        grid,
        refinement,
        model,
        error_estimate: None,
    })
}

impl RunResult {
    /// The warnings of the result (`poroelastic::diagnosis::warnings`): values outside the
    /// admissible range of the laws, a linearised run outside its regime.
    pub fn warnings(&self) -> Vec<Warning> {
        run_warnings(&self.model, self.scenario.formulation, self.scenario.phi0)
    }
}
