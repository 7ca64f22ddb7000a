//! Starting (and restarting) the integration, and evaluating the Jacobian.
//!
//! An order-1 start needs `D_1 = h y'(t_0)` with `M y'(t_0) = f(t_0, y_0)`
//! ([`crate::initial_slope`]); only the predictor depends on `y'`.

use super::Bdf;
use crate::initial_slope::initial_slope;
use crate::SolverError;
use mol_core::{OdeSystem, StateRefused};

impl Bdf {
    /// Order-1 start from the state `D_0` at `t`; `span` bounds the initial step.
    pub(super) fn start_order_one<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        span: f64,
    ) -> Result<(), SolverError> {
        self.core.start(
            sys,
            self.diffs.row(0),
            &mut self.work.f,
            &mut self.weights,
            1,
            span,
        )?;
        self.f_current = true;
        initial_slope(
            sys.mass(),
            self.jac.structure(),
            &self.work.f,
            &mut self.lu,
            &mut self.core,
            &mut self.work.d,
        );
        let h = self.core.h;
        self.diffs.restart(h, &self.work.d);
        self.spacing = h;
        self.order = 1;
        self.n_equal_steps = 0;
        Ok(())
    }

    /// Start at order `k = min(len − 1, cap)` from `history[j] = y(t − j h)`.
    pub(super) fn start_from_history(&mut self, h: f64, history: &[Vec<f64>]) {
        let k = (history.len() - 1).min(self.order_cap());
        self.diffs.load_history(&history[..=k]);
        self.order = k;
        self.spacing = h;
        if let Some(hf) = self.core.options.fixed_step {
            self.diffs.rescale(k, hf / h);
            self.spacing = hf;
        }
        self.core.h = self.spacing;
        self.n_equal_steps = 0;
        self.core.needs_start = false;
    }

    /// Evaluates `J(t_n, y_n)`, with weights at `y_n` for the difference increments and
    /// `f(t_n, y_n)` (which BDF does not otherwise compute) for the differences.
    pub(super) fn jacobian_at_state<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
    ) -> Result<(), StateRefused> {
        let t = self.core.t;
        let y = self.diffs.row(0);
        let stats = &mut self.core.stats;
        self.weights.update(y);
        if self.jac.is_analytic() != Some(true) && !self.f_current {
            stats.jacobian_rhs_evals += 1;
            if let Err(refusal) = sys.rhs(t, y, &mut self.work.f) {
                stats.refusals += 1;
                return Err(refusal);
            }
            self.f_current = true;
        }
        if let Err(refusal) = self
            .jac
            .evaluate(sys, t, y, &self.work.f, &self.weights, stats)
        {
            stats.refusals += 1;
            return Err(refusal);
        }
        Ok(())
    }
}
