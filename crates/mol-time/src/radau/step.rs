//! One accepted step of [`Radau5`]: the attempt loop with RADAU5's decisions (Hairer & Wanner,
//! *Solving ODEs II*, §IV.8, and the flow of RADAU5's core routine):
//!
//! 1. clip `h` so as not to pass the stop time (a remainder below `1.0001 h` is taken whole);
//! 2. evaluate the Jacobian if required, factorise both iteration matrices if `h` changed;
//! 3. extrapolate starting values from the last collocation polynomial and run Newton;
//! 4. estimate the error; accept if `err < 1`, else shrink and retry;
//! 5. after acceptance, propose `h_new`; keep the Jacobian if `θ ≤ θ̄`, and keep `h` (and the
//!    factorisations) if also `h_new/h ∈ [quot1, quot2]`.

use super::newton::{self, NewtonControl, Outcome};
use super::solver::{Radau5, MAX_SINGULAR};
use crate::{step_floor, SolverError};
use mol_core::{OdeSystem, StateRefused};
use mol_linalg::LinalgError;

/// Step reduction after a refusal, a Newton failure or a singular matrix (RADAU5's 0.5).
const FAILURE_FACTOR: f64 = 0.5;
/// Step reduction after an error-test failure of the very first step (RADAU5's 0.1).
const FIRST_REJECTION_FACTOR: f64 = 0.1;

/// Why an attempt was abandoned before the error test.
enum Failure {
    Refused(StateRefused),
    Newton {
        factor: f64,
        non_finite: Option<usize>,
    },
    Singular(LinalgError),
}

/// Consecutive failures within one call of `advance`.
#[derive(Default)]
struct Streak {
    refusals: usize,
    last_refusal: Option<mol_core::StateRefused>,
    newton: usize,
    singular: usize,
}

