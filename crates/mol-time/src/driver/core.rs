//! The state every method shares with the driver: time, step size, options, statistics, the
//! Jacobian's state and the step budget; and the planning of one attempt (stop time, floor,
//! budgets).

use super::{Plan, Streaks};
use crate::initial_step::initial_step;
use crate::jacobian_policy::{JacobianReuse, JacobianState};
use crate::norm::ErrorWeights;
use crate::{Options, SolverError, Stats};
use mol_core::OdeSystem;

/// A step lands exactly on the stop time when the remaining interval is at most this factor
/// times the planned step (RADAU5's rule: a step is stretched by at most 0.01 %, and the error
/// test still judges it), so that neither round-off nor a sliver becomes a step of its own.
const LANDING_STRETCH: f64 = 1.0001;

/// Shared state of an integrator.
#[derive(Debug, Clone)]
pub(crate) struct Core {
    pub(crate) options: Options,
    pub(crate) stats: Stats,
    /// Time of the current accepted state.
    pub(crate) t: f64,
    /// Start of the last accepted step (equal to `t` after a (re)start).
    pub(crate) t_previous: f64,
    /// The step size the next attempt plans (before the stop time clips it).
    pub(crate) h: f64,
    pub(crate) jacobian: JacobianState,
    /// A (re)start is due at the next step.
    pub(crate) needs_start: bool,
    /// Every attempt so far, against `Options::max_steps`.
    attempts: usize,
    n: usize,
}

impl Core {
    /// The state at `t0` for a system of dimension `n`; the options are validated (the
    /// method validates `reuse` with its own options).
    pub(crate) fn new(
        n: usize,
        t0: f64,
        options: &Options,
        reuse: JacobianReuse,
    ) -> Result<Self, SolverError> {
        options.validate(n)?;
        Ok(Self {
            options: options.clone(),
            stats: Stats::default(),
            t: t0,
            t_previous: t0,
            h: 0.0,
            jacobian: JacobianState::new(reuse),
            needs_start: true,
            attempts: 0,
            n,
        })
    }

    /// Whether the run takes fixed steps.
    pub(crate) fn fixed(&self) -> bool {
        self.options.fixed_step.is_some()
    }

    /// The next step size as the [`Stepper`](crate::Stepper) reports it.
    pub(crate) fn next_step_size(&self) -> f64 {
        self.options
            .fixed_step
            .unwrap_or_else(|| self.h.min(self.options.max_step))
    }

    /// Installs a new state at `t` (the caller installs `y`): the step history is gone, `J`
    /// becomes stale, and a restart is due at the next step.
    pub(crate) fn restart(&mut self, t: f64) {
        self.t = t;
        self.t_previous = t;
        self.jacobian.restarted();
        self.needs_start = true;
    }

    /// A stop time within the round-off `16 ε |t|` of the current time cannot be the end of a
    /// step of its own (CVODE interpolates such a sliver): it is reached by relabelling the
    /// current state, whose change over that interval is round-off too. Returns whether it
    /// was.
    pub(crate) fn reach_within_round_off(&mut self, t_stop: f64) -> bool {
        if t_stop - self.t <= round_off(self.t) {
            self.t = t_stop;
            true
        } else {
            false
        }
    }

