//! When the Jacobian is re-evaluated and the iteration matrix refactorised: one policy for every
//! method, asked by the step driver ([`crate::driver`]) before each attempt and told what
//! happened after it.
//!
//! # Vocabulary
//!
//! * The Jacobian `J = ∂f/∂y` is **held** once it has been evaluated at all. It is **fresh**
//!   while it was evaluated at the current accepted state `(t_n, y_n)`, **stale** after the
//!   state has moved on (an accepted step, or a restart from a new state); its **age** is the
//!   number of accepted steps since its evaluation. It is **due** when it must be re-evaluated
//!   before the next attempt.
//! * The factorisation of `E = c·M − J` is **current for** the shift `c` it was computed with
//!   and the Jacobian held at that time (BDF: `c = α_k/h`; SDIRK: `c = 1/(hγ)`; Radau IIA:
//!   `c = γ/h` of its real matrix, its complex one following the same `h`).
//!
//! # Rules
//!
//! `J` is evaluated before an attempt when none is held, when it is due, or when it is stale
//! and [`max_age`](JacobianReuse::max_age) accepted steps old (CVODE's `MSBJ`). It becomes due
//!
//! * after an accepted step whose Newton iteration contracted at a rate
//!   `θ > `[`max_rate`](JacobianReuse::max_rate) (RADAU5's `THET`);
//! * after a Newton failure (divergence, slow or non-finite iteration, singular `E`) with a
//!   stale `J`;
//! * after an error-test rejection with a stale `J`, where
//!   [`refresh_after_rejection`](JacobianReuse::refresh_after_rejection) is set (RADAU5;
//!   CVODE keeps `J`).
//!
//! A refused evaluation at the accepted state cannot be repaired by a smaller step: the driver
//! ends the step with [`SolverError::PersistentRefusal`](crate::SolverError). `E` is
//! refactorised when `J` was re-evaluated, when no factorisation is current, and when `c` moved
//! by more than [`lu_refresh_ratio`](JacobianReuse::lu_refresh_ratio) from the factorised one,
//! `|c/c_LU − 1| > lu_refresh_ratio` (CVODE's `DGMAX`; `0`, and every fixed-step run: on every
//! change of `c`). After an accepted step that keeps `J`, a proposed step ratio
//! `h_new/h ∈ [hold_lower, hold_upper]` is not taken, so that `E` stays current (RADAU5's
//! `QUOT1`, `QUOT2`). A restart ([`Stepper::reset`](crate::Stepper::reset)) keeps `J` and its
//! factorisation, as stale.

use crate::error::invalid;
use crate::SolverError;

/// The knobs of the Jacobian and factorisation reuse (see the module documentation). Every
/// method carries one, with the defaults of the code it follows: [`JacobianReuse::cvode`] for
/// BDF, [`JacobianReuse::radau5`] for Radau IIA, and for SDIRK RADAU5's with
/// `max_rate = 0.1`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JacobianReuse {
    /// Re-evaluate `J` after an accepted step whose Newton iteration contracted at a rate
    /// `θ` above this (RADAU5's `THET`); `None`: the rate is not watched. In `[0, 1)`.
    pub max_rate: Option<f64>,
    /// Re-evaluate a stale `J` once it is this many accepted steps old (CVODE's `MSBJ`);
    /// `None`: no age limit. At least 1.
    pub max_age: Option<usize>,
    /// Re-evaluate a stale `J` after an error-test rejection (RADAU5), or keep it (CVODE).
    pub refresh_after_rejection: bool,
    /// Refactorise `E = c·M − J` when `|c/c_LU − 1|` exceeds this (CVODE's `DGMAX`); `0`
    /// refactorises on every change of `c`. Finite and `≥ 0`. For the Runge–Kutta methods a
    /// factorisation for another `c` also filters their error estimate.
    pub lu_refresh_ratio: f64,
    /// Lower end of the step hold band (RADAU5's `QUOT1`), in `(0, 1]`.
    pub hold_lower: f64,
    /// Upper end of the step hold band (RADAU5's `QUOT2`), finite and `≥ 1`: when `J` is kept
    /// after an accepted step and the proposed `h_new/h` lies in `[hold_lower, hold_upper]`,
    /// `h` (and with it the factorisation) is kept.
    pub hold_upper: f64,
}

