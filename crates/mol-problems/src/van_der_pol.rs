//! Van der Pol's oscillator in the scaling of the Test Set for IVP Solvers (problem VDPOL):
//!
//! ```text
//!     y1' = y2,      y2' = ((1 − y1²) y2 − y1) / ε,
//! ```
//!
//! `y(0) = (2, 0)`, integrated to `t = 2`. With `ε = 1e-6` the problem is very stiff; the Test
//! Set's reference at `t = 2` is `(1.706167732170483, −0.8928097010247975)` (on the slow
//! manifold `y2 ≈ y1/(1 − y1²)`, which this satisfies to `O(ε)`).

use crate::ReferenceProblem;
use mol_core::{Matrix, OdeSystem, StateRefused};

/// Van der Pol's oscillator with stiffness parameter `ε`.
#[derive(Debug, Clone, Copy)]
pub struct VanDerPol {
    epsilon: f64,
}

impl VanDerPol {
    /// The oscillator with parameter `epsilon` (the reference values hold for `1e-6` only).
    pub fn new(epsilon: f64) -> Self {
        Self { epsilon }
    }

    /// The stiffness parameter.
    pub fn epsilon(&self) -> f64 {
        self.epsilon
    }
}

impl Default for VanDerPol {
    fn default() -> Self {
        Self::new(1e-6)
    }
}

impl OdeSystem for VanDerPol {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        f[0] = y[1];
        f[1] = ((1.0 - y[0] * y[0]) * y[1] - y[0]) / self.epsilon;
        Ok(())
    }
    fn jacobian(&self, _t: f64, y: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        let e = self.epsilon;
        for (r, c, v) in [
            (0, 1, 1.0),
            (1, 0, (-2.0 * y[0] * y[1] - 1.0) / e),
            (1, 1, (1.0 - y[0] * y[0]) / e),
        ] {
            // Dense storage: in range.
            let _ = jac.set(r, c, v);
        }
        Some(Ok(()))
    }
}

impl ReferenceProblem for VanDerPol {
    fn t_end(&self) -> f64 {
        2.0
    }
    fn initial_state(&self) -> Vec<f64> {
        vec![2.0, 0.0]
    }
    fn reference(&self) -> Vec<f64> {
        vec![1.706_167_732_170_483, -0.892_809_701_024_797_5]
    }
}
