//! Starting (and restarting) the integration, and refreshing the Jacobian.
//!
//! An order-1 start needs `D_1 = h y'(t_0)` with `M y'(t_0) = f(t_0, y_0)`: `y' = f` for
//! `M = I`; `y'_i = f_i / m_i` on the differential rows of a diagonal `M` and `0` on its
//! algebraic rows; for a general `M` the LU factorisation of `M` (the iteration matrix with
//! `c = 1`, `J = 0`), or `y' = 0` if `M` is singular. Only the predictor depends on `y'`.

use super::Bdf;
use crate::initial_step::initial_step;
use crate::SolverError;
use mol_core::{MassMatrix, Matrix, OdeSystem, StateRefused};

impl Bdf {
    /// Order-1 start from the state `D_0` at `t`; `span` bounds the initial step.
    pub(super) fn start<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        span: f64,
    ) -> Result<(), SolverError> {
        let y0 = self.diffs.row(0).to_vec();
        self.stats.rhs_evals += 1;
        if let Err(refusal) = sys.rhs(self.t, &y0, &mut self.work.f) {
            self.stats.refusals += 1;
            return Err(SolverError::PersistentRefusal {
                t: self.t,
                refusals: 1,
                refusal,
            });
        }
        if let Some(index) = self.work.f.iter().position(|v| !v.is_finite()) {
            return Err(SolverError::NonFinite { t: self.t, index });
        }
        self.f_current = true;
        let f0 = self.work.f.clone();
        let yp = self.initial_derivative(sys, &f0);
        self.weights.update(&y0);
        let h = match (self.options.fixed_step, self.options.initial_step) {
            (Some(h), _) => h,
            (None, Some(h)) => h.min(self.options.max_step),
            (None, None) => initial_step(
                sys,
                self.t,
                &y0,
                &f0,
                1,
                &self.weights,
                span,
                self.options.max_step,
                &mut self.stats,
            )?,
        };
        self.diffs.start(&y0, h, &yp);
        self.h = h;
        self.order = 1;
        self.n_equal_steps = 0;
        self.needs_start = false;
        Ok(())
    }

    /// Start at order `k = min(len − 1, cap)` from `history[j] = y(t − j h)`.
    pub(super) fn start_from_history(&mut self, h: f64, history: &[Vec<f64>]) {
        let k = (history.len() - 1).min(self.order_cap());
        self.diffs.load_history(&history[..=k]);
        self.order = k;
        self.h = h;
        if let Some(hf) = self.options.fixed_step {
            self.diffs.rescale(k, hf / h);
            self.h = hf;
        }
        self.n_equal_steps = 0;
        self.needs_start = false;
    }

    /// `y'(t_0)` from `M y' = f0` (see the module documentation).
    fn initial_derivative<S: OdeSystem + ?Sized>(&mut self, sys: &S, f0: &[f64]) -> Vec<f64> {
        match sys.mass() {
            MassMatrix::Identity => f0.to_vec(),
            MassMatrix::Diagonal(m) => f0
                .iter()
                .zip(m)
                .map(|(&f, &mi)| if mi == 0.0 { 0.0 } else { f / mi })
                .collect(),
            mass @ MassMatrix::General(_) => {
                let zero = Matrix::zeros(f0.len(), self.jac.structure());
                self.stats.lu_factorisations += 1;
                self.lu_c = None;
                let mut yp = f0.to_vec();
                let solved = self
                    .lu
                    .factor(1.0, mass, &zero)
                    .and_then(|()| self.lu.solve_in_place(&mut yp));
                if solved.is_ok() && yp.iter().all(|v| v.is_finite()) {
                    yp
                } else {
                    vec![0.0; f0.len()]
                }
            }
        }
    }

    /// Evaluates `J(t_n, y_n)` (with weights at `y_n` for the difference increments) and
    /// invalidates the LU factorisation. Returns the refusal if the system refused the state.
    pub(super) fn refresh_jacobian<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
    ) -> Option<StateRefused> {
        let y = self.diffs.row(0);
        self.weights.update(y);
        if self.jac.is_analytic() != Some(true) && !self.f_current {
            // f(t_n, y_n) for the differences (an analytic Jacobian does not need it).
            self.stats.jacobian_rhs_evals += 1;
            if let Err(refusal) = sys.rhs(self.t, y, &mut self.work.f) {
                self.stats.refusals += 1;
                return Some(refusal);
            }
            self.f_current = true;
        }
        if let Err(refusal) =
            self.jac
                .evaluate(sys, self.t, y, &self.work.f, &self.weights, &mut self.stats)
        {
            self.stats.refusals += 1;
            return Some(refusal);
        }
        self.jac_valid = true;
        self.jac_current = true;
        self.jac_age = 0;
        self.lu_c = None;
        None
    }
}