impl JacobianReuse {
    /// CVODE's policy (Hindmarsh et al., ACM TOMS 31, 2005), BDF's default: `J` re-evaluated
    /// after 50 accepted steps or a Newton failure with a stale `J`, `E` refactorised when `c`
    /// moved by 30 %, no step hold.
    pub fn cvode() -> Self {
        Self {
            max_rate: None,
            max_age: Some(50),
            refresh_after_rejection: false,
            lu_refresh_ratio: 0.3,
            hold_lower: 1.0,
            hold_upper: 1.0,
        }
    }

    /// RADAU5's policy (Hairer & Wanner, *Solving ODEs II*, §IV.8), Radau IIA's default: `J`
    /// kept after a step whose Newton iteration contracted at `θ ≤ 0.001`, re-evaluated after
    /// a failure or a rejection with a stale `J`; `E` refactorised on every change of `h`,
    /// which is held within `[1, 1.2]`.
    pub fn radau5() -> Self {
        Self {
            max_rate: Some(0.001),
            max_age: None,
            refresh_after_rejection: true,
            lu_refresh_ratio: 0.0,
            hold_lower: 1.0,
            hold_upper: 1.2,
        }
    }

    /// Checks every field; the error names it as `jacobian.<field>`.
    pub fn validate(&self) -> Result<(), SolverError> {
        if let Some(rate) = self.max_rate {
            if !(0.0..1.0).contains(&rate) {
                return invalid("jacobian.max_rate", rate, "None or in [0, 1)");
            }
        }
        if self.max_age == Some(0) {
            return invalid("jacobian.max_age", 0.0, "None or >= 1");
        }
        if !(self.lu_refresh_ratio >= 0.0 && self.lu_refresh_ratio.is_finite()) {
            return invalid(
                "jacobian.lu_refresh_ratio",
                self.lu_refresh_ratio,
                "finite and >= 0",
            );
        }
        if !(self.hold_lower > 0.0 && self.hold_lower <= 1.0) {
            return invalid("jacobian.hold_lower", self.hold_lower, "in (0, 1]");
        }
        if !(self.hold_upper >= 1.0 && self.hold_upper.is_finite()) {
            return invalid("jacobian.hold_upper", self.hold_upper, "finite and >= 1");
        }
        Ok(())
    }

    /// Whether a proposed step ratio `h_new/h` lies in the hold band.
    fn holds(&self, ratio: f64) -> bool {
        ratio >= self.hold_lower && ratio <= self.hold_upper
    }
}

/// The state of the Jacobian and of the factorisation, and the decisions of the policy.
#[derive(Debug, Clone)]
pub(crate) struct JacobianState {
    reuse: JacobianReuse,
    held: bool,
    fresh: bool,
    due: bool,
    age: usize,
    /// The shift of the current factorisation; `None`: none is current.
    factorised_for: Option<f64>,
}

impl JacobianState {
    /// No Jacobian held, no factorisation current.
    pub(crate) fn new(reuse: JacobianReuse) -> Self {
        Self {
            reuse,
            held: false,
            fresh: false,
            due: true,
            age: 0,
            factorised_for: None,
        }
    }

    /// Whether `J` was evaluated at the current accepted state.
    pub(crate) fn is_fresh(&self) -> bool {
        self.fresh
    }

    /// Whether `J` must be evaluated before the next attempt.
    pub(crate) fn needs_evaluation(&self) -> bool {
        !self.held
            || self.due
            || (!self.fresh && self.reuse.max_age.is_some_and(|limit| self.age >= limit))
    }

    /// `J` was evaluated at the current accepted state; no factorisation is current.
    pub(crate) fn evaluated(&mut self) {
        self.held = true;
        self.fresh = true;
        self.due = false;
        self.age = 0;
        self.factorised_for = None;
    }

    /// Whether `E` must be factorised for the shift `c`; `exact` (fixed-step mode) asks for a
    /// factorisation on every change of `c`.
    pub(crate) fn needs_factorisation(&self, c: f64, exact: bool) -> bool {
        match self.factorised_for {
            None => true,
            Some(c_lu) => {
                c != c_lu && (exact || (c / c_lu - 1.0).abs() > self.reuse.lu_refresh_ratio)
            }
        }
    }

    /// `E` was factorised for `c` (`None`: the factorisation failed or was overwritten).
    pub(crate) fn factorised(&mut self, c: Option<f64>) {
        self.factorised_for = c;
    }

