//! Step-size selection of RADAU5 (Hairer & Wanner, *Solving ODEs II*, §IV.8, eqs. (8.21)–(8.25)).
//!
//! The error estimate is `O(h⁴)`, so the classical proposal is
//!
//! ```text
//!     h_new = h / q,   q = clamp(err^{1/4} / fac, 1/fac_max, 1/fac_min),
//!     fac = min(safety, safety·(1 + 2k_max)/(k + 2k_max)),
//! ```
//!
//! where `k` is the number of Newton iterations of the step and `k_max` the budget: a step that
//! needed many iterations is followed by a more cautious one. With predictive control
//! (Gustafsson 1994; eq. (8.25)), after an accepted step that followed an accepted step,
//!
//! ```text
//!     q_pred = (h_acc / h) · (err² / err_acc)^{1/4} / safety,     q = max(q, clamp(q_pred)),
//! ```
//!
//! with `(h_acc, err_acc)` the size and (floored at 10⁻²) error of the previous accepted step.
//! This is RADAU5's own rule, which differs from [`crate::controller::GustafssonController`] in
//! the Newton-dependent safety factor and in flooring only the stored error; hence this small
//! controller of its own.

use crate::{ControllerKind, ControllerSettings};

/// RADAU5's step-size controller.
#[derive(Debug, Clone, Copy)]
pub struct Controller {
    safety: f64,
    fac_min: f64,
    fac_max: f64,
    predictive: bool,
    max_iterations: usize,
    previous: Option<(f64, f64)>,
}

impl Controller {
    /// Controller of the given kind and settings, for a Newton budget of `max_iterations`.
    pub fn new(kind: ControllerKind, settings: &ControllerSettings, max_iterations: usize) -> Self {
        Self {
            safety: settings.safety,
            fac_min: settings.fac_min,
            fac_max: settings.fac_max,
            predictive: kind == ControllerKind::Predictive,
            max_iterations,
            previous: None,
        }
    }

    fn clamp(&self, q: f64) -> f64 {
        q.clamp(1.0 / self.fac_max, 1.0 / self.fac_min)
    }

    /// Classical proposal after a step of size `h` with error `err` and `iterations` Newton
    /// iterations; used after rejections as well.
    pub fn propose(&self, h: f64, err: f64, iterations: usize) -> f64 {
        let k_max = self.max_iterations as f64;
        let fac = self
            .safety
            .min(self.safety * (1.0 + 2.0 * k_max) / (iterations as f64 + 2.0 * k_max));
        h / self.clamp(err.powf(0.25) / fac)
    }

    /// Proposal after an accepted step (`err < 1`), updating the predictive history.
    pub fn accepted(&mut self, h: f64, err: f64, iterations: usize) -> f64 {
        let mut q = h / self.propose(h, err, iterations);
        if self.predictive {
            if let Some((h_acc, err_acc)) = self.previous {
                let q_pred = (h_acc / h) * (err * err / err_acc).powf(0.25) / self.safety;
                q = q.max(self.clamp(q_pred));
            }
            self.previous = Some((h, err.max(1e-2)));
        }
        h / q
    }

    /// Forgets the predictive history.
    pub fn reset(&mut self) {
        self.previous = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn proposals_follow_radau5() {
        let defaults = super::super::RadauOptions::default();
        let mut c = Controller::new(
            defaults.controller,
            &defaults.controller_settings,
            defaults.newton.max_iterations,
        );
        // One Newton iteration: fac = min(0.9, 0.9·15/15) = 0.9; err = (0.9/2)^4 doubles h.
        let err = (0.9f64 / 2.0).powi(4);
        assert_abs_diff_eq!(c.propose(1.0, err, 1), 2.0, epsilon = 1e-12);
        // Seven iterations: fac = 0.9·15/21.
        let fac = 0.9 * 15.0 / 21.0;
        assert_abs_diff_eq!(
            c.propose(1.0, 0.5, 7),
            fac / 0.5f64.powf(0.25),
            epsilon = 1e-12
        );
        // Clamps: at most 8×, at least 0.2×.
        assert_abs_diff_eq!(c.propose(1.0, 1e-12, 1), 8.0, epsilon = 1e-12);
        assert_abs_diff_eq!(c.propose(1.0, 1e6, 1), 0.2, epsilon = 1e-12);
        // Predictive: first acceptance is classical, the second uses the history.
        let h1 = c.accepted(1.0, 0.1, 1);
        assert_abs_diff_eq!(h1, c.propose(1.0, 0.1, 1), epsilon = 1e-14);
        let h2 = c.accepted(1.0, 0.5, 1);
        let q_pred: f64 = (0.25f64 / 0.1).powf(0.25) / 0.9;
        let q_std = 0.5f64.powf(0.25) / 0.9;
        assert_abs_diff_eq!(h2, 1.0 / q_pred.max(q_std), epsilon = 1e-12);
        assert!(h2 < c.propose(1.0, 0.5, 1));
    }
}
