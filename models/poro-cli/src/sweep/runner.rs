//! Running the pending cases of a sweep in parallel (rayon), each finished case journalled
//! before it counts as done, with a progress bar on a terminal (indicatif).
//!
//! A case runs the model exactly as `poro run` does ([`crate::run::settings`] and
//! [`crate::refine::run_checked`]: a default finite-volume grid is refined after the run when
//! its a posteriori estimate asks for it, and the row's `n` is the grid of the result) but
//! records piston values only (no profiles, no probes), within the wall-clock budget
//! [`crate::args::DEFAULT_RUN_SECONDS`] per case.
//! A numerical failure of the model is the outcome of that case (an `error` row with the
//! message), not a failure of the sweep.

use super::cases::Case;
use super::csv::row;
use super::journal::Journal;
use crate::CliError;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use poroelastic::simulation::{Outputs, RunResult};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::time::Instant;

/// Runs one case; returns the result and its resolution, or the message of its failure.
fn simulate(case: &Case) -> Result<(RunResult, usize), String> {
    let (mut settings, constitutive) =
        crate::run::settings(&case.scenario).map_err(|e| e.to_string())?;
    settings.outputs = Outputs {
        profiles: false,
        profile_points: 0,
        probes: Vec::new(),
    };
    settings.max_seconds = Some(crate::args::DEFAULT_RUN_SECONDS);
    let (result, refinement) = crate::refine::run_checked(&case.scenario, &settings, constitutive)
        .map_err(|failed| failed.explain(constitutive))?;
    let n = refinement.map_or(settings.grid, |r| r.to).resolution();
    Ok((result, n))
}

/// The CSV row of one case, run now.
pub fn run_case(case: &Case) -> String {
    let start = Instant::now();
    let (result, scenario) = match simulate(case) {
        Ok((result, n)) => (
            Ok(result),
            crate::scenario::Scenario {
                n,
                ..case.scenario.clone()
            },
        ),
        Err(e) => (Err(e), case.scenario.clone()),
    };
    row(case.id, &scenario, &result, start.elapsed().as_secs_f64())
}

/// Runs `pending` on `jobs` threads (all cores if `None`), appending each row to `journal` as
/// soon as its case is done; returns their rows by id. `done` cases of `total` were finished
/// before.
pub fn run_pending(
    pending: &[&Case],
    jobs: Option<usize>,
    journal: &Journal,
    done: usize,
    total: usize,
) -> Result<BTreeMap<usize, String>, CliError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.unwrap_or(0))
        .build()
        .map_err(|e| CliError::Io(std::io::Error::other(e)))?;
    let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {elapsed} elapsed, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_position(done as u64);
    let rows: Result<Vec<(usize, String)>, std::io::Error> = pool.install(|| {
        pending
            .par_iter()
            .map(|case| {
                let line = run_case(case);
                journal.append(case.id, &line)?;
                bar.inc(1);
                Ok((case.id, line))
            })
            .collect()
    });
    bar.finish_and_clear();
    Ok(rows?.into_iter().collect())
}