impl Radau5 {
    /// Advances by one accepted step without passing `t_stop`.
    pub(super) fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_stop: f64,
    ) -> Result<(), SolverError> {
        crate::check_stop_time(self.t, t_stop)?;
        if !self.prepared {
            self.prepare(sys)?;
        }
        let fixed = self.options.fixed_step.is_some();
        let mut h = self.h;
        let mut streak = Streak::default();
        loop {
            let t = self.t;
            let last = t + 1.0001 * h >= t_stop;
            let h_try = if last { t_stop - t } else { h };
            self.options.check_wall_clock(t)?;
            self.attempts += 1;
            if self.attempts > self.options.max_steps {
                return Err(SolverError::TooManySteps {
                    t,
                    max_steps: self.options.max_steps,
                });
            }
            let floor = step_floor(self.options.min_step, t);
            if h_try < floor && !last {
                return Err(SolverError::StepSizeTooSmall {
                    t,
                    h: h_try,
                    h_min: floor,
                    last_refusal: streak.last_refusal,
                });
            }
            let failure = match self.attempt(sys, h_try)? {
                Ok(Some(err)) if err >= 1.0 => {
                    // Error-test failure.
                    self.stats.rejected_steps += 1;
                    h = if self.has_step {
                        self.controller.propose(h_try, err, self.last_iterations)
                    } else {
                        h_try * FIRST_REJECTION_FACTOR
                    };
                    self.after_rejection();
                    continue;
                }
                Ok(err) => match self.accept(sys, h_try, last, t_stop, err) {
                    Ok(()) => return Ok(()),
                    Err(failure) => failure,
                },
                Err(failure) => failure,
            };
            // An attempt abandoned before (or at) acceptance.
            match failure {
                Failure::Refused(refusal) => {
                    streak.refusals += 1;
                    streak.last_refusal = Some(refusal);
                    if fixed || streak.refusals > self.options.max_refusals {
                        return Err(SolverError::PersistentRefusal {
                            t,
                            refusals: streak.refusals,
                            refusal,
                        });
                    }
                    h = h_try * FAILURE_FACTOR;
                    self.reject = true;
                }
                Failure::Newton { factor, non_finite } => {
                    self.stats.newton_failures += 1;
                    streak.newton += 1;
                    let exhausted = streak.newton > self.options.max_newton_failures
                        || (fixed && self.jacobian_fresh);
                    if exhausted {
                        return Err(match non_finite {
                            Some(index) => SolverError::NonFinite { t, index },
                            None => SolverError::NewtonFailure {
                                t,
                                h: h_try,
                                failures: streak.newton,
                            },
                        });
                    }
                    h = if fixed { h_try } else { h_try * factor };
                    self.after_rejection();
                }
                Failure::Singular(source) => {
                    streak.singular += 1;
                    if fixed || streak.singular >= MAX_SINGULAR {
                        return Err(SolverError::Linalg { t, source });
                    }
                    h = h_try * FAILURE_FACTOR;
                    self.after_rejection();
                }
            }
        }
    }

    /// After a rejected attempt: refresh the Jacobian unless it was evaluated at this state.
    fn after_rejection(&mut self) {
        self.reject = true;
        if !self.jacobian_fresh {
            self.need_jacobian = true;
        }
    }

    /// One attempt with step `h`: Jacobian, factorisations, Newton and (in adaptive mode) the
    /// error estimate, returned as `Some(err)`; `None` in fixed-step mode.
    fn attempt<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        h: f64,
    ) -> Result<Result<Option<f64>, Failure>, SolverError> {
        let t = self.t;
        if self.need_jacobian {
            let evaluated =
                self.jacobian
                    .evaluate(sys, t, &self.y, &self.f0, &self.weights, &mut self.stats);
            if let Err(refusal) = evaluated {
                // The Jacobian is evaluated at the accepted state: a smaller step cannot help.
                self.stats.refusals += 1;
                return Err(SolverError::PersistentRefusal {
                    t,
                    refusals: 1,
                    refusal,
                });
            }
            self.need_jacobian = false;
            self.jacobian_fresh = true;
            self.lu_h = None;
        }
        if self.lu_h != Some(h) {
            self.lu_h = None;
            let factored = self
                .lu
                .factor(h, sys.mass(), self.jacobian.matrix(), &mut self.stats);
            match factored {
                Ok(()) => self.lu_h = Some(h),
                Err(e @ LinalgError::Singular { .. }) => return Ok(Err(Failure::Singular(e))),
                Err(source) => return Err(SolverError::Linalg { t, source }),
            }
        }
        if self.has_step {
            self.dense.extrapolate(h / self.h_last, &mut self.newton.z);
        } else {
            self.newton.z.iter_mut().for_each(|z| z.fill(0.0));
        }
        let control = NewtonControl {
            kappa: self.kappa,
            max_iterations: self.radau.max_newton_iterations,
            theta_reuse: self.radau.jacobian_reuse_threshold,
            allow_step_reduction: self.options.fixed_step.is_none(),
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
            &mut self.stats,
        )
        .map_err(|source| SolverError::Linalg { t, source })?;
        match outcome {
            Outcome::Converged { iterations, theta } => {
                self.last_iterations = iterations;
                self.last_theta = theta;
            }
            Outcome::Slow { factor } => {
                return Ok(Err(Failure::Newton {
                    factor,
                    non_finite: None,
                }))
            }
            Outcome::Diverged => {
                return Ok(Err(Failure::Newton {
                    factor: FAILURE_FACTOR,
                    non_finite: None,
                }))
            }
            Outcome::NonFinite { index } => {
                return Ok(Err(Failure::Newton {
                    factor: FAILURE_FACTOR,
                    non_finite: Some(index),
                }))
            }
            Outcome::Refused(refusal) => return Ok(Err(Failure::Refused(refusal))),
        }
        for k in 0..self.y.len() {
            self.y_new[k] = self.y[k] + self.newton.z[2][k];
        }
        if self.options.fixed_step.is_some() {
            return Ok(Ok(None));
        }
        let second = !self.has_step || self.reject;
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
                &mut self.stats,
            )
            .map_err(|source| SolverError::Linalg { t, source })?;
        if !err.is_finite() {
            return Ok(Err(Failure::Newton {
                factor: FAILURE_FACTOR,
                non_finite: Some(self.estimator.first_non_finite().unwrap_or(0)),
            }));
        }
        Ok(Ok(Some(err)))
    }

    /// Accepts the attempt held in `y_new` and the stages (error `err`, `None` in fixed-step
    /// mode), unless `f` refuses or is not finite at the new state.
    fn accept<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        h: f64,
        last: bool,
        t_stop: f64,
        err: Option<f64>,
    ) -> Result<(), Failure> {
        let t_new = if last { t_stop } else { self.t + h };
        self.stats.rhs_evals += 1;
        if let Err(refusal) = sys.rhs(t_new, &self.y_new, &mut self.f_new) {
            self.stats.refusals += 1;
            return Err(Failure::Refused(refusal));
        }
        let non_finite = self
            .y_new
            .iter()
            .chain(&self.f_new)
            .position(|v| !v.is_finite());
        if let Some(index) = non_finite {
            return Err(Failure::Newton {
                factor: FAILURE_FACTOR,
                non_finite: Some(index % self.y.len()),
            });
        }
        self.stats.accepted_steps += 1;
        self.t_previous = self.t;
        self.t = t_new;
        std::mem::swap(&mut self.y, &mut self.y_new);
        std::mem::swap(&mut self.f0, &mut self.f_new);
        self.dense.update(&self.newton.z);
        self.h_last = h;
        self.has_step = true;
        self.jacobian_fresh = false;
        self.weights.update(&self.y);
        let theta = self.last_theta;
        let keep_jacobian = theta <= self.radau.jacobian_reuse_threshold;
        if !keep_jacobian {
            self.need_jacobian = true;
        }
        if let Some(err) = err {
            let mut h_new = self
                .controller
                .accepted(h, err, self.last_iterations)
                .min(self.options.max_step);
            if self.reject {
                h_new = h_new.min(h);
            }
            let ratio = h_new / h;
            let keep_step = keep_jacobian
                && ratio >= self.radau.keep_step_lower
                && ratio <= self.radau.keep_step_upper;
            self.h = if keep_step { h } else { h_new };
        }
        self.reject = false;
        Ok(())
    }
}
