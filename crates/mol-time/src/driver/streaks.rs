//! The failed attempts of one step, counted in a row, and the error that ends the step when a
//! budget runs out.
//!
//! * A refused state is retried with a smaller step; `max_refusals` refusals in a row (or one in
//!   fixed-step mode, where the step cannot shrink) end the step with
//!   [`SolverError::PersistentRefusal`].
//! * A Newton failure (divergence or slow convergence, a non-finite iterate, a singular
//!   iteration matrix) is retried with a fresh Jacobian or a smaller step; `max_newton_failures`
//!   failures in a row end the step with [`SolverError::NewtonFailure`],
//!   [`SolverError::NonFinite`] or [`SolverError::Linalg`] after the kind of the last one. In
//!   fixed-step mode a failure with a fresh Jacobian ends it at once.
//!
//! Error-test rejections are counted too (BDF lowers its order from the second one on), but
//! bounded only by the step budget `max_steps`.

use super::{Failure, Plan};
use crate::{Options, SolverError};
use mol_core::StateRefused;

/// Consecutive failures within one step.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Streaks {
    refusals: usize,
    last_refusal: Option<StateRefused>,
    newton: usize,
    error_tests: usize,
}

impl Streaks {
    /// Whether an attempt of this step has failed already (RADAU5's `REJECT`).
    pub(crate) fn retrying(&self) -> bool {
        self.refusals + self.newton + self.error_tests > 0
    }

    /// Error-test rejections so far in this step.
    pub(crate) fn error_tests(&self) -> usize {
        self.error_tests
    }

    /// Refusals so far in this step.
    pub(crate) fn refusals(&self) -> usize {
        self.refusals
    }

    /// The refusal of the latest refused attempt of this step, if any.
    pub(crate) fn last_refusal(&self) -> Option<StateRefused> {
        self.last_refusal
    }

    /// Counts an error-test rejection.
    pub(crate) fn rejected(&mut self) {
        self.error_tests += 1;
    }

    /// Counts a failed attempt; the error that ends the step, if a budget has run out.
    /// `jacobian_fresh` tells whether the attempt used a Jacobian of the current state.
    pub(crate) fn failed(
        &mut self,
        failure: &Failure,
        plan: &Plan,
        jacobian_fresh: bool,
        options: &Options,
    ) -> Result<(), SolverError> {
        let t = plan.t;
        match failure {
            Failure::Refused(refusal) => {
                self.refusals += 1;
                self.last_refusal = Some(*refusal);
                if plan.fixed || self.refusals > options.max_refusals {
                    return Err(SolverError::PersistentRefusal {
                        t,
                        refusals: self.refusals,
                        refusal: *refusal,
                    });
                }
            }
            Failure::NewtonFailed { non_finite, .. } => {
                self.newton += 1;
                if self.newton_exhausted(plan, jacobian_fresh, options) {
                    return Err(match non_finite {
                        Some(index) => SolverError::NonFinite { t, index: *index },
                        None => SolverError::NewtonFailure {
                            t,
                            h: plan.h,
                            failures: self.newton,
                        },
                    });
                }
            }
            Failure::Singular(source) => {
                self.newton += 1;
                if self.newton_exhausted(plan, jacobian_fresh, options) {
                    return Err(SolverError::Linalg {
                        t,
                        source: source.clone(),
                    });
                }
            }
        }
        Ok(())
    }

    fn newton_exhausted(&self, plan: &Plan, jacobian_fresh: bool, options: &Options) -> bool {
        self.newton > options.max_newton_failures || (plan.fixed && jacobian_fresh)
    }
}
