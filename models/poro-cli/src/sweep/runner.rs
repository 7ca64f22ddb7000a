//! Running the pending cases of a sweep in parallel (rayon), each finished case recorded (in
//! the journal, for `poro sweep`) before it counts as done, with progress shown by the console
//! (`crate::console`).
//!
//! A case runs the model exactly as `poro run` does ([`crate::plan::Plan`] and
//! [`crate::run::run`]: a default finite-volume grid is refined after the run when its a
//! posteriori estimate asks for it, and the row's `n` is the grid of the result) but records
//! piston values only (no profiles, no probes), within the wall-clock budget
//! [`crate::plan::DEFAULT_RUN_SECONDS`] per case. A numerical failure of the model is the
//! outcome of that case (an `error` row with the message), not a failure of the sweep.

use super::cases::Case;
use super::csv::row;
use crate::console::Console;
use crate::error::CliError;
use crate::plan::Plan;
use crate::run::{run, RunResult};
use mol_time::Cancel;
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::time::Instant;

/// Runs one case; returns the run, or the message of its failure.
fn simulate(case: &Case, cancel: Option<&Cancel>) -> Result<RunResult, String> {
    let plan = Plan::new(&case.scenario)
        .map_err(|e| e.to_string())?
        .piston_only()
        .with_cancel(cancel.cloned());
    run(&case.scenario, &plan).map_err(|e| match e {
        CliError::Run { explanation, .. } => explanation,
        other => other.to_string(),
    })
}

/// The CSV row of one case, run now; a raised `cancel` flag stops it between steps (its row
/// is then an `error` row saying so, which a front end that cancelled does not keep).
pub fn run_case(case: &Case, cancel: Option<&Cancel>) -> String {
    let start = Instant::now();
    let result = simulate(case, cancel);
    let scenario = result.as_ref().map_or(&case.scenario, |r| &r.scenario);
    row(case.id, scenario, &result, start.elapsed().as_secs_f64())
}

/// Runs `pending` on `jobs` threads (all cores if `None`), handing each row to `record` (the
/// journal of `poro sweep`) as soon as its case is done, before it counts as done; returns
/// their rows by id. `done` cases of `total` were finished before; `console` shows the
/// progress; `cancel` is handed to every case ([`run_case`]). The first failure of `record`
/// ends the run.
pub fn run_cases(
    pending: &[&Case],
    jobs: Option<usize>,
    record: &(dyn Fn(usize, &str) -> std::io::Result<()> + Sync),
    (done, total): (usize, usize),
    console: &dyn Console,
    cancel: Option<&Cancel>,
) -> Result<BTreeMap<usize, String>, CliError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .map_err(|e| CliError::Io(std::io::Error::other(e)))?;
    let bar = console.progress(total as u64, done as u64);
    let rows: Result<Vec<(usize, String)>, std::io::Error> = pool.install(|| {
        pending
            .par_iter()
            .map(|case| {
                let line = run_case(case, cancel);
                record(case.id, &line)?;
                bar.advance();
                Ok((case.id, line))
            })
            .collect()
    });
    bar.finish();
    Ok(rows?.into_iter().collect())
}
