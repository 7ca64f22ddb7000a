//! # mol-benches: shared pieces of the benchmarks
//!
//! [`run_reference`] integrates a [`ReferenceProblem`] with a [`Method`] at a tolerance and
//! returns the scaled error at the end time together with the statistics; the criterion
//! benches and the work-precision listing (`src/bin/work_precision.rs`) both use it, with the
//! same [`methods`] and the same [`AtolRule`]s, so they measure exactly the same computation.
//! [`poro_wp`] is the work-precision harness of the poroelastic model and [`wp_csv`] its CSV
//! schema, shared with the peer solvers' points; [`peer_fv`] is the figure-2 finite-volume
//! system written out by hand for the diffsol peer.
//!
//! Absolute tolerances (the choices of the integrator tests in `crates/mol-time`, after
//! Hairer & Wanner, *Solving ODEs II*, §IV.10):
//! * HIRES: `atol = 1e-4·rtol`; the components at the end time are 6e-5…1e-2, so the control
//!   stays relative.
//! * Robertson (ODE): `atol = 1e-6·rtol`; `y2` peaks at 3.7e-5 and must be controlled relatively.
//! * Robertson (DAE, `y1 + y2 + y3 = 1`): `atol = max(1e-6·rtol, 1e-14)`; the algebraic row is
//!   evaluated with an absolute round-off of a few `ε`, which BDF's Newton stopping test
//!   `κ·atol` must exceed.
//! * Van der Pol (ε = 1e-6): `atol = rtol` (the Test Set's choice; the components are O(1)).

#[cfg(test)]
mod jacobian_cost;

use mol_problems::{scaled_error, ReferenceProblem};
use mol_time::{Method, Options, OutputSpec, SolverError, Stats};

/// How `atol` follows `rtol`: `atol = max(factor·rtol, floor)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AtolRule {
    /// `atol/rtol`.
    pub factor: f64,
    /// Lower bound of `atol` (`0` for none).
    pub floor: f64,
}

impl AtolRule {
    /// `atol = factor·rtol`.
    pub const fn relative(factor: f64) -> Self {
        Self { factor, floor: 0.0 }
    }

    /// `atol = max(factor·rtol, floor)`.
    pub const fn floored(factor: f64, floor: f64) -> Self {
        Self { factor, floor }
    }

    /// The absolute tolerance at `rtol`.
    pub fn atol(&self, rtol: f64) -> f64 {
        (self.factor * rtol).max(self.floor)
    }

    /// Readable form for table headings.
    pub fn describe(&self) -> String {
        if self.floor > 0.0 {
            format!("atol = max({:e}·rtol, {:e})", self.factor, self.floor)
        } else {
            format!("atol = {:e}·rtol", self.factor)
        }
    }
}

/// HIRES: `atol = 1e-4·rtol`.
pub const HIRES_ATOL: AtolRule = AtolRule::relative(1e-4);
/// Robertson as an ODE: `atol = 1e-6·rtol`.
pub const ROBERTSON_ATOL: AtolRule = AtolRule::relative(1e-6);
/// Robertson as an index-1 DAE: `atol = max(1e-6·rtol, 1e-14)`.
pub const ROBERTSON_DAE_ATOL: AtolRule = AtolRule::floored(1e-6, 1e-14);
/// Van der Pol: `atol = rtol`.
pub const VAN_DER_POL_ATOL: AtolRule = AtolRule::relative(1.0);

/// Tolerances used for a reference problem at a given `rtol`.
pub fn options_for(rtol: f64, rule: AtolRule) -> Options {
    Options::with_tolerances(rtol, rule.atol(rtol))
}

/// The integrators benchmarked ([`Method::registered`]), with a label each: `bdf`, `radau5`
/// (default options) and every registered SDIRK tableau (`sdirk:<name>`, default options with
/// that tableau).
pub fn methods() -> Vec<(String, Method)> {
    Method::registered()
        .into_iter()
        .map(|method| {
            let label = match &method {
                Method::Sdirk(o) => format!("sdirk:{}", o.tableau.name()),
                other => other.name().to_string(),
            };
            (label, method)
        })
        .collect()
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

pub mod brusselator;
pub mod peer_fv;
pub mod poro_wp;
pub mod wp_csv;
