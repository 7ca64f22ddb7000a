//! One attempt of [`Radau5`] for the driver ([`crate::driver`]), with RADAU5's decisions
//! (Hairer & Wanner, *Solving ODEs II*, §IV.8, and the flow of RADAU5's core routine):
//!
//! 1. both iteration matrices are factorised for `h` (the driver asks the Jacobian policy);
//! 2. starting values are extrapolated from the last collocation polynomial and Newton runs;
//! 3. the error is estimated; the attempt is accepted if `err < 1`, otherwise rejected with the
//!    controller's proposal (`h/10` at the very first step);
//! 4. the accepted attempt is committed once `f(t_{n+1}, y_{n+1})` is finite and not refused;
//!    then `h_new` is proposed: never larger than `h` right after a failed attempt, and `h`
//!    (with both factorisations) kept when the Jacobian is kept and `h_new/h` lies in the hold
//!    band. A Newton failure halves `h` (or shrinks it by RADAU5's predicted factor when the
//!    iteration converged too slowly), with a fresh Jacobian unless it is fresh already.

use super::coefficients::GAMMA;
use super::newton::{self, NewtonControl, Outcome as NewtonOutcome};
use super::solver::Radau5;
use crate::driver::{self, Core, Failure, FailureRatios, Outcome, Plan, StepMethod};
use crate::SolverError;
use mol_core::{OdeSystem, StateRefused};
use mol_linalg::LinalgError;

/// Step reduction after an error-test failure of the very first step (RADAU5's 0.1).
const FIRST_REJECTION_FACTOR: f64 = 0.1;

impl StepMethod for Radau5 {
    /// RADAU5 halves the step after every Newton failure, refreshing a stale Jacobian too.
    const SHRINKS_AFTER_STALE_FAILURE: bool = true;

    fn core(&self) -> &Core {
        &self.core
    }

    fn core_mut(&mut self) -> &mut Core {
        &mut self.core
    }

    /// Evaluates `f(t, y)` at the installed state and selects the first step size; Hairer's
    /// `HINIT` uses order 3, the order of the embedded estimate.
    fn start<S: OdeSystem + ?Sized>(&mut self, sys: &S, span: f64) -> Result<(), SolverError> {
        self.core
            .start(sys, &self.y, &mut self.f0, &mut self.weights, 3, span)
    }

    fn evaluate_jacobian<S: OdeSystem + ?Sized>(&mut self, sys: &S) -> Result<(), StateRefused> {
        let core = &mut self.core;
        let evaluated = self.jacobian.evaluate(
            sys,
            core.t,
            &self.y,
            &self.f0,
            &self.weights,
            &mut core.stats,
        );
        if evaluated.is_err() {
            core.stats.refusals += 1;
        }
        evaluated
    }

    fn shift(&self, plan: &Plan) -> f64 {
        GAMMA / plan.h
    }

