//! Fault-injection problems for the error paths of the integrators.
//!
//! * [`RefuseAfter`]: `y' = −y` whose right-hand side refuses every state at times after
//!   `t_refuse`, so that an integration past it must end in a typed refusal error (and one that
//!   stops before it must succeed, with `y = y0 e^{−t}`).
//! * [`RefuseFirst`]: `y' = −y` refusing its first `remaining` evaluations at `t > 0`, so that
//!   the first step must be retried exactly that many times and then succeed.

use mol_core::{OdeSystem, StateRefused};
use std::cell::Cell;

/// `y' = −y`, refusing every state at `t > t_refuse`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefuseAfter {
    /// Time after which every state is refused.
    pub t_refuse: f64,
}

impl OdeSystem for RefuseAfter {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        if t > self.t_refuse {
            return Err(StateRefused {
                index: 0,
                value: y[0],
                reason: "test problem: no state is accepted after t_refuse",
            });
        }
        f[0] = -y[0];
        Ok(())
    }
}

/// `y' = −y`, refusing the first `remaining` evaluations at `t > 0` (a count it decrements).
#[derive(Debug, Clone, Default)]
pub struct RefuseFirst {
    /// Refusals still to come.
    pub remaining: Cell<usize>,
}

impl RefuseFirst {
    /// The problem refusing its next `refusals` evaluations at `t > 0`.
    pub fn new(refusals: usize) -> Self {
        Self {
            remaining: Cell::new(refusals),
        }
    }
}

impl OdeSystem for RefuseFirst {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        if t > 0.0 && self.remaining.get() > 0 {
            self.remaining.set(self.remaining.get() - 1);
            return Err(StateRefused {
                index: 0,
                value: y[0],
                reason: "test problem: one of the first refused evaluations",
            });
        }
        f[0] = -y[0];
        Ok(())
    }
}
