//! One attempted step: the stage equations and the error estimate.
//!
//! With `K_j = f(t_n + c_j h, Z_j)` and `c = 1/(hγ)`, stage `i` solves
//!
//! ```text
//!     c·M (Z_i − y_n) = f(t_n + c_i h, Z_i) + Σ_{j<i} (a_ij/γ) K_j
//! ```
//!
//! (the stage equation `M(Z_i − y_n) = h Σ_{j≤i} a_ij K_j` divided by `hγ`) by the shared
//! simplified Newton iteration [`crate::newton::solve_stage`] with `E = c·M − J`. After
//! convergence `K_i = c·M(Z_i − y_n) − Σ_{j<i}(a_ij/γ)K_j` is recovered from the equation
//! instead of evaluating `f` once more (Hairer & Wanner, *Solving ODEs II*, §IV.8); on algebraic
//! rows this gives exactly the `K_i` consistent with the constraint. An explicit first stage
//! (ESDIRK) is `Z_1 = y_n`, `K_1 = f(t_n, y_n)`, carried over from the last stage of the
//! previous step (first same as last: the methods are stiffly accurate).
//!
//! Predictor: the previous step's dense output (cubic Hermite) extrapolated to `t_n + c_i h`,
//! while that lies within three previous step lengths of `t_{n−1}`; otherwise (first step, after a
//! rejection to a much larger step) `Z_i⁰ = y_n + h Σ_{j<i} a_ij V_j + hγ V_{i−1}`, the stage
//! with its own unknown slope `V_i` replaced by the previous stage's (`v_n` for the first
//! implicit stage), exact when `y'` is constant over the step. Both are consistent on algebraic
//! rows because they work with the slopes `V_j` of [`super::dense`].
//!
//! Error estimate: the embedded solution gives `M(y_{n+1} − ŷ_{n+1}) = h Σ_j (b_j − b̂_j) K_j`,
//! which is filtered through `E` as in Hairer's SDIRK4 and RADAU5 codes,
//!
//! ```text
//!     err = (M − hγJ)⁻¹ h Σ_j (b_j − b̂_j) K_j  =  E⁻¹ Σ_j ((b_j − b̂_j)/γ) K_j,
//! ```
//!
//! so that stiff components (where `h‖J‖ ≫ 1`) are damped instead of shrinking the step
//! needlessly, while for non-stiff ones `err = y − ŷ + O(h^{p̂+2})`. On algebraic rows of a
//! singular `M` the raw difference vanishes and the filter supplies the error the constraint
//! inherits from the differential components. The filter has a blind spot: the error of a
//! component slaved to a stiff direction (the fast variable of a singularly perturbed problem
//! on its slow manifold, e.g. `y2` of van der Pol) is damped by `≈ 1/(hγ|λ|)` too, although it is
//! real; `SdirkOptions::error_filter = false` uses the raw estimate instead, which sees it at
//! the price of smaller steps for methods whose embedding is not L-stable (SDIRK4). The step is accepted when the weighted RMS norm
//! of `err` (weights from `max(|y_n|, |y_{n+1}|)`) is at most 1.

use super::dense::hermite;
use super::SdirkTableau;
use crate::newton::{solve_stage, NewtonLimits, NewtonOutcome, NewtonWork, StageProblem};
use crate::norm::ErrorWeights;
use crate::Stats;
use mol_core::{OdeSystem, StateRefused};
use mol_linalg::{IterationMatrix, LinalgError};

/// Stage values, derivatives and scratch of one step.
pub(super) struct StageWork {
    /// Stage values `Z_i`.
    pub z: Vec<Vec<f64>>,
    /// Right-hand sides `K_i = f(t_n + c_i h, Z_i)` (rows of `M y' = f`).
    pub k: Vec<Vec<f64>>,
    /// Slopes `V_i` (`M V_i = K_i`).
    pub v: Vec<Vec<f64>>,
    sum: Vec<f64>,
    diff: Vec<f64>,
    m_diff: Vec<f64>,
    /// The filtered error vector of the last estimate.
    pub err: Vec<f64>,
}

impl StageWork {
    pub(super) fn new(stages: usize, n: usize) -> Self {
        Self {
            z: vec![vec![0.0; n]; stages],
            k: vec![vec![0.0; n]; stages],
            v: vec![vec![0.0; n]; stages],
            sum: vec![0.0; n],
            diff: vec![0.0; n],
            m_diff: vec![0.0; n],
            err: vec![0.0; n],
        }
    }
}

/// Outcome of the stage solves of one attempt.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Attempt {
    /// All stages converged; `max_rate` is the slowest contraction estimate observed.
    Converged { max_rate: f64 },
    /// A stage's Newton iteration diverged or was too slow.
    Diverged,
    /// The system refused an iterate.
    Refused(StateRefused),
    /// A Newton update was not finite.
    NonFinite { index: usize },
}

/// Where the step starts.
pub(super) struct StepStart<'a> {
    pub t: f64,
    pub h: f64,
    pub y: &'a [f64],
    /// `v_n ≈ y'(t_n)`.
    pub slope: &'a [f64],
    /// `f(t_n, y_n)` for an explicit first stage.
    pub fsal: &'a [f64],
    /// The previous step `(h_{n−1}, y_{n−1}, v_{n−1})`, for the predictor; `None` after a
    /// (re)start.
    pub previous: Option<(f64, &'a [f64], &'a [f64])>,
}

/// Largest `θ` at which the previous step's Hermite cubic is extrapolated for a predictor
/// (`t_n + c_i h ≤ t_{n−1} + 3 h_{n−1}`); beyond it the slope predictor is used.
const MAX_EXTRAPOLATION: f64 = 3.0;

