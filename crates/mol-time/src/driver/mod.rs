//! The step driver: one loop for every method.
//!
//! A method ([`StepMethod`]) supplies one *attempt*: from the accepted state `(t_n, y_n)`, solve
//! the step equations for a given step size and judge the local error, ending in one
//! [`Outcome`]: accepted (with its error estimate), rejected by the error test, or failed
//! ([`Failure`]: a refused state, a Newton failure, a singular iteration matrix). The driver owns
//! everything around it, written once (the split OrdinaryDiffEq.jl makes between
//! `perform_step!` and its integrator loop, and argmin between a solver's `next_iter` and its
//! executor):
//!
//! 1. **Budgets**, checked before every attempt: the wall clock (`Options::wall_clock`) and the
//!    step budget, `Options::max_steps` counting *every* attempt (accepted, rejected, failed;
//!    RADAU5's `NSTEP`).
//! 2. **Stop time.** The attempt lands exactly on `t_stop` when the remaining interval is at most
//!    `1.0001` times the planned step (RADAU5's rule: a step is stretched by at most 0.01 %, and
//!    the error test still judges it); otherwise it takes the planned step.
//!    A stop time within the round-off `16 ε |t|` of the current time is reached without a
//!    step: the current state is relabelled (CVODE interpolates such a sliver).
//! 3. **Step floor.** An attempt below `max(min_step, 16 ε |t|)` ends the step with
//!    [`SolverError::StepSizeTooSmall`], naming the last refusal if one drove the steps down;
//!    the attempt landing on `t_stop` is exempt (`min_step` bounds the step-size control, not
//!    the distance to a stop time).
//! 4. **Jacobian and factorisation**, by the one policy of [`crate::jacobian_policy`]: the
//!    driver asks it before the attempt, has the method evaluate `J` or factorise `E`, and tells
//!    it the outcome.
//! 5. **Failures** ([`streaks`]): counted in a row and mapped to the typed error once a budget
//!    runs out; otherwise the step is retried, with `h` scaled by the method's ratio after a
//!    refusal, and after a Newton failure either retried at the same `h` with a fresh Jacobian
//!    (when the one used was stale, CVODE's rule) or with a smaller `h` (RADAU5 shrinks in both
//!    cases; see [`StepMethod::SHRINKS_AFTER_STALE_FAILURE`]).
//! 6. **Acceptance**: the method commits the attempt (which may still fail, e.g. Radau IIA's
//!    `f(t_{n+1}, y_{n+1})`), the driver advances the time and the statistics, and the method
//!    proposes the next step size.
//!
//! What a later capability needs plugs in here once, for every method: forward sensitivities
//! between a converged attempt and its commit (the method's factorisation of `E` is current
//! then), events after the commit, when the step's dense output is in place.

mod core;
mod streaks;

pub(crate) use self::core::Core;
pub(crate) use streaks::Streaks;

use crate::error::invalid;
use crate::stepper::check_state;
use crate::{SolverError, Stats, Stepper};
use mol_core::{OdeSystem, StateRefused};
use mol_linalg::LinalgError;

/// One attempt, as the driver plans it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Plan {
    /// Start of the step, `t_n`.
    pub(crate) t: f64,
    /// The step size attempted.
    pub(crate) h: f64,
    /// End of the step: `t + h`, or exactly the stop time when the step lands on it.
    pub(crate) t_end: f64,
    /// Whether the step was clipped to land on the stop time.
    pub(crate) lands: bool,
    /// The step size planned before the stop time clipped it.
    pub(crate) planned: f64,
    /// Whether an attempt of this step has failed already.
    pub(crate) retry: bool,
    /// Fixed-step mode.
    pub(crate) fixed: bool,
}

/// Why an attempt failed before (or at) its acceptance.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Failure {
    /// The system refused a state.
    Refused(StateRefused),
    /// Newton's iteration diverged, converged too slowly (`factor`: the method's own proposal
    /// for the next step ratio) or produced a non-finite value (`non_finite`: its component).
    NewtonFailed {
        factor: Option<f64>,
        non_finite: Option<usize>,
    },
    /// The iteration matrix was singular.
    Singular(LinalgError),
}

impl Failure {
    /// Newton's iteration failed (without a non-finite value or a proposal of its own).
    pub(crate) const DIVERGED: Failure = Failure::NewtonFailed {
        factor: None,
        non_finite: None,
    };

    /// A non-finite value in component `index`.
    pub(crate) fn non_finite(index: usize) -> Self {
        Failure::NewtonFailed {
            factor: None,
            non_finite: Some(index),
        }
    }
}

