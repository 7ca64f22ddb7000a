//! Simplified Newton iteration for one implicit stage, shared by BDF and SDIRK.
//!
//! Both methods solve, at each step or stage, an equation of the form
//!
//! ```text
//!     c·M (z − ψ) = f(t, z) + s,         c = 1/(h γ),
//! ```
//!
//! (BDF: `ψ` the predictor-based history term, `s = 0`; SDIRK stage `i`: `ψ = y_n`,
//! `s = Σ_{j<i} (a_ij/γ) f(Z_j)`). With the factorised iteration matrix `E = c·M − J` the
//! iteration is `z ← z + Δ`, `E Δ = f(t, z) + s − c·M (z − ψ)`.
//!
//! Convergence is monitored as in Hairer & Wanner, *Solving ODEs II*, §IV.8: with the contraction
//! estimate `θ_k = ‖Δ_k‖/‖Δ_{k−1}‖` and `η_k = θ_k/(1 − θ_k)`, the iteration stops when
//! `η_k ‖Δ_k‖ ≤ κ` (norms are the weighted RMS norm of the error test, so `κ` is a fraction of
//! the local error tolerance). It is declared divergent when `θ_k ≥ 1`, or when the predicted
//! error after the remaining iterations, `θ_k^{k_max − k}/(1 − θ_k) ‖Δ_k‖`, exceeds `κ`. The
//! first iteration uses `η_0 = max(η_prev, ε)^{0.8}` carried over from the previous stage.

use crate::error::invalid;
use crate::norm::ErrorWeights;
use crate::{SolverError, Stats};
use mol_core::{OdeSystem, StateRefused};
use mol_linalg::IterationMatrix;

/// Knobs of the simplified Newton iteration, shared by every method (Radau IIA runs its own
/// coupled iteration, `radau/newton.rs`, with the same two knobs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonSettings {
    /// Iteration budget per solve, at least 1 (each method documents its default: 4 for BDF
    /// as in CVODE, 7 for Radau IIA as in RADAU5, 10 for SDIRK).
    pub max_iterations: usize,
    /// Stopping threshold `κ` on the estimated remaining error, a fraction of the local error
    /// tolerance in `(0, 1)`; `None`: RADAU5's `max(10ε/rtol, min(0.03, √rtol))`.
    pub kappa: Option<f64>,
}

/// RADAU5's settings: 7 iterations, `κ` from the tolerance.
impl Default for NewtonSettings {
    fn default() -> Self {
        Self {
            max_iterations: 7,
            kappa: None,
        }
    }
}

impl NewtonSettings {
    /// The threshold `κ` for the relative tolerance `rtol` (see [`kappa`](Self::kappa)).
    pub(crate) fn kappa_for(&self, rtol: f64) -> f64 {
        self.kappa
            .unwrap_or_else(|| (10.0 * f64::EPSILON / rtol).max(0.03f64.min(rtol.sqrt())))
    }

    /// The iteration limits for the relative tolerance `rtol`.
    pub(crate) fn limits(&self, rtol: f64) -> NewtonLimits {
        NewtonLimits {
            max_iterations: self.max_iterations,
            kappa: self.kappa_for(rtol),
        }
    }

    /// Checks both fields; the error names them `<prefix>.max_iterations` and
    /// `<prefix>.kappa` through `names`.
    pub(crate) fn validate(&self, names: [&'static str; 2]) -> Result<(), SolverError> {
        if self.max_iterations == 0 {
            return invalid(names[0], 0.0, ">= 1");
        }
        if let Some(kappa) = self.kappa {
            if !(kappa > 0.0 && kappa < 1.0) {
                return invalid(names[1], kappa, "None or in (0, 1)");
            }
        }
        Ok(())
    }
}

/// The limits of one solve: the iteration budget and the resolved threshold `κ`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct NewtonLimits {
    /// Iteration budget.
    pub(crate) max_iterations: usize,
    /// Stopping threshold.
    pub(crate) kappa: f64,
}

