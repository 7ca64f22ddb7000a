//! `poro run --target-error E` keeps its promise a posteriori: the achieved error is estimated
//! from the runs themselves, and the resolution and tolerances are refined until the estimate
//! is at most E.
//!
//! The configuration picked from the measured front (`crate::target_error`) is only the first
//! guess: the front was measured on three cases, and elsewhere (other laws, φ0, A, T) its error
//! can be orders of magnitude off. So the guess `c₀` is run, then a finer configuration
//! `c₁ = finer(c₀)`: the resolution raised (Chebyshev degree × 3/2, which for the spectral
//! convergence of the smooth solutions divides the spatial error by far more than 10; finite
//! volumes × 2, a factor ≈ 4 for the second-order scheme) and both tolerances divided by 10
//! (the BDF, Radau IIA and ESDIRK time errors scale at least linearly with the tolerance). The
//! RMS relative difference of φ(a, t) at the sampled phases of the last cycle,
//!
//! ```text
//! d = RMS_k (φ₀(t_k) − φ₁(t_k)) / φ₁(t_k),
//! ```
//!
//! estimates the error `e₀` of `c₀`: with `e₁ ≤ e₀/4`, `d ∈ [3/4, 5/4]·e₀` (the triangle
//! inequality). The output is `c₁`'s run, whose error `e₁ ≤ e₀/4 ≤ d/3` is *below* the
//! reported estimate `d`: the estimate is conservative by construction. When `d > E` the finer
//! run becomes the coarse one and the step repeats, at most [`MAX_REFINEMENTS`] times and within
//! the wall-clock budget; when E is not reached, the last run is written with its estimate and
//! the command says so (exit 3).

use crate::console::Console;
use crate::error::CliError;
use crate::plan::Plan;
use crate::run::{run, RunResult};
use crate::scenario::{Discretisation, Scenario};
use mol_core::metrics::rms_relative;
use mol_time::Cancel;
use poroelastic::defaults::{default_periodic_tolerance, MAX_N};
use std::time::Instant;

/// Refinements `c_k → c_{k+1}` tried at most after the first guess.
pub const MAX_REFINEMENTS: usize = 4;

/// The smallest relative tolerance a refinement asks for (below it the integrators work at
/// round-off).
pub const MIN_RTOL: f64 = 1e-13;

/// How the achieved error was estimated: written to `summary.json` as `error_estimate`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ErrorEstimate {
    /// The requested E.
    pub target: f64,
    /// The estimate `d` (module documentation): the RMS relative difference of φ(a, t) between
    /// the written run and the coarser one; an upper estimate of the written run's error.
    pub value: f64,
    /// Whether `value ≤ target`.
    pub met: bool,
    /// How `value` was obtained, in words.
    pub method: String,
    /// The coarser configuration compared with.
    pub coarser: Configuration,
    /// Runs made (the first guess included).
    pub runs: usize,
    /// Wall time of all of them, seconds.
    pub seconds: f64,
}

/// The numerics of one run of the refinement.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Configuration {
    /// `chebyshev` or `finite-volume`.
    pub discretisation: String,
    /// Resolution.
    pub n: usize,
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
}

impl Configuration {
    fn of(s: &Scenario) -> Self {
        Self {
            discretisation: s.discretisation.to_string(),
            n: s.n,
            rtol: s.rtol,
            atol: s.atol,
        }
    }
}

/// The next finer configuration of `s` (module documentation), or `None` past [`MAX_N`] or
/// [`MIN_RTOL`].
pub fn finer(s: &Scenario) -> Option<Scenario> {
    let n = match s.discretisation {
        Discretisation::Chebyshev => (3 * s.n).div_ceil(2),
        Discretisation::FiniteVolume => 2 * s.n,
    };
    let rtol = s.rtol / 10.0;
    if n > MAX_N || rtol < MIN_RTOL {
        return None;
    }
    let mut f = s.clone();
    if s.periodic_tol == default_periodic_tolerance(s.rtol, s.period) {
        f.periodic_tol = default_periodic_tolerance(rtol, s.period);
    }
    f.n = n;
    f.n_default = false;
    f.rtol = rtol;
    f.atol = s.atol / 10.0;
    Some(f)
}

/// φ(a, t) at the samples of a run.
fn piston_phi(run: &RunResult) -> Vec<f64> {
    run.model.samples.iter().map(|s| s.piston.phi).collect()
}

/// Runs `scenario` (the first guess) and refines it until the estimated error is at most
/// `target` (module documentation), within `max_seconds` for all runs, each run stopped by
/// `cancel` when it is raised (the run then fails with `SolverError::Cancelled`). Returns the
/// last run
/// with its [`ErrorEstimate`] (`met` false when E was not reached: the caller writes it and
/// reports the failure).
pub fn run_to_target(
    target: f64,
    scenario: &Scenario,
    max_seconds: f64,
    cancel: Option<&Cancel>,
    console: &dyn Console,
) -> Result<RunResult, CliError> {
    let start = Instant::now();
    let left = || (max_seconds - start.elapsed().as_secs_f64()).max(f64::MIN_POSITIVE);
    let plan = |s: &Scenario| {
        Ok::<_, CliError>(
            Plan::new(s)?
                .with_max_seconds(Some(left()))
                .with_cancel(cancel.cloned()),
        )
    };
    let mut coarse_scenario = scenario.clone();
    let mut coarse = run(&coarse_scenario, &plan(&coarse_scenario)?)?;
    let mut runs = 1;
    for _ in 0..MAX_REFINEMENTS {
        let Some(fine_scenario) = finer(&coarse_scenario) else {
            break;
        };
        let mut fine = match run(&fine_scenario, &plan(&fine_scenario)?) {
            Ok(r) => r,
            Err(e @ CliError::Run { .. }) if cancel.is_some_and(Cancel::is_cancelled) => {
                return Err(e)
            }
            // Out of budget (or a failure of the finer run): the coarse run is what there is.
            Err(CliError::Run { .. }) => break,
            Err(e) => return Err(e),
        };
        runs += 1;
        let value = rms_relative(&piston_phi(&coarse), &piston_phi(&fine))?;
        let coarser = Configuration::of(&coarse_scenario);
        say!(
            console,
            "poro: --target-error {target:e}: {} n = {}, rtol {:e} differs from n = {}, rtol {:e} \
             by {value:.2e} (RMS relative, φ(a, t))",
            fine_scenario.discretisation,
            fine_scenario.n,
            fine_scenario.rtol,
            coarser.n,
            coarser.rtol
        );
        fine.error_estimate = Some(ErrorEstimate {
            target,
            value,
            met: value <= target,
            method: "RMS relative difference of φ(a, t) over the last cycle to the coarser run \
                     (resolution raised, tolerances / 10); an upper estimate of this run's error"
                .to_string(),
            coarser,
            runs,
            seconds: start.elapsed().as_secs_f64(),
        });
        if value <= target {
            return Ok(fine);
        }
        coarse_scenario = fine_scenario;
        coarse = fine;
    }
    if coarse.error_estimate.is_none() {
        // Not even one comparison: no estimate to give.
        coarse.error_estimate = Some(ErrorEstimate {
            target,
            value: f64::INFINITY,
            met: false,
            method: "no finer run within the budget or the limits of n and rtol".to_string(),
            coarser: Configuration::of(&coarse_scenario),
            runs,
            seconds: start.elapsed().as_secs_f64(),
        });
    }
    Ok(coarse)
}