    fn factorise<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        plan: &Plan,
    ) -> Result<(), LinalgError> {
        self.lu.factor(
            plan.h,
            sys.mass(),
            self.jacobian.matrix(),
            &mut self.core.stats,
        )
    }

    fn attempt<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        plan: &Plan,
    ) -> Result<Outcome, SolverError> {
        let (t, h) = (plan.t, plan.h);
        if self.has_step {
            self.dense.extrapolate(h / self.h_last, &mut self.newton.z);
        } else {
            self.newton.z.iter_mut().for_each(|z| z.fill(0.0));
        }
        let control = NewtonControl {
            kappa: self.kappa,
            max_iterations: self.radau.newton.max_iterations,
            theta_reuse: self.radau.jacobian.max_rate.unwrap_or(0.0),
            allow_step_reduction: !plan.fixed,
        };
        let outcome = newton::solve(
            sys,
            t,
            h,
            &self.y,
            &self.weights,
            &self.lu,
            &control,
            &mut self.newton,
            &mut self.core.stats,
        )
        .map_err(|source| SolverError::Linalg { t, source })?;
        let theta = match outcome {
            NewtonOutcome::Converged { iterations, theta } => {
                self.last_iterations = iterations;
                theta
            }
            NewtonOutcome::Slow { factor } => {
                return Ok(Outcome::Failed(Failure::NewtonFailed {
                    factor: Some(factor),
                    non_finite: None,
                }))
            }
            NewtonOutcome::Diverged => return Ok(Outcome::Failed(Failure::DIVERGED)),
            NewtonOutcome::NonFinite { index } => {
                return Ok(Outcome::Failed(Failure::non_finite(index)))
            }
            NewtonOutcome::Refused(refusal) => {
                return Ok(Outcome::Failed(Failure::Refused(refusal)))
            }
        };
        for k in 0..self.y.len() {
            self.y_new[k] = self.y[k] + self.newton.z[2][k];
        }
        if plan.fixed {
            return Ok(Outcome::Accepted {
                err: 0.0,
                rate: theta,
            });
        }
        let second = !self.has_step || plan.retry;
        let err = self
            .estimator
            .estimate(
                sys,
                t,
                h,
                &self.y,
                &self.f0,
                &self.newton.z,
                &self.lu,
                &self.weights,
                second,
                &mut self.core.stats,
            )
            .map_err(|source| SolverError::Linalg { t, source })?;
        Ok(if !err.is_finite() {
            let index = self.estimator.first_non_finite().unwrap_or(0);
            Outcome::Failed(Failure::non_finite(index))
        } else if err >= 1.0 {
            Outcome::Rejected { err }
        } else {
            Outcome::Accepted { err, rate: theta }
        })
    }

    /// Accepts the attempt held in `y_new` and the stages, unless `f` refuses or is not finite
    /// at the new state.
    fn commit<S: OdeSystem + ?Sized>(&mut self, sys: &S, plan: &Plan) -> Result<(), Failure> {
        let stats = &mut self.core.stats;
        stats.rhs_evals += 1;
        if let Err(refusal) = sys.rhs(plan.t_end, &self.y_new, &mut self.f_new) {
            stats.refusals += 1;
            return Err(Failure::Refused(refusal));
        }
        let non_finite = self
            .y_new
            .iter()
            .chain(&self.f_new)
            .position(|v| !v.is_finite());
        if let Some(index) = non_finite {
            return Err(Failure::non_finite(index % self.y.len()));
        }
        std::mem::swap(&mut self.y, &mut self.y_new);
        std::mem::swap(&mut self.f0, &mut self.f_new);
        self.dense.update(&self.newton.z);
        self.h_last = plan.h;
        self.has_step = true;
        self.weights.update(&self.y);
        Ok(())
    }

    fn next_step_size(&mut self, plan: &Plan, err: f64) -> f64 {
        if plan.fixed {
            return self.core.h;
        }
        let proposal = self.controller.accepted(plan.h, err, self.last_iterations);
        driver::one_step_next(&self.core, plan, proposal)
    }

    fn step_after_rejection(&mut self, plan: &Plan, err: f64, _rejections: usize) -> f64 {
        if self.has_step {
            self.controller.propose(plan.h, err, self.last_iterations)
        } else {
            plan.h * FIRST_REJECTION_FACTOR
        }
    }

    fn failure_ratios(&self) -> FailureRatios {
        let settings = &self.radau.controller_settings;
        FailureRatios {
            newton: settings.newton_failure_factor,
            refusal: settings.refusal_factor,
        }
    }

    fn state(&self) -> &[f64] {
        &self.y
    }

    fn dense_output(&self, t: f64, out: &mut [f64]) {
        if self.has_step {
            let s = (t - self.core.t) / self.h_last;
            self.dense.evaluate(&self.y, s, out);
        } else {
            out.copy_from_slice(&self.y);
        }
    }

    /// `f(t, y)` and the first step size are evaluated at the next step (the system is not
    /// at hand here); the Jacobian is kept, as stale.
    fn install(&mut self, y: &[f64]) {
        self.y.copy_from_slice(y);
        self.has_step = false;
        self.newton.eta = 1.0;
        self.controller.reset();
    }

    fn method_name(&self) -> &'static str {
        "radau5"
    }
}
