//! Embedded local error estimate of RADAU5 (Hairer & Wanner, *Solving ODEs II*, §IV.8,
//! eqs. (8.19)–(8.20)).
//!
//! The difference to the embedded solution `ŷ_{n+1} − y_{n+1} = γ₀h f(t_n, y_n) + Σ e_i Z_i`
//! is `O(h⁴)` but unbounded for stiff components; it is filtered through the real iteration
//! matrix already factorised for Newton:
//!
//! ```text
//!     err = (γ/h·M − J)⁻¹ [ f(t_n, y_n) + M (d₁Z₁ + d₂Z₂ + d₃Z₃)/h ],
//! ```
//!
//! (`d` in [`super::coefficients::D`]), which behaves like `O(h⁴)` for non-stiff components
//! and tends to zero for stiff ones. At the first step and after a rejection, if the estimate
//! says reject, it is replaced by the second filtered estimate
//!
//! ```text
//!     err' = (γ/h·M − J)⁻¹ [ f(t_n, y_n + err) + M (d₁Z₁ + d₂Z₂ + d₃Z₃)/h ],
//! ```
//!
//! which removes the spurious large values the first one can show for very stiff problems
//! with large `h` (the `hJ → ∞` limit of (8.20) is bounded only after this second filtering).
//! Both are measured in the weighted RMS norm with RADAU5's weights `atol + rtol|y_n|` from
//! the start of the step (not the `max(|y_n|, |y_{n+1}|)` variant of [`crate::norm`]), and
//! floored at `10⁻¹⁰` as in RADAU5.

use super::coefficients::D;
use super::newton::Factorisations;
use crate::norm::ErrorWeights;
use crate::Stats;
use mol_core::OdeSystem;
use mol_linalg::LinalgError;

/// Scratch of the error estimate.
#[derive(Debug, Clone)]
pub struct Estimator {
    combination: Vec<f64>,
    mass_part: Vec<f64>,
    err: Vec<f64>,
    stage: Vec<f64>,
    f: Vec<f64>,
}

impl Estimator {
    /// Scratch for dimension `n`.
    pub fn new(n: usize) -> Self {
        Self {
            combination: vec![0.0; n],
            mass_part: vec![0.0; n],
            err: vec![0.0; n],
            stage: vec![0.0; n],
            f: vec![0.0; n],
        }
    }

    /// The scaled error of the step `(t, y) → t + h` with stage increments `z`; `f0 = f(t, y)`.
    /// `second` enables the second estimate (first step, or after a rejection). A state the
    /// system refuses during the second estimate leaves the first estimate in place.
    #[allow(clippy::too_many_arguments)]
    pub fn estimate<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t: f64,
        h: f64,
        y: &[f64],
        f0: &[f64],
        z: &[Vec<f64>; 3],
        lu: &Factorisations,
        weights: &ErrorWeights,
        second: bool,
        stats: &mut Stats,
    ) -> Result<f64, LinalgError> {
        let n = y.len();
        for k in 0..n {
            self.combination[k] = (D[0] * z[0][k] + D[1] * z[1][k] + D[2] * z[2][k]) / h;
        }
        sys.mass().mul_vec(&self.combination, &mut self.mass_part);
        for k in 0..n {
            self.err[k] = f0[k] + self.mass_part[k];
        }
        lu.solve_real(&mut self.err)?;
        let mut err = weights.norm(&self.err).max(1e-10);
        if err >= 1.0 && second {
            for k in 0..n {
                self.stage[k] = y[k] + self.err[k];
            }
            stats.rhs_evals += 1;
            match sys.rhs(t, &self.stage, &mut self.f) {
                Ok(()) => {
                    for k in 0..n {
                        self.err[k] = self.f[k] + self.mass_part[k];
                    }
                    lu.solve_real(&mut self.err)?;
                    err = weights.norm(&self.err).max(1e-10);
                }
                Err(_) => stats.refusals += 1,
            }
        }
        Ok(err)
    }

    /// The first non-finite component of the last estimate, if any.
    pub fn first_non_finite(&self) -> Option<usize> {
        self.err.iter().position(|e| !e.is_finite())
    }
}
