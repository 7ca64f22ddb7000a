//! # mol-benches: shared pieces of the benchmarks
//!
//! [`run_reference`] integrates a [`ReferenceProblem`] with a [`Method`] at a tolerance and
//! returns the scaled error at the end time together with the statistics; the criterion
//! benches and the work-precision listing (`src/bin/work_precision.rs`) both use it, so they
//! measure exactly the same computation.

use mol_problems::{scaled_error, ReferenceProblem};
use mol_time::{Method, Options, OutputSpec, SolverError, Stats};

/// Tolerances used for a reference problem at a given `rtol`: `atol = rtol · atol_factor`.
pub fn options_for(rtol: f64, atol_factor: f64) -> Options {
    Options::with_tolerances(rtol, rtol * atol_factor)
}

/// Result of one run.
#[derive(Debug, Clone, Copy)]
pub struct RunResult {
    /// Scaled error at the end time (1 = at tolerance), measured with the run's rtol and atol.
    pub scaled_error: f64,
    /// Maximum relative error over components whose reference is above `1e-12`.
    pub max_relative_error: f64,
    /// Statistics.
    pub stats: Stats,
}

/// Integrates `problem` from its initial state to its end time.
pub fn run_reference<P: ReferenceProblem>(
    problem: &P,
    method: &Method,
    options: &Options,
) -> Result<RunResult, SolverError> {
    let y0 = problem.initial_state();
    let mut stepper = method.build(problem, problem.t0(), &y0, options)?;
    let t_end = problem.t_end();
    let sol = mol_time::solve(&mut stepper, problem, t_end, &OutputSpec::at(vec![t_end]))?;
    let y = &sol.y[0];
    let reference = problem.reference();
    let atol = options.atol.get(0);
    let max_relative_error = y
        .iter()
        .zip(&reference)
        .filter(|(_, r)| r.abs() > 1e-12)
        .map(|(yi, ri)| ((yi - ri) / ri).abs())
        .fold(0.0, f64::max);
    Ok(RunResult {
        scaled_error: scaled_error(y, &reference, options.rtol, atol),
        max_relative_error,
        stats: sol.stats,
    })
}
