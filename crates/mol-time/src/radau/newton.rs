//! Simplified Newton iteration for the Radau IIA stage equations, decoupled by the
//! transformation `T` (Hairer & Wanner, *Solving ODEs II*, §IV.8, eqs. (8.11)–(8.17)).
//!
//! The stage increments `Z = (Z₁, Z₂, Z₃)`, `Z_i = Y_i − y_n`, solve
//! `(A⁻¹ ⊗ M) Z = h F(Z)`, `F_i = f(t_n + c_i h, y_n + Z_i)`. With `W = (T⁻¹ ⊗ I) Z` and
//! `Λ = T⁻¹A⁻¹T = diag(γ, [[α, −β], [β, α]])` one simplified Newton step, with the Jacobian `J`
//! frozen at `(t_n, y_n)`, reads
//!
//! ```text
//!     (γ/h·M − J) ΔW₁ = G₁ − γ/h·M W₁,
//!     ((α + iβ)/h·M − J)(ΔW₂ + iΔW₃) = G₂ − M(αW₂ − βW₃)/h + i (G₃ − M(βW₂ + αW₃)/h),
//! ```
//!
//! `G = (T⁻¹ ⊗ I) F(Z)`: one real and one complex `n × n` system instead of one real `3n × 3n`
//! system. Convergence is monitored as in RADAU5: with `ΔW_k` the k-th update,
//! `‖·‖` the weighted RMS norm over all `3n` components, `θ_k = ‖ΔW_k‖/‖ΔW_{k−1}‖` (from the
//! third iteration on, the geometric mean `sqrt(θ_k θ_{k−1})`) and `η_k = θ_k/(1 − θ_k)`, the
//! iteration stops when `η_k ‖ΔW_k‖ ≤ κ`; the first iteration uses `η₀ = max(η_prev, ε)^{0.8}`
//! carried over from the previous step (eq. (8.10) and the text after it). It is abandoned when
//! `θ_k ≥ 0.99`, and — in adaptive mode — when the predicted error after the remaining
//! iterations, `η_k θ_k^{k_max − 1 − k} ‖ΔW_k‖`, exceeds `κ`: the step is then retried with
//! `h ← 0.8 q^{−1/(4 + k_max − 1 − k)} h`, `q = clamp(that prediction/κ, 10⁻⁴, 20)`.

use super::coefficients::{apply, ALPHA, BETA, C, GAMMA, T, T_INV};
use crate::norm::ErrorWeights;
use crate::Stats;
use faer::c64;
use mol_core::{JacobianStructure, MassMatrix, Matrix, OdeSystem, StateRefused};
use mol_linalg::{IterationMatrix, LinalgError};

/// The real and the complex iteration matrix, factorised for one step size.
pub struct Factorisations {
    real: IterationMatrix<f64>,
    complex: IterationMatrix<c64>,
}

impl Factorisations {
    /// Workspace for dimension `n` and the Jacobian's structure.
    pub fn new(n: usize, structure: &JacobianStructure) -> Self {
        Self {
            real: IterationMatrix::new(n, structure),
            complex: IterationMatrix::new(n, structure),
        }
    }

    /// Factorises `γ/h·M − J` and `(α + iβ)/h·M − J`; each counts as one factorisation.
    pub fn factor(
        &mut self,
        h: f64,
        mass: &MassMatrix,
        jac: &Matrix,
        stats: &mut Stats,
    ) -> Result<(), LinalgError> {
        stats.lu_factorisations += 1;
        self.real.factor(GAMMA / h, mass, jac)?;
        stats.lu_factorisations += 1;
        self.complex
            .factor(c64::new(ALPHA / h, BETA / h), mass, jac)
    }

    /// Solves `(γ/h·M − J) x = b` in place.
    pub fn solve_real(&self, b: &mut [f64]) -> Result<(), LinalgError> {
        self.real.solve_in_place(b)
    }
}

/// Settings of one Newton solve.
#[derive(Debug, Clone, Copy)]
pub struct NewtonControl {
    /// Stopping threshold `κ`.
    pub kappa: f64,
    /// Iteration budget `k_max`.
    pub max_iterations: usize,
    /// Initial value of `θ` (RADAU5's `THET`), reported when one iteration sufficed.
    pub theta_reuse: f64,
    /// Whether a slowly converging iteration may ask for a smaller step (adaptive mode).
    pub allow_step_reduction: bool,
}

/// What one Newton solve ended in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Converged after `iterations`; `theta` is the last contraction estimate.
    Converged { iterations: usize, theta: f64 },
    /// Converging too slowly: retry with `h · factor`.
    Slow { factor: f64 },
    /// `θ ≥ 0.99` or the budget ran out.
    Diverged,
    /// The system refused a stage value.
    Refused(StateRefused),
    /// A non-finite update in component `index`.
    NonFinite { index: usize },
}

