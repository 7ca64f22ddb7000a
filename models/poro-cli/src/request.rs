//! What `poro run` is asked, as one value every front end builds alike: the keys of a scenario
//! file (or none), the options given over it, an accuracy target and a wall-clock budget.
//! [`RunRequest::run`] is the parse → scenario → plan → run of `poro run` without the writing:
//! the command line writes the result (`crate::output`, `crate::commands::run`), the Python
//! bindings return it as arrays (and may cancel it from another thread).
//!
//! The order of the steps, and so which error a request with several faults reports, is that
//! of `poro run`: the merged scenario is resolved and validated, `--target-error` picks its
//! first configuration (`crate::target_error`), then the plan is made with the budget; with
//! `--target-error` the run is refined until its estimated error meets the target
//! (`crate::error_estimate`).

use crate::console::Console;
use crate::error::CliError;
use crate::error_estimate::run_to_target;
use crate::limits::quote::with_limits;
use crate::plan::{run_seconds, Plan};
use crate::run::{run, RunResult};
use crate::scenario::{Scenario, ScenarioFile};
use crate::target_error;
use mol_time::Cancel;

/// A `poro run` before it runs.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunRequest {
    /// The keys of the scenario file (none set without a file).
    pub file: ScenarioFile,
    /// The options given explicitly (on the command line, or as keyword arguments): they
    /// override the file, and the configuration `target_error` picks.
    pub options: ScenarioFile,
    /// `--target-error E`: the cheapest measured configuration with RMS error of φ(a, t) ≤ E.
    pub target_error: Option<f64>,
    /// `--max-seconds S`: the wall-clock budget (default `crate::plan::DEFAULT_RUN_SECONDS`).
    pub max_seconds: Option<f64>,
    /// A flag another thread may raise to stop the run between steps (a front end that heard
    /// Ctrl-C); the run then fails with `mol_time::SolverError::Cancelled`.
    pub cancel: Option<Cancel>,
}

impl RunRequest {
    /// The scenario as given: the options over the file, resolved (before any pick of
    /// `--target-error`).
    pub fn resolved(&self) -> Result<Scenario, CliError> {
        Ok(self
            .file
            .clone()
            .overridden_by(self.options.clone())
            .resolve()?)
    }

    /// The scenario: the options over the file, resolved, then the target error's pick.
    pub fn scenario(&self, console: &dyn Console) -> Result<Scenario, CliError> {
        let scenario = self.resolved()?;
        match self.target_error {
            Some(target) => target_error::apply(target, &scenario, &self.options, console),
            None => Ok(scenario),
        }
    }

    /// The plan of `scenario` with this request's wall-clock budget and cancellation flag.
    pub fn plan(&self, scenario: &Scenario) -> Result<Plan, CliError> {
        Ok(Plan::new(scenario)?
            .with_max_seconds(Some(run_seconds(self.max_seconds)?))
            .with_cancel(self.cancel.clone()))
    }

    /// Resolves, plans and runs the request (with `--target-error`, refined until the estimated
    /// error meets it: [`run_to_target`]); `console` hears what was picked and estimated. A
    /// breakdown (the pores closing) quotes the admissible amplitudes of its period
    /// ([`with_limits`]).
    pub fn run(&self, console: &dyn Console) -> Result<RunResult, CliError> {
        let scenario = self.scenario(console)?;
        if !scenario.protocol.is_periodic() {
            return Err(CliError::out_of_range(
                "waveform",
                scenario.protocol.waveform.name(),
                "the periodic sine under displacement control, without offset or t_end, for a \
                 run to the periodic regime (`poro run` runs the other protocols and writes \
                 history.csv: crate::protocol_run)",
            ));
        }
        let result = match self.target_error {
            Some(target) => {
                let seconds = run_seconds(self.max_seconds)?;
                run_to_target(target, &scenario, seconds, self.cancel.as_ref(), console)
            }
            None => run(&scenario, &self.plan(&scenario)?),
        };
        result.map_err(|e| with_limits(e, &scenario))
    }
}
