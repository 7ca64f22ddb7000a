//! The derivative of the period map along a computed cycle, from the variational equation.
//!
//! For `M y' = f(t, y)` the derivative of the period map `Φ_T` at `y0` applied to `v` is
//! `w(t0 + T)`, where `w` solves the linear variational equation
//!
//! ```text
//!     M w' = J(t, y(t)) w,     w(t0) = v,     J = ∂f/∂y along the cycle y(t) from y0.
//! ```
//!
//! It is integrated by backward Euler on `K` equal steps `h = T/K`, with `J_k = J(t_k, y(t_k))`
//! at the step ends (states from the cycle's dense output):
//!
//! ```text
//!     (M/h − J_k) w_k = (M/h) w_{k−1},     k = 1..K,     M̂ v = w_K.
//! ```
//!
//! The `K` matrices `M/h − J_k` are factorised once per linearised cycle, so every product
//! `M̂ v` costs `K` pairs of triangular solves, not an integration of the nonlinear system; and
//! since the products are exactly linear in `v`, GMRES sees no finite-difference noise.
//! Backward Euler is L-stable: fast modes (`λh ≫ 1`) get multiplier ≈ 0 as they should, and a
//! mode `e^{−λt}` gets `(1 + λh)^{−K}` instead of `e^{−λT}`, so `1 − μ̂` differs from `1 − μ`
//! by a relative `≈ λT/(2K)` while `λT ≲ 1` and is ≈ 1 for both beyond: at most ~0.8 % for
//! `K = 64`. That error only sets the linear convergence rate of the Newton iteration, whose
//! residual `Φ_T(y) − y` is always computed by the accurate integrator. Linear invariants
//! `ℓᵀ y` with `ℓᵀ f ≡ 0` (hence `ℓᵀ J = 0`) are preserved exactly by the sweep: `ℓᵀ w_k =
//! ℓᵀ w_{k−1}` (when `ℓᵀ M = ℓᵀ`, e.g. `M = I`).

use crate::jacobian::JacobianCache;
use crate::norm::ErrorWeights;
use crate::{Options, SolverError, Stats};
use mol_core::{MassMatrix, OdeSystem};
use mol_linalg::IterationMatrix;

/// The factorised backward-Euler steps of one cycle.
pub struct Linearisation {
    mass: MassMatrix,
    step: f64,
    factors: Vec<IterationMatrix<f64>>,
    jacobian: JacobianCache,
    weights: ErrorWeights,
    f0: Vec<f64>,
    rhs: Vec<f64>,
    stats: Stats,
}

impl Linearisation {
    /// Workspace for `steps` backward-Euler steps over a period `period` of `sys`; the
    /// finite-difference increments of a Jacobian the system does not supply follow the error
    /// weights of `options`.
    pub fn new<S: OdeSystem + ?Sized>(
        sys: &S,
        period: f64,
        steps: usize,
        options: &Options,
    ) -> Self {
        let n = sys.dim();
        let structure = sys.jacobian_structure();
        Self {
            mass: sys.mass().clone(),
            step: period / steps as f64,
            factors: (0..steps)
                .map(|_| IterationMatrix::new(n, &structure))
                .collect(),
            jacobian: JacobianCache::new(sys),
            weights: ErrorWeights::new(options.rtol, options.atol.clone(), n),
            f0: vec![0.0; n],
            rhs: vec![0.0; n],
            stats: Stats::default(),
        }
    }

    /// Evaluates and factorises step `k` (1-based) at the state `y` at its end time `t`.
    pub fn factor_step<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        k: usize,
        t: f64,
        y: &[f64],
    ) -> Result<(), SolverError> {
        let refused = |refusal| SolverError::TrajectoryRefused { t, refusal };
        sys.rhs(t, y, &mut self.f0).map_err(refused)?;
        self.weights.update(y);
        self.jacobian
            .evaluate(sys, t, y, &self.f0, &self.weights, &mut self.stats)
            .map_err(refused)?;
        self.factors[k - 1]
            .factor(1.0 / self.step, &self.mass, self.jacobian.matrix())
            .map_err(|source| SolverError::Linalg { t, source })
    }

    /// `out = M̂ v`, the backward-Euler approximation of `DΦ_T · v`.
    pub fn apply(&mut self, v: &[f64], out: &mut [f64]) -> Result<(), SolverError> {
        out.copy_from_slice(v);
        let inv_h = 1.0 / self.step;
        for lu in &self.factors {
            self.mass.mul_vec(out, &mut self.rhs);
            self.rhs.iter_mut().for_each(|r| *r *= inv_h);
            lu.solve_in_place(&mut self.rhs)
                .map_err(|source| SolverError::Linalg {
                    t: f64::NAN,
                    source,
                })?;
            out.copy_from_slice(&self.rhs);
        }
        Ok(())
    }

    /// Jacobian evaluations (and their `f` evaluations) spent so far.
    pub fn stats(&self) -> &Stats {
        &self.stats
    }
}