/// Stage vectors and scratch of the iteration.
#[derive(Debug, Clone)]
pub struct Workspace {
    /// Stage increments `Z` (the starting guess on entry, the solution on exit).
    pub z: [Vec<f64>; 3],
    w: [Vec<f64>; 3],
    f: [Vec<f64>; 3],
    g: [Vec<f64>; 3],
    mw: [Vec<f64>; 3],
    stage: Vec<f64>,
    complex: Vec<c64>,
    /// `η` carried from step to step (RADAU5's `FACCON`).
    pub eta: f64,
}

fn triple(n: usize) -> [Vec<f64>; 3] {
    [vec![0.0; n], vec![0.0; n], vec![0.0; n]]
}

impl Workspace {
    /// Scratch for dimension `n`.
    pub fn new(n: usize) -> Self {
        Self {
            z: triple(n),
            w: triple(n),
            f: triple(n),
            g: triple(n),
            mw: triple(n),
            stage: vec![0.0; n],
            complex: vec![c64::new(0.0, 0.0); n],
            eta: 1.0,
        }
    }
}

/// Solves the stage equations of the step `(t, y) → t + h`, starting from `ws.z`.
#[allow(clippy::too_many_arguments)]
pub fn solve<S: OdeSystem + ?Sized>(
    sys: &S,
    t: f64,
    h: f64,
    y: &[f64],
    weights: &ErrorWeights,
    lu: &Factorisations,
    control: &NewtonControl,
    ws: &mut Workspace,
    stats: &mut Stats,
) -> Result<Outcome, LinalgError> {
    let n = y.len();
    let mass = sys.mass();
    let k_max = control.max_iterations;
    apply(&T_INV, &ws.z, &mut ws.w);
    let mut eta = ws.eta.max(f64::EPSILON).powf(0.8);
    let mut theta = control.theta_reuse;
    let (mut norm_old, mut rate_old) = (0.0, 0.0);
    for k in 1..=k_max {
        for i in 0..3 {
            for j in 0..n {
                ws.stage[j] = y[j] + ws.z[i][j];
            }
            stats.rhs_evals += 1;
            if let Err(refusal) = sys.rhs(t + C[i] * h, &ws.stage, &mut ws.f[i]) {
                stats.refusals += 1;
                ws.eta = eta;
                return Ok(Outcome::Refused(refusal));
            }
        }
        stats.newton_iterations += 1;
        apply(&T_INV, &ws.f, &mut ws.g);
        for i in 0..3 {
            mass.mul_vec(&ws.w[i], &mut ws.mw[i]);
        }
        // Right-hand sides: g becomes the residuals, then the updates ΔW.
        for j in 0..n {
            let (m1, m2, m3) = (ws.mw[0][j], ws.mw[1][j], ws.mw[2][j]);
            ws.g[0][j] -= GAMMA / h * m1;
            ws.g[1][j] -= (ALPHA * m2 - BETA * m3) / h;
            ws.g[2][j] -= (BETA * m2 + ALPHA * m3) / h;
        }
        lu.real.solve_in_place(&mut ws.g[0])?;
        for j in 0..n {
            ws.complex[j] = c64::new(ws.g[1][j], ws.g[2][j]);
        }
        lu.complex.solve_in_place(&mut ws.complex)?;
        for j in 0..n {
            ws.g[1][j] = ws.complex[j].re;
            ws.g[2][j] = ws.complex[j].im;
        }
        let mut sum = 0.0;
        for i in 0..3 {
            if let Some(index) = ws.g[i].iter().position(|d| !d.is_finite()) {
                ws.eta = eta;
                return Ok(Outcome::NonFinite { index });
            }
            sum += ws.g[i]
                .iter()
                .zip(weights.weights())
                .map(|(d, w)| (d / w).powi(2))
                .sum::<f64>();
        }
        let norm = (sum / (3 * n).max(1) as f64).sqrt();
        if k > 1 && k < k_max {
            let rate = norm / norm_old;
            theta = if k == 2 {
                rate
            } else {
                (rate * rate_old).sqrt()
            };
            rate_old = rate;
            if !(theta < 0.99) {
                ws.eta = eta;
                return Ok(Outcome::Diverged);
            }
            eta = theta / (1.0 - theta);
            let predicted = eta * norm * theta.powi((k_max - 1 - k) as i32) / control.kappa;
            if predicted >= 1.0 && control.allow_step_reduction {
                let q = predicted.clamp(1e-4, 20.0);
                ws.eta = eta;
                let exponent = -1.0 / (4.0 + (k_max - 1 - k) as f64);
                return Ok(Outcome::Slow {
                    factor: 0.8 * q.powf(exponent),
                });
            }
        }
        norm_old = norm.max(f64::EPSILON);
        for i in 0..3 {
            for j in 0..n {
                ws.w[i][j] += ws.g[i][j];
            }
        }
        apply(&T, &ws.w, &mut ws.z);
        if eta * norm <= control.kappa {
            ws.eta = eta;
            return Ok(Outcome::Converged {
                iterations: k,
                theta,
            });
        }
    }
    ws.eta = eta;
    Ok(Outcome::Diverged)
}
