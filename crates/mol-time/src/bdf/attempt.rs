//! One attempt of a BDF step for the driver ([`crate::driver`]): the corrector, the error test,
//! the commit, and the step sizes after a rejection. (The policies are described in the module
//! documentation of [`super`].)

use super::Bdf;
use crate::driver::{Core, Failure, FailureRatios, Outcome, Plan, StepMethod};
use crate::newton::{solve_stage, NewtonOutcome, StageProblem};
use crate::SolverError;
use mol_core::{OdeSystem, StateRefused};
use mol_linalg::LinalgError;

impl StepMethod for Bdf {
    /// CVODE retries a Newton failure with a stale Jacobian at the same step.
    const SHRINKS_AFTER_STALE_FAILURE: bool = false;

    fn core(&self) -> &Core {
        &self.core
    }

    fn core_mut(&mut self) -> &mut Core {
        &mut self.core
    }

    fn start<S: OdeSystem + ?Sized>(&mut self, sys: &S, span: f64) -> Result<(), SolverError> {
        self.start_order_one(sys, span)
    }

    fn evaluate_jacobian<S: OdeSystem + ?Sized>(&mut self, sys: &S) -> Result<(), StateRefused> {
        self.jacobian_at_state(sys)
    }

    fn shift(&self, plan: &Plan) -> f64 {
        self.coeffs.alpha[self.order] / plan.h
    }

    fn factorise<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        plan: &Plan,
    ) -> Result<(), LinalgError> {
        self.core.stats.lu_factorisations += 1;
        let factored = self
            .lu
            .factor(self.shift(plan), sys.mass(), self.jac.matrix());
        if factored.is_err() {
            self.newton.eta = 1.0;
        }
        factored
    }

    fn attempt<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        plan: &Plan,
    ) -> Result<Outcome, SolverError> {
        self.set_spacing(plan.h);
        let k = self.order;
        let c = self.shift(plan);
        let w = &mut self.work;
        self.diffs
            .predict(k, &self.coeffs, &mut w.y_pred, &mut w.psi);
        // History term of the shared corrector: c·M(z − (y_pred − ψ)) = f(t, z).
        for (p, &y) in w.psi.iter_mut().zip(&w.y_pred) {
            *p = y - *p;
        }
        self.weights.update(&w.y_pred);
        w.z.copy_from_slice(&w.y_pred);
        let limits = if plan.fixed {
            self.fixed_step_newton_limits
        } else {
            self.newton_limits
        };
        let stage = StageProblem {
            t: plan.t_end,
            c,
            psi: &w.psi,
            s: None,
        };
        let outcome = solve_stage(
            sys,
            &stage,
            &mut w.z,
            &self.lu,
            &self.weights,
            limits,
            &mut self.newton,
            &mut self.core.stats,
        )
        .map_err(|source| SolverError::Linalg { t: plan.t, source })?;
        let (iterations, rate) = match outcome {
            NewtonOutcome::Converged { iterations, rate } => (iterations, rate),
            NewtonOutcome::Refused(refusal) => {
                return Ok(Outcome::Failed(Failure::Refused(refusal)))
            }
            NewtonOutcome::Diverged => {
                self.newton.eta = 1.0;
                return Ok(Outcome::Failed(Failure::DIVERGED));
            }
            NewtonOutcome::NonFinite { index } => {
                self.newton.eta = 1.0;
                return Ok(Outcome::Failed(Failure::non_finite(index)));
            }
        };
        for ((d, &z), &p) in w.d.iter_mut().zip(&w.z).zip(&w.y_pred) {
            *d = z - p;
        }
        if plan.fixed {
            return Ok(Outcome::Accepted { err: 0.0, rate });
        }
        self.weights.update_max(self.diffs.row(0), &w.z);
        let err = self.coeffs.error_const[k] * self.weights.norm(&w.d);
        // scipy's iteration-dependent safety: fewer Newton iterations, bolder steps.
        let budget = limits.max_iterations as f64;
        self.safety = self.bdf.controller_settings.safety * (2.0 * budget + 1.0)
            / (2.0 * budget + iterations as f64);
        Ok(if err > 1.0 {
            Outcome::Rejected { err }
        } else {
            Outcome::Accepted { err, rate }
        })
    }

    fn commit<S: OdeSystem + ?Sized>(&mut self, _sys: &S, plan: &Plan) -> Result<(), Failure> {
        let k = self.order;
        self.diffs.accept(k, &self.work.d);
        self.n_equal_steps += 1;
        self.f_current = false;
        self.dense.store(plan.t_end, plan.h, k, &self.diffs);
        Ok(())
    }

    fn next_step_size(&mut self, plan: &Plan, err: f64) -> f64 {
        self.select_order_and_step(plan, err)
    }

    fn step_after_rejection(&mut self, plan: &Plan, err: f64, rejections: usize) -> f64 {
        let settings = &self.bdf.controller_settings;
        let exponent = -1.0 / (self.order as f64 + 1.0);
        let factor =
            (self.safety * (self.bdf.error_bias * err).powf(exponent)).max(settings.fac_min);
        // From the second failure of a step on, the high-order history is suspect (a kink in
        // the solution): drop one order, as CVODE does.
        if rejections >= 2 && self.order > 1 {
            self.order -= 1;
        }
        plan.h * factor
    }

    fn failure_ratios(&self) -> FailureRatios {
        let settings = &self.bdf.controller_settings;
        FailureRatios {
            newton: settings.newton_failure_factor,
            refusal: settings.refusal_factor,
        }
    }

    fn state(&self) -> &[f64] {
        self.diffs.row(0)
    }

    fn dense_output(&self, t: f64, out: &mut [f64]) {
        self.dense.evaluate(t, out);
    }

    fn install(&mut self, y: &[f64]) {
        let t = self.core.t;
        self.diffs.start(y, 0.0, y);
        self.dense.set_constant(t, y);
        self.f_current = false;
    }

    fn method_name(&self) -> &'static str {
        if self.bdf.ndf {
            "ndf"
        } else {
            "bdf"
        }
    }
}

impl Bdf {
    /// Changes the spacing of the difference array to `h`.
    pub(super) fn set_spacing(&mut self, h: f64) {
        if h != self.spacing {
            self.diffs.rescale(self.order, h / self.spacing);
            self.spacing = h;
            self.n_equal_steps = 0;
        }
    }
}
