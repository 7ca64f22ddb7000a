//! The step-by-step interface every integrator implements.
//!
//! An integrator is a value that holds the current state `(t, y)` and whatever history it needs;
//! [`Stepper::step`] advances it by one *accepted* step (rejected attempts are retried inside),
//! never past a stop time, and [`Stepper::interpolate`] evaluates its dense output anywhere in
//! the last step. Every method's `step` is the one loop of the step driver (`driver/`). The problem is passed to each call, so one system can drive several
//! steppers and a stepper holds no borrow.

use crate::error::invalid;
use crate::{SolverError, Stats};
use mol_core::OdeSystem;

/// One adaptive (or fixed-step) integrator in motion.
pub trait Stepper {
    /// Time after the last accepted step.
    fn t(&self) -> f64;
    /// State after the last accepted step.
    fn y(&self) -> &[f64];
    /// Start of the last accepted step (equals [`t`](Stepper::t) before the first step).
    fn t_previous(&self) -> f64;
    /// The step size the next step will try.
    fn next_step_size(&self) -> f64;
    /// Advances by one accepted step, clipped so as not to pass `t_stop`.
    fn step<S: OdeSystem + ?Sized>(&mut self, sys: &S, t_stop: f64) -> Result<(), SolverError>;
    /// Dense output at `t ∈ [t_previous, t]` into `out`.
    fn interpolate(&self, t: f64, out: &mut [f64]) -> Result<(), SolverError>;
    /// Cumulative statistics.
    fn stats(&self) -> &Stats;
    /// Restarts from a new state `(t, y)`, discarding the step history (but keeping workspace
    /// and, where still valid, the Jacobian).
    fn reset(&mut self, t: f64, y: &[f64]) -> Result<(), SolverError>;
    /// Name of the method, e.g. `"bdf"`, `"radau5"`, `"sdirk4"`.
    fn name(&self) -> &'static str;
}

/// Checks that `y0` has dimension `n` and finite entries.
pub(crate) fn check_initial_state(n: usize, y0: &[f64]) -> Result<(), SolverError> {
    if y0.len() != n {
        return Err(SolverError::InvalidInitialState {
            index: y0.len(),
            reason: "length differs from the system dimension",
        });
    }
    if let Some(index) = y0.iter().position(|v| !v.is_finite()) {
        return Err(SolverError::InvalidInitialState {
            index,
            reason: "not finite",
        });
    }
    Ok(())
}

/// Checks a state `(t, y)` given to a constructor or to [`Stepper::reset`]: `y` as
/// [`check_initial_state`], and `t` finite (reported under the option name `name`).
pub(crate) fn check_state(
    name: &'static str,
    n: usize,
    t: f64,
    y: &[f64],
) -> Result<(), SolverError> {
    check_initial_state(n, y)?;
    if t.is_finite() {
        Ok(())
    } else {
        invalid(name, t, "finite")
    }
}