/// What one Newton solve ended in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum NewtonOutcome {
    /// Converged after `iterations`, last contraction estimate `rate` (0 after one iteration).
    Converged { iterations: usize, rate: f64 },
    /// Diverged or too slow: the caller refreshes the Jacobian or shrinks the step.
    Diverged,
    /// The system refused an iterate: the caller shrinks the step.
    Refused(StateRefused),
    /// A non-finite residual or update.
    NonFinite { index: usize },
}

/// Scratch vectors of [`solve_stage`].
#[derive(Debug, Clone)]
pub(crate) struct NewtonWork {
    f: Vec<f64>,
    diff: Vec<f64>,
    m_diff: Vec<f64>,
    delta: Vec<f64>,
    /// `η` carried between solves.
    pub(crate) eta: f64,
}

impl NewtonWork {
    /// Scratch for dimension `n`.
    pub(crate) fn new(n: usize) -> Self {
        Self {
            f: vec![0.0; n],
            diff: vec![0.0; n],
            m_diff: vec![0.0; n],
            delta: vec![0.0; n],
            eta: 1.0,
        }
    }
}

/// Everything a stage solve reads besides the iterate.
pub(crate) struct StageProblem<'a> {
    /// Time of the stage.
    pub(crate) t: f64,
    /// `c = 1/(h γ)`.
    pub(crate) c: f64,
    /// History term `ψ`.
    pub(crate) psi: &'a [f64],
    /// Extra additive term `s` (None for 0).
    pub(crate) s: Option<&'a [f64]>,
}

/// Solves `c·M(z − ψ) = f(t, z) + s` for `z`, starting from the guess in `z`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn solve_stage<S: OdeSystem + ?Sized>(
    sys: &S,
    stage: &StageProblem<'_>,
    z: &mut [f64],
    lu: &IterationMatrix<f64>,
    weights: &ErrorWeights,
    settings: NewtonLimits,
    work: &mut NewtonWork,
    stats: &mut Stats,
) -> Result<NewtonOutcome, mol_linalg::LinalgError> {
    let n = z.len();
    let mass = sys.mass();
    let mut eta = work.eta.max(f64::EPSILON).powf(0.8);
    let mut previous_norm = 0.0;
    let mut rate = 0.0;
    for k in 0..settings.max_iterations {
        stats.rhs_evals += 1;
        stats.newton_iterations += 1;
        if let Err(refusal) = sys.rhs(stage.t, z, &mut work.f) {
            stats.refusals += 1;
            return Ok(NewtonOutcome::Refused(refusal));
        }
        for i in 0..n {
            work.diff[i] = z[i] - stage.psi[i];
        }
        mass.mul_vec(&work.diff, &mut work.m_diff);
        for i in 0..n {
            let extra = stage.s.map_or(0.0, |s| s[i]);
            work.delta[i] = work.f[i] + extra - stage.c * work.m_diff[i];
        }
        lu.solve_in_place(&mut work.delta)?;
        if let Some(index) = work.delta.iter().position(|d| !d.is_finite()) {
            return Ok(NewtonOutcome::NonFinite { index });
        }
        let norm = weights.norm(&work.delta);
        for i in 0..n {
            z[i] += work.delta[i];
        }
        if k > 0 {
            rate = norm / previous_norm;
            if rate >= 1.0 {
                return Ok(NewtonOutcome::Diverged);
            }
            let remaining = (settings.max_iterations - 1 - k) as i32;
            if rate.powi(remaining) / (1.0 - rate) * norm > settings.kappa {
                return Ok(NewtonOutcome::Diverged);
            }
            eta = rate / (1.0 - rate);
        }
        previous_norm = norm;
        if eta * norm <= settings.kappa || norm == 0.0 {
            work.eta = eta;
            return Ok(NewtonOutcome::Converged {
                iterations: k + 1,
                rate,
            });
        }
    }
    Ok(NewtonOutcome::Diverged)
}
