//! Fault-injection problems for the error paths of the integrators.
//!
//! [`RefuseAfter`]: `y' = −y` whose right-hand side refuses every state at times after
//! `t_refuse`, so that an integration past it must end in a typed refusal error (and one that
//! stops before it must succeed, with `y = y0 e^{−t}`).

use mol_core::{OdeSystem, StateRefused};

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