    /// Plans the next attempt towards `t_stop`: checks the wall clock and the step budget,
    /// clips the planned step to land on `t_stop` (see [`LANDING_STRETCH`]) and checks the
    /// floor `max(min_step, 16 ε |t|)`, from which only an attempt landing on `t_stop` is
    /// exempt (`min_step` bounds the step-size control, not the distance to a stop time, which
    /// exceeds the round-off once [`reach_within_round_off`](Self::reach_within_round_off)
    /// has declined it). Counts the attempt.
    pub(crate) fn plan(&mut self, t_stop: f64, streaks: &Streaks) -> Result<Plan, SolverError> {
        let t = self.t;
        self.options.check_wall_clock(t)?;
        if self.attempts >= self.options.max_steps {
            return Err(SolverError::TooManySteps {
                t,
                max_steps: self.options.max_steps,
            });
        }
        let planned = self.next_step_size();
        let remaining = t_stop - t;
        let lands = remaining <= LANDING_STRETCH * planned;
        let h = if lands { remaining } else { planned };
        if !lands {
            let floor = step_floor(self.options.min_step, t);
            if h < floor {
                return Err(SolverError::StepSizeTooSmall {
                    t,
                    h,
                    h_min: floor,
                    last_refusal: streaks.last_refusal(),
                });
            }
        }
        self.attempts += 1;
        Ok(Plan {
            t,
            h,
            t_end: if lands { t_stop } else { t + h },
            lands,
            planned,
            retry: streaks.retrying(),
            fixed: self.fixed(),
        })
    }

    /// The attempt of `plan` was accepted (Newton contracted at `rate`).
    pub(crate) fn accepted(&mut self, plan: &Plan, rate: f64) {
        self.stats.accepted_steps += 1;
        self.t_previous = plan.t;
        self.t = plan.t_end;
        self.jacobian.accepted(rate);
    }

    /// Checks a dense-output request: `out` must have the system's dimension and `t` must lie
    /// in the last step `[t_previous, t]`, up to the round-off `16 ε max(|t_previous|, |t|)` of
    /// its end points. Nothing is written to `out` on error.
    pub(crate) fn check_dense_output(&self, t: f64, out: &[f64]) -> Result<(), SolverError> {
        if out.len() != self.n {
            return Err(SolverError::DenseOutputLength {
                expected: self.n,
                found: out.len(),
            });
        }
        let (t_start, t_end) = (self.t_previous, self.t);
        let slack = 16.0 * f64::EPSILON * t_start.abs().max(t_end.abs());
        if t >= t_start - slack && t <= t_end + slack {
            Ok(())
        } else {
            Err(SolverError::OutsideStep { t, t_start, t_end })
        }
    }

    /// The start of every method at the current state `(t, y0)`: evaluates `f0 = f(t, y0)`
    /// (a refused or non-finite state is an error: no step size can repair it), sets the
    /// weights at `y0` and the first step size: `Options::fixed_step`, `Options::initial_step`
    /// capped at `max_step`, or Hairer's `HINIT` ([`crate::initial_step`]) for a method of
    /// order `order` over at most `span`, raised to `min_step`.
    pub(crate) fn start<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        y0: &[f64],
        f0: &mut [f64],
        weights: &mut ErrorWeights,
        order: usize,
        span: f64,
    ) -> Result<(), SolverError> {
        let t = self.t;
        self.stats.rhs_evals += 1;
        if let Err(refusal) = sys.rhs(t, y0, f0) {
            self.stats.refusals += 1;
            return Err(SolverError::PersistentRefusal {
                t,
                refusals: 1,
                refusal,
            });
        }
        if let Some(index) = f0.iter().position(|v| !v.is_finite()) {
            return Err(SolverError::NonFinite { t, index });
        }
        weights.update(y0);
        let o = &self.options;
        self.h = match (o.fixed_step, o.initial_step) {
            (Some(h), _) => h,
            (None, Some(h)) => h.min(o.max_step),
            (None, None) => initial_step(
                sys,
                t,
                y0,
                f0,
                order,
                weights,
                span,
                o.max_step,
                &mut self.stats,
            )?
            .max(o.min_step),
        };
        self.needs_start = false;
        Ok(())
    }
}

/// The round-off of a time `t`: `16 ε |t|`.
fn round_off(t: f64) -> f64 {
    16.0 * f64::EPSILON * t.abs()
}

/// Smallest step allowed at time `t`: the user's floor or round-off.
fn step_floor(min_step: f64, t: f64) -> f64 {
    min_step.max(round_off(t))
}