/// What one attempt ended in.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Outcome {
    /// The error test passed (or, in fixed-step mode, there is none: `err = 0`); `rate` is the
    /// contraction rate of the Newton iteration, for the Jacobian policy.
    Accepted { err: f64, rate: f64 },
    /// The error test failed with the scaled error `err > 1`.
    Rejected { err: f64 },
    /// The attempt could not be completed.
    Failed(Failure),
}

/// Step ratios after failed attempts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct FailureRatios {
    /// After a Newton failure that shrinks the step.
    pub(crate) newton: f64,
    /// After a refused state.
    pub(crate) refusal: f64,
}

/// One implicit method as the driver sees it (see the module documentation).
pub(crate) trait StepMethod {
    /// Whether a Newton failure with a stale Jacobian shrinks the step too (RADAU5), rather
    /// than retrying the same step with a fresh Jacobian (CVODE).
    const SHRINKS_AFTER_STALE_FAILURE: bool;

    /// The state shared with the driver.
    fn core(&self) -> &Core;
    /// The state shared with the driver, mutably.
    fn core_mut(&mut self) -> &mut Core;

    /// Starts at the installed state `core().t` (through [`Core::start`], which sets the first
    /// step size); `span` bounds the first step.
    fn start<S: OdeSystem + ?Sized>(&mut self, sys: &S, span: f64) -> Result<(), SolverError>;

    /// Evaluates the Jacobian at the accepted state `(t_n, y_n)`.
    fn evaluate_jacobian<S: OdeSystem + ?Sized>(&mut self, sys: &S) -> Result<(), StateRefused>;

    /// The shift `c` of the iteration matrix `E = c·M − J` the attempt `plan` needs.
    fn shift(&self, plan: &Plan) -> f64;

    /// Factorises the iteration matrix (or matrices) for the attempt `plan`, with the shift
    /// [`shift`](Self::shift) gives.
    fn factorise<S: OdeSystem + ?Sized>(&mut self, sys: &S, plan: &Plan)
        -> Result<(), LinalgError>;

    /// Solves the step equations of `plan` with the current factorisation and tests the error.
    fn attempt<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        plan: &Plan,
    ) -> Result<Outcome, SolverError>;

    /// Makes an accepted attempt the new state, or reports why the new state cannot be used.
    fn commit<S: OdeSystem + ?Sized>(&mut self, sys: &S, plan: &Plan) -> Result<(), Failure>;

    /// The step size the next step plans after the accepted attempt `plan` with scaled error
    /// `err` (the time and the Jacobian's state already advanced).
    fn next_step_size(&mut self, plan: &Plan, err: f64) -> f64;

    /// The step size after the error-test rejection number `rejections` (from 1) of this step,
    /// with scaled error `err`.
    fn step_after_rejection(&mut self, plan: &Plan, err: f64, rejections: usize) -> f64;

    /// Step ratios after failed attempts.
    fn failure_ratios(&self) -> FailureRatios;

    /// The accepted state `y_n`.
    fn state(&self) -> &[f64];

    /// The dense output at `t` into `out`, both already checked by
    /// [`Core::check_dense_output`].
    fn dense_output(&self, t: f64, out: &mut [f64]);

    /// Installs the state `y` after the driver's [`Core::restart`]: the step history is
    /// discarded, workspace and (as stale) the Jacobian are kept.
    fn install(&mut self, y: &[f64]);

    /// The method's name, e.g. `"bdf"`, `"radau5"`, `"esdirk436l2sa"`.
    fn method_name(&self) -> &'static str;
}

/// Every method is a [`Stepper`] through the driver: the interface is written once.
impl<M: StepMethod> Stepper for M {
    fn t(&self) -> f64 {
        self.core().t
    }
    fn y(&self) -> &[f64] {
        self.state()
    }
    fn t_previous(&self) -> f64 {
        self.core().t_previous
    }
    fn next_step_size(&self) -> f64 {
        self.core().next_step_size()
    }
    fn step<S: OdeSystem + ?Sized>(&mut self, sys: &S, t_stop: f64) -> Result<(), SolverError> {
        step(self, sys, t_stop)
    }
    fn interpolate(&self, t: f64, out: &mut [f64]) -> Result<(), SolverError> {
        self.core().check_dense_output(t, out)?;
        self.dense_output(t, out);
        Ok(())
    }
    fn stats(&self) -> &Stats {
        &self.core().stats
    }
    fn reset(&mut self, t: f64, y: &[f64]) -> Result<(), SolverError> {
        check_state("t", self.state().len(), t, y)?;
        self.core_mut().restart(t);
        self.install(y);
        Ok(())
    }
    fn name(&self) -> &'static str {
        self.method_name()
    }
}

