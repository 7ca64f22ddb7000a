//! The Jacobian `J = ∂f/∂y` of the current step: analytic when the system provides one,
//! otherwise by coloured forward differences
//!
//! ```text
//!     J e_j ≈ (f(t, y + δ_j e_j) − f(t, y)) / δ_j,     δ_j = sqrt(ε) · w_j / rtol = sqrt(ε) (|y_j| + atol_j/rtol),
//! ```
//!
//! with `w_j` the error weights: the relative increment `sqrt(ε)` of a forward difference,
//! floored at the scale `atol_j/rtol` below which the error test does not resolve a component
//! (so a component passing through zero does not get an increment lost in round-off). All
//! columns of one colour are perturbed at once (see [`crate::colouring`]). A perturbed state
//! the system refuses is retried with `−δ_j`.

use crate::colouring::Colouring;
use crate::norm::ErrorWeights;
use crate::Stats;
use mol_core::{JacobianStructure, Matrix, OdeSystem, StateRefused};

/// Jacobian storage plus what is needed to rebuild it.
#[derive(Debug, Clone)]
pub struct JacobianCache {
    matrix: Matrix,
    structure: JacobianStructure,
    colouring: Option<Colouring>,
    analytic: Option<bool>,
    perturbed: Vec<f64>,
    f_perturbed: Vec<f64>,
    increments: Vec<f64>,
}

impl JacobianCache {
    /// Storage for the Jacobian of `sys`.
    pub fn new<S: OdeSystem + ?Sized>(sys: &S) -> Self {
        let n = sys.dim();
        let structure = sys.jacobian_structure();
        Self {
            matrix: Matrix::zeros(n, &structure),
            structure,
            colouring: None,
            analytic: None,
            perturbed: vec![0.0; n],
            f_perturbed: vec![0.0; n],
            increments: vec![0.0; n],
        }
    }

    /// The Jacobian last evaluated.
    pub fn matrix(&self) -> &Matrix {
        &self.matrix
    }

    /// The declared structure.
    pub fn structure(&self) -> &JacobianStructure {
        &self.structure
    }

    /// Whether the system supplies an analytic Jacobian (known after the first evaluation).
    pub fn is_analytic(&self) -> Option<bool> {
        self.analytic
    }

    /// Evaluates `J(t, y)`; `f0 = f(t, y)` is needed for differences (a caller that knows the
    /// Jacobian to be analytic may pass an empty slice; should the system then decline, `f0` is
    /// evaluated here), and the error weights of the step set the difference increments.
    #[allow(clippy::too_many_arguments)]
    pub fn evaluate<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64],
        f0: &[f64],
        weights: &ErrorWeights,
        stats: &mut Stats,
    ) -> Result<(), StateRefused> {
        stats.jacobian_evals += 1;
        if self.analytic != Some(false) {
            self.matrix.set_zero();
            match sys.jacobian(t, y, &mut self.matrix) {
                Some(result) => {
                    self.analytic = Some(true);
                    return result;
                }
                None => self.analytic = Some(false),
            }
        }
        if f0.len() != y.len() {
            let mut base = vec![0.0; y.len()];
            stats.jacobian_rhs_evals += 1;
            sys.rhs(t, y, &mut base)?;
            return self.finite_difference(sys, t, y, &base, weights, stats);
        }
        self.finite_difference(sys, t, y, f0, weights, stats)
    }

    fn finite_difference<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        y: &[f64],
        f0: &[f64],
        weights: &ErrorWeights,
        stats: &mut Stats,
    ) -> Result<(), StateRefused> {
        let n = y.len();
        let relative = f64::EPSILON.sqrt() / weights.rtol();
        let colouring = self
            .colouring
            .get_or_insert_with(|| Colouring::new(n, &self.structure));
        self.matrix.set_zero();
        for group in &colouring.groups {
            for sign in [1.0, -1.0] {
                self.perturbed.copy_from_slice(y);
                for &j in group {
                    let delta = sign * relative * weights.weights()[j];
                    self.perturbed[j] = y[j] + delta;
                    // The increment actually represented in floating point.
                    self.increments[j] = self.perturbed[j] - y[j];
                }
                stats.jacobian_rhs_evals += 1;
                match sys.rhs(t, &self.perturbed, &mut self.f_perturbed) {
                    Ok(()) => break,
                    Err(refusal) if sign < 0.0 => return Err(refusal),
                    Err(_) => continue,
                }
            }
            for &j in group {
                let inv = 1.0 / self.increments[j];
                match &mut self.matrix {
                    Matrix::Dense(m) => {
                        for i in 0..n {
                            m[(i, j)] = (self.f_perturbed[i] - f0[i]) * inv;
                        }
                    }
                    Matrix::Banded(b) => {
                        for i in b.column_rows(j) {
                            // In band by construction of `column_rows`.
                            let _ = b.set(i, j, (self.f_perturbed[i] - f0[i]) * inv);
                        }
                    }
                    Matrix::Sparse(s) => {
                        let start = s.pattern().col_ptr()[j];
                        let rows: Vec<usize> = s.pattern().column(j).to_vec();
                        let values = s.values_mut();
                        for (k, &i) in rows.iter().enumerate() {
                            values[start + k] = (self.f_perturbed[i] - f0[i]) * inv;
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    /// f_i = −(2 y_i − y_{i−1} − y_{i+1}) + y_i² (a discrete nonlinear diffusion), tridiagonal.
    struct Chain {
        n: usize,
        structure: JacobianStructure,
    }

    impl OdeSystem for Chain {
        fn dim(&self) -> usize {
            self.n
        }
        fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
            for i in 0..self.n {
                let left = if i > 0 { y[i - 1] } else { 0.0 };
                let right = if i + 1 < self.n { y[i + 1] } else { 0.0 };
                f[i] = left + right - 2.0 * y[i] + y[i] * y[i];
            }
            Ok(())
        }
        fn jacobian_structure(&self) -> JacobianStructure {
            self.structure.clone()
        }
    }

    #[test]
    fn banded_fd_jacobian_costs_three_evaluations_and_is_accurate() {
        let n = 300;
        let sys = Chain {
            n,
            structure: JacobianStructure::Banded { lower: 1, upper: 1 },
        };
        let y: Vec<f64> = (0..n).map(|i| 1.0 + 0.5 * (i as f64 * 0.1).sin()).collect();
        let mut f0 = vec![0.0; n];
        sys.rhs(0.0, &y, &mut f0).unwrap();
        let mut cache = JacobianCache::new(&sys);
        let mut stats = Stats::default();
        let mut weights = ErrorWeights::new(1e-6, crate::Tolerance::Scalar(1e-8), n);
        weights.update(&y);
        cache
            .evaluate(&sys, 0.0, &y, &f0, &weights, &mut stats)
            .unwrap();
        assert_eq!(stats.jacobian_rhs_evals, 3);
        let j = cache.matrix();
        for i in 0..n {
            // Forward differences with δ = sqrt(ε)(|y| + 1e-2) ≤ 2.3e-8: truncation δ·|f''|/2 ≤
            // 2.3e-8 (f'' = 2) plus round-off 2ε|f|/δ ≤ 1e-7 for |f| ≤ 4.
            assert_abs_diff_eq!(j.get(i, i), (-2.0 + 2.0 * y[i]), epsilon = 2e-7);
            if i > 0 {
                assert_abs_diff_eq!(j.get(i, i - 1), 1.0, epsilon = 2e-7);
            }
        }
    }
}
