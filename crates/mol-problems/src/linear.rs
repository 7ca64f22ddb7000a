//! Problems with closed-form solutions, for convergence-order tests.
//!
//! * [`LinearDecay`]: `y' = A y`, `A = [[−1, 1], [−1, −1]]`, `y(0) = (1, 0)`, exact
//!   `y(t) = e^{−t} (cos t, −sin t)`, on `[0, 1]`.
//! * [`ProtheroRobinson`]: `y' = λ (y − g(t)) + g'(t)`, `g = sin`, `y(0) = 0`, exact `y = sin t`
//!   for every `λ` (Prothero & Robinson 1974). With `λ = −1e6` and `h|λ| ≫ 1` it exposes order
//!   reduction of methods with low stage order. On `[0, 1]`.

use crate::ReferenceProblem;
use mol_core::{Matrix, OdeSystem, StateRefused};

/// A damped rotation; see the module documentation.
#[derive(Debug, Clone, Copy, Default)]
pub struct LinearDecay;

impl OdeSystem for LinearDecay {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        f[0] = -y[0] + y[1];
        f[1] = -y[0] - y[1];
        Ok(())
    }
    fn jacobian(&self, _t: f64, _y: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        for (r, c, v) in [(0, 0, -1.0), (0, 1, 1.0), (1, 0, -1.0), (1, 1, -1.0)] {
            // Dense storage: in range.
            let _ = jac.set(r, c, v);
        }
        Some(Ok(()))
    }
}

impl ReferenceProblem for LinearDecay {
    fn t_end(&self) -> f64 {
        1.0
    }
    fn initial_state(&self) -> Vec<f64> {
        vec![1.0, 0.0]
    }
    fn reference(&self) -> Vec<f64> {
        self.exact(1.0).unwrap_or_default()
    }
    fn exact(&self, t: f64) -> Option<Vec<f64>> {
        let d = (-t).exp();
        Some(vec![d * t.cos(), -d * t.sin()])
    }
}

/// The Prothero–Robinson problem with stiffness `λ < 0`.
#[derive(Debug, Clone, Copy)]
pub struct ProtheroRobinson {
    lambda: f64,
}

impl ProtheroRobinson {
    /// The problem with stiffness parameter `lambda`.
    pub fn new(lambda: f64) -> Self {
        Self { lambda }
    }
}

impl OdeSystem for ProtheroRobinson {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        f[0] = self.lambda * (y[0] - t.sin()) + t.cos();
        Ok(())
    }
    fn jacobian(&self, _t: f64, _y: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        let _ = jac.set(0, 0, self.lambda);
        Some(Ok(()))
    }
}

impl ReferenceProblem for ProtheroRobinson {
    fn t_end(&self) -> f64 {
        1.0
    }
    fn initial_state(&self) -> Vec<f64> {
        vec![0.0]
    }
    fn reference(&self) -> Vec<f64> {
        vec![1f64.sin()]
    }
    fn exact(&self, t: f64) -> Option<Vec<f64>> {
        Some(vec![t.sin()])
    }
}
