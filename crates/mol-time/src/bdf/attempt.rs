//! One accepted step: attempts, the reaction to each kind of failure, and the error test.
//! (The policies are described in the module documentation of [`super`].)

use super::Bdf;
use crate::newton::{solve_stage, NewtonOutcome, StageProblem};
use crate::{step_floor, SolverError};
use mol_core::{OdeSystem, StateRefused};
use mol_linalg::LinalgError;

/// A stop time closer than this fraction of `h` after the end of the step is reached exactly
/// (so that fixed steps do not leave a round-off sliver before the stop time).
const SNAP: f64 = 1e-8;

/// Result of one step attempt.
enum Outcome {
    /// Accepted with scaled error `err` and step safety factor `safety`.
    Accepted { err: f64, safety: f64 },
    /// Rejected by the error test.
    ErrorTest { err: f64, safety: f64 },
    /// The system refused a state.
    Refused(StateRefused),
    /// The corrector could not be solved.
    NewtonFailed(Failure),
}

/// Why the corrector failed.
enum Failure {
    Diverged,
    NonFinite(usize),
    Singular(LinalgError),
}

impl Bdf {
    /// Advances by one accepted step, not past `t_stop`.
    pub(super) fn advance<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        t_stop: f64,
    ) -> Result<(), SolverError> {
        crate::check_stop_time(self.t, t_stop)?;
        if self.needs_start {
            self.start(sys, t_stop - self.t)?;
        }
        let fixed = self.options.fixed_step;
        let mut refusals = 0;
        let mut last_refusal = None;
        let mut failures = 0;
        let mut error_test_failures = 0;
        loop {
            self.options.check_wall_clock(self.t)?;
            if self.attempts >= self.options.max_steps {
                return Err(SolverError::TooManySteps {
                    t: self.t,
                    max_steps: self.options.max_steps,
                });
            }
            let target = fixed.unwrap_or_else(|| self.h.min(self.options.max_step));
            let h = if self.t + target >= t_stop - SNAP * target {
                t_stop - self.t
            } else {
                target
            };
            self.set_step_size(h);
            let floor = step_floor(self.options.min_step, self.t);
            if h < floor {
                return Err(SolverError::StepSizeTooSmall {
                    t: self.t,
                    h,
                    h_min: floor,
                    last_refusal,
                });
            }
            self.attempts += 1;
            let refusal = match self.attempt(sys, fixed.is_some())? {
                Outcome::Accepted { err, safety } => {
                    self.select_order_and_step(err, safety);
                    return Ok(());
                }
                Outcome::ErrorTest { err, safety } => {
                    self.stats.rejected_steps += 1;
                    error_test_failures += 1;
                    let exponent = -1.0 / (self.order as f64 + 1.0);
                    let factor = (safety * (self.bdf.error_bias * err).powf(exponent))
                        .max(self.bdf.min_factor);
                    // From the second failure of a step on, the high-order history is
                    // suspect (a kink in the solution): drop one order, as CVODE does.
                    if error_test_failures >= 2 && self.order > 1 {
                        self.order -= 1;
                    }
                    self.set_step_size(h * factor);
                    continue;
                }
                Outcome::Refused(refusal) => refusal,
                Outcome::NewtonFailed(failure) => {
                    self.stats.newton_failures += 1;
                    self.newton.eta = 1.0;
                    failures += 1;
                    let fatal = failures > self.options.max_newton_failures
                        || (fixed.is_some() && self.jac_current);
                    if fatal {
                        return Err(match failure {
                            Failure::Diverged => SolverError::NewtonFailure {
                                t: self.t,
                                h,
                                failures,
                            },
                            Failure::NonFinite(index) => {
                                SolverError::NonFinite { t: self.t, index }
                            }
                            Failure::Singular(source) => SolverError::Linalg { t: self.t, source },
                        });
                    }
                    if self.jac_current {
                        self.set_step_size(h * self.bdf.newton_failure_factor);
                        continue;
                    }
                    // A stale Jacobian: refresh it and retry with the same step.
                    match self.refresh_jacobian(sys) {
                        None => continue,
                        Some(refusal) => refusal,
                    }
                }
            };
            refusals += 1;
            last_refusal = Some(refusal);
            if fixed.is_some() || refusals > self.options.max_refusals {
                return Err(SolverError::PersistentRefusal {
                    t: self.t,
                    refusals,
                    refusal,
                });
            }
            self.set_step_size(h * self.bdf.refusal_factor);
        }
    }

    /// Changes the spacing of the difference array to `h`.
    pub(super) fn set_step_size(&mut self, h: f64) {
        if h != self.h {
            self.diffs.rescale(self.order, h / self.h);
            self.h = h;
            self.n_equal_steps = 0;
        }
    }

    /// One attempt of a step of size `self.h` at order `self.order`.
    fn attempt<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        fixed: bool,
    ) -> Result<Outcome, SolverError> {
        let (k, h) = (self.order, self.h);
        let t_new = self.t + h;
        let too_old = !self.jac_current
            && self
                .bdf
                .max_jacobian_age
                .is_some_and(|age| self.jac_age >= age);
        if !self.jac_valid || too_old {
            if let Some(refusal) = self.refresh_jacobian(sys) {
                return Ok(Outcome::Refused(refusal));
            }
        }
        let c = self.coeffs.alpha[k] / h;
        let refactor = match self.lu_c {
            None => true,
            Some(c_lu) if fixed => c != c_lu,
            Some(c_lu) => (c / c_lu - 1.0).abs() > self.bdf.lu_refresh_ratio,
        };
        if refactor {
            self.stats.lu_factorisations += 1;
            if let Err(e) = self.lu.factor(c, sys.mass(), self.jac.matrix()) {
                self.lu_c = None;
                return Ok(Outcome::NewtonFailed(Failure::Singular(e)));
            }
            self.lu_c = Some(c);
        }
        let w = &mut self.work;
        self.diffs
            .predict(k, &self.coeffs, &mut w.y_pred, &mut w.psi);
        // History term of the shared corrector: c·M(z − (y_pred − ψ)) = f(t, z).
        for (p, &y) in w.psi.iter_mut().zip(&w.y_pred) {
            *p = y - *p;
        }
        self.weights.update(&w.y_pred);
        w.z.copy_from_slice(&w.y_pred);
        let settings = if fixed {
            self.bdf.fixed_step_newton
        } else {
            self.bdf.newton
        };
        let stage = StageProblem {
            t: t_new,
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
            settings,
            &mut self.newton,
            &mut self.stats,
        )
        .map_err(|source| SolverError::Linalg { t: self.t, source })?;
        let iterations = match outcome {
            NewtonOutcome::Converged { iterations, .. } => iterations,
            NewtonOutcome::Diverged { .. } => return Ok(Outcome::NewtonFailed(Failure::Diverged)),
            NewtonOutcome::Refused(refusal) => return Ok(Outcome::Refused(refusal)),
            NewtonOutcome::NonFinite { index } => {
                return Ok(Outcome::NewtonFailed(Failure::NonFinite(index)))
            }
        };
        for ((d, &z), &p) in w.d.iter_mut().zip(&w.z).zip(&w.y_pred) {
            *d = z - p;
        }
        let (mut err, mut safety) = (0.0, 1.0);
        if !fixed {
            self.weights.update_max(self.diffs.row(0), &w.z);
            err = self.coeffs.error_const[k] * self.weights.norm(&w.d);
            let budget = settings.max_iterations as f64;
            safety = 0.9 * (2.0 * budget + 1.0) / (2.0 * budget + iterations as f64);
            if err > 1.0 {
                return Ok(Outcome::ErrorTest { err, safety });
            }
        }
        self.stats.accepted_steps += 1;
        self.t_prev = self.t;
        self.t = t_new;
        self.diffs.accept(k, &w.d);
        self.n_equal_steps += 1;
        self.jac_current = false;
        self.f_current = false;
        self.jac_age += 1;
        self.dense.store(self.t, h, k, &self.diffs);
        Ok(Outcome::Accepted { err, safety })
    }
}