/// What the stage solves share.
pub(super) struct Solver<'a> {
    pub lu: &'a IterationMatrix<f64>,
    pub weights: &'a ErrorWeights,
    pub limits: NewtonLimits,
}

/// Computes all stages of a step of size `start.h`.
pub(super) fn run_stages<S: OdeSystem + ?Sized>(
    sys: &S,
    tableau: &SdirkTableau,
    start: &StepStart<'_>,
    solver: &Solver<'_>,
    newton: &mut NewtonWork,
    work: &mut StageWork,
    stats: &mut Stats,
) -> Result<Attempt, LinalgError> {
    let (h, y) = (start.h, start.y);
    let n = y.len();
    let gamma = tableau.gamma();
    let c = 1.0 / (h * gamma);
    let mass = sys.mass();
    let mut max_rate: f64 = 0.0;
    for i in 0..tableau.stages() {
        if i == 0 && tableau.explicit_first_stage() {
            work.z[0].copy_from_slice(y);
            work.k[0].copy_from_slice(start.fsal);
            work.v[0].copy_from_slice(start.slope);
            continue;
        }
        // s_i = Σ_{j<i} (a_ij/γ) K_j.
        work.sum.fill(0.0);
        for j in 0..i {
            let a = tableau.a(i, j) / gamma;
            if a != 0.0 {
                for m in 0..n {
                    work.sum[m] += a * work.k[j][m];
                }
            }
        }
        predict(tableau, start, i, &mut work.z, &work.v);
        let z = &mut work.z[i];
        let problem = StageProblem {
            t: start.t + tableau.c()[i] * h,
            c,
            psi: y,
            s: Some(&work.sum),
        };
        match solve_stage(
            sys,
            &problem,
            z,
            solver.lu,
            solver.weights,
            solver.limits,
            newton,
            stats,
        )? {
            NewtonOutcome::Converged { rate, .. } => max_rate = max_rate.max(rate),
            NewtonOutcome::Diverged => return Ok(Attempt::Diverged),
            NewtonOutcome::Refused(refusal) => return Ok(Attempt::Refused(refusal)),
            NewtonOutcome::NonFinite { index } => return Ok(Attempt::NonFinite { index }),
        }
        // K_i = c M (Z_i − y_n) − s_i;  V_i = ((Z_i − y_n)/h − Σ_{j<i} a_ij V_j)/γ.
        for m in 0..n {
            work.diff[m] = z[m] - y[m];
        }
        mass.mul_vec(&work.diff, &mut work.m_diff);
        for m in 0..n {
            work.k[i][m] = c * work.m_diff[m] - work.sum[m];
            let mut v = work.diff[m] / h;
            for j in 0..i {
                v -= tableau.a(i, j) * work.v[j][m];
            }
            work.v[i][m] = v / gamma;
        }
    }
    Ok(Attempt::Converged { max_rate })
}

/// The predictor of stage `i` into `z[i]`: the previous step's Hermite cubic extrapolated to
/// `t_n + c_i h` when that is at most [`MAX_EXTRAPOLATION`] previous steps away, otherwise
/// `ψ_i + hγ V_{i−1}` with `ψ_i = y_n + h Σ_{j<i} a_ij V_j` (`V_0 = v_n`).
fn predict(
    tableau: &SdirkTableau,
    start: &StepStart<'_>,
    i: usize,
    z: &mut [Vec<f64>],
    v: &[Vec<f64>],
) {
    let h = start.h;
    if let Some((h_prev, y_prev, slope_prev)) = start.previous {
        let theta = 1.0 + tableau.c()[i] * h / h_prev;
        if theta <= MAX_EXTRAPOLATION {
            hermite(
                theta,
                h_prev,
                (y_prev, slope_prev),
                (start.y, start.slope),
                &mut z[i],
            );
            return;
        }
    }
    let gamma = tableau.gamma();
    let zi = &mut z[i];
    zi.copy_from_slice(start.y);
    let previous_slope = if i == 0 { start.slope } else { &v[i - 1] };
    for m in 0..zi.len() {
        zi[m] += h * gamma * previous_slope[m];
    }
    for j in 0..i {
        let a = h * tableau.a(i, j);
        if a != 0.0 {
            for m in 0..zi.len() {
                zi[m] += a * v[j][m];
            }
        }
    }
}

/// The error estimate (see the module documentation) in the norm of `weights`, which the
/// caller has set from `max(|y_n|, |y_{n+1}|)`: filtered through `E` when `filter`, otherwise
/// the raw `h Σ_j (b_j − b̂_j) K_j` (that is `M(y_{n+1} − ŷ_{n+1})`, blind to algebraic rows).
pub(super) fn error_estimate(
    tableau: &SdirkTableau,
    h: f64,
    filter: bool,
    lu: &IterationMatrix<f64>,
    weights: &ErrorWeights,
    work: &mut StageWork,
) -> Result<f64, LinalgError> {
    let gamma = tableau.gamma();
    work.err.fill(0.0);
    for (j, (b, b_hat)) in tableau.b().iter().zip(tableau.b_hat()).enumerate() {
        let d = (b - b_hat) / gamma;
        if d == 0.0 {
            continue;
        }
        for (e, k) in work.err.iter_mut().zip(&work.k[j]) {
            *e += d * k;
        }
    }
    if filter {
        lu.solve_in_place(&mut work.err)?;
    } else {
        work.err.iter_mut().for_each(|e| *e *= h * gamma);
    }
    Ok(weights.norm(&work.err))
}