/// The next step size of a one-step method (Radau IIA, SDIRK) after the accepted attempt
/// `plan`, from its controller's `proposal`: capped at `max_step`, never larger than the step
/// just taken right after a failed attempt (RADAU5), `plan.h` itself while the Jacobian is kept
/// and the ratio lies in the hold band ([`crate::JacobianReuse`]), and after a step clipped to
/// the stop time at least the step planned before the clip (which says nothing against it).
pub(crate) fn one_step_next(core: &Core, plan: &Plan, proposal: f64) -> f64 {
    let mut h = proposal.min(core.options.max_step);
    if plan.retry {
        h = h.min(plan.h);
    }
    h = core.jacobian.held_step(plan.h, h);
    if plan.lands {
        h = h.max(plan.planned);
    }
    h
}

/// Checks that a stop time lies ahead of the current time `t`.
fn check_stop_time(t: f64, t_stop: f64) -> Result<(), SolverError> {
    if t_stop > t {
        Ok(())
    } else {
        invalid("t_stop", t_stop, "greater than the current time")
    }
}

/// Advances `method` by one accepted step, not past `t_stop` (see the module documentation).
pub(crate) fn step<M: StepMethod, S: OdeSystem + ?Sized>(
    method: &mut M,
    sys: &S,
    t_stop: f64,
) -> Result<(), SolverError> {
    let t = method.core().t;
    check_stop_time(t, t_stop)?;
    if method.core_mut().reach_within_round_off(t_stop) {
        return Ok(());
    }
    if method.core().needs_start {
        method.start(sys, t_stop - t)?;
    }
    let mut streaks = Streaks::default();
    loop {
        let plan = method.core_mut().plan(t_stop, &streaks)?;
        let failure = match attempt(method, sys, &plan, &streaks)? {
            Outcome::Accepted { err, rate } => match method.commit(sys, &plan) {
                Ok(()) => {
                    method.core_mut().accepted(&plan, rate);
                    let h = method.next_step_size(&plan, err);
                    method.core_mut().h = h;
                    return Ok(());
                }
                Err(failure) => failure,
            },
            Outcome::Rejected { err } => {
                streaks.rejected();
                let core = method.core_mut();
                core.stats.rejected_steps += 1;
                core.jacobian.rejected();
                let h = method.step_after_rejection(&plan, err, streaks.error_tests());
                method.core_mut().h = h;
                continue;
            }
            Outcome::Failed(failure) => failure,
        };
        let ratios = method.failure_ratios();
        let core = method.core_mut();
        let fresh = core.jacobian.is_fresh();
        let ratio = match &failure {
            Failure::Refused(_) => ratios.refusal,
            _ => {
                core.stats.newton_failures += 1;
                core.jacobian.newton_failed();
                match &failure {
                    _ if !fresh && !M::SHRINKS_AFTER_STALE_FAILURE => 1.0,
                    Failure::NewtonFailed {
                        factor: Some(factor),
                        ..
                    } => *factor,
                    _ => ratios.newton,
                }
            }
        };
        streaks.failed(&failure, &plan, fresh, &core.options)?;
        core.h = plan.h * ratio;
    }
}

/// One attempt: the Jacobian and the factorisation as the policy asks, then the method's own.
fn attempt<M: StepMethod, S: OdeSystem + ?Sized>(
    method: &mut M,
    sys: &S,
    plan: &Plan,
    streaks: &Streaks,
) -> Result<Outcome, SolverError> {
    if method.core().jacobian.needs_evaluation() {
        if let Err(refusal) = method.evaluate_jacobian(sys) {
            // At the accepted state a smaller step cannot help.
            return Err(SolverError::PersistentRefusal {
                t: plan.t,
                refusals: streaks.refusals() + 1,
                refusal,
            });
        }
        method.core_mut().jacobian.evaluated();
    }
    let c = method.shift(plan);
    if method.core().jacobian.needs_factorisation(c, plan.fixed) {
        let factored = method.factorise(sys, plan);
        let core = method.core_mut();
        match factored {
            Ok(()) => core.jacobian.factorised(Some(c)),
            Err(singular @ LinalgError::Singular { .. }) => {
                core.jacobian.factorised(None);
                return Ok(Outcome::Failed(Failure::Singular(singular)));
            }
            Err(source) => {
                core.jacobian.factorised(None);
                return Err(SolverError::Linalg { t: plan.t, source });
            }
        }
    }
    method.attempt(sys, plan)
}