    /// An attempt was accepted whose Newton iteration contracted at `rate`.
    pub(crate) fn accepted(&mut self, rate: f64) {
        self.fresh = false;
        self.age += 1;
        if self.reuse.max_rate.is_some_and(|limit| rate > limit) {
            self.due = true;
        }
    }

    /// An attempt failed the error test.
    pub(crate) fn rejected(&mut self) {
        if self.reuse.refresh_after_rejection && !self.fresh {
            self.due = true;
        }
    }

    /// Newton's iteration failed (or `E` was singular).
    pub(crate) fn newton_failed(&mut self) {
        if !self.fresh {
            self.due = true;
        }
    }

    /// The integration restarts from a new state: `J` is kept, as stale.
    pub(crate) fn restarted(&mut self) {
        self.fresh = false;
    }

    /// The step size after an accepted step: `h` itself when `J` is kept and `h_new/h` lies in
    /// the hold band, otherwise `h_new`.
    pub(crate) fn held_step(&self, h: f64, h_new: f64) -> f64 {
        if !self.due && self.reuse.holds(h_new / h) {
            h
        } else {
            h_new
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stale_jacobian_is_refreshed_after_a_failure_and_by_age() {
        let mut state = JacobianState::new(JacobianReuse::cvode());
        assert!(state.needs_evaluation());
        state.evaluated();
        assert!(state.is_fresh() && !state.needs_evaluation());
        // A failure with a fresh J does not make it due (the step shrinks instead).
        state.newton_failed();
        assert!(!state.needs_evaluation());
        for _ in 0..49 {
            state.accepted(0.9);
            assert!(!state.needs_evaluation(), "CVODE does not watch the rate");
        }
        state.accepted(0.0);
        assert!(state.needs_evaluation(), "50 steps old");
        state.evaluated();
        state.accepted(0.0);
        state.rejected();
        assert!(!state.needs_evaluation(), "CVODE keeps J after a rejection");
        state.newton_failed();
        assert!(state.needs_evaluation());
    }

    #[test]
    fn radau5_watches_the_rate_and_rejections() {
        let mut state = JacobianState::new(JacobianReuse::radau5());
        state.evaluated();
        state.accepted(0.001);
        assert!(!state.needs_evaluation(), "θ ≤ THET keeps J");
        state.accepted(0.0011);
        assert!(state.needs_evaluation());
        state.evaluated();
        state.rejected();
        assert!(!state.needs_evaluation(), "a fresh J is not refreshed");
        state.accepted(0.0);
        state.rejected();
        assert!(state.needs_evaluation());
        state.evaluated();
        state.restarted();
        assert!(!state.is_fresh() && !state.needs_evaluation());
    }

    #[test]
    fn factorisations_follow_the_shift_and_the_jacobian() {
        let mut state = JacobianState::new(JacobianReuse::cvode());
        state.evaluated();
        assert!(state.needs_factorisation(10.0, false));
        state.factorised(Some(10.0));
        assert!(!state.needs_factorisation(10.0, false));
        assert!(
            !state.needs_factorisation(12.9, false),
            "within DGMAX = 0.3"
        );
        assert!(state.needs_factorisation(13.1, false));
        assert!(
            state.needs_factorisation(12.9, true),
            "fixed steps: every change"
        );
        state.evaluated();
        assert!(state.needs_factorisation(10.0, false), "a new J");
        let mut radau = JacobianState::new(JacobianReuse::radau5());
        radau.evaluated();
        radau.factorised(Some(2.0));
        assert!(radau.needs_factorisation(2.0 * (1.0 + f64::EPSILON), false));
        assert!(!radau.needs_factorisation(2.0, false));
    }

    #[test]
    fn the_step_is_held_only_with_a_kept_jacobian() {
        let mut state = JacobianState::new(JacobianReuse::radau5());
        state.evaluated();
        state.accepted(0.0);
        assert_eq!(state.held_step(1.0, 1.1), 1.0);
        assert_eq!(state.held_step(1.0, 1.3), 1.3);
        assert_eq!(state.held_step(1.0, 0.9), 0.9);
        state.accepted(0.5);
        assert_eq!(
            state.held_step(1.0, 1.1),
            1.1,
            "J due: the LU is redone anyway"
        );
        let cvode = JacobianState::new(JacobianReuse::cvode());
        assert_eq!(cvode.held_step(1.0, 1.0001), 1.0001);
    }
}
