//! Order and step-size selection after an accepted step (Shampine & Reichelt 1997, §2.3;
//! scipy's `BDF`): see the module documentation of [`super`].

use super::Bdf;
use crate::driver::Plan;

impl Bdf {
    /// Chooses the order and the step size of the next step after the accepted attempt `plan`
    /// with scaled error `err`, whose error test left its weights in place.
    pub(super) fn select_order_and_step(&mut self, plan: &Plan, err: f64) -> f64 {
        let k = self.order;
        let cap = self.order_cap();
        if plan.fixed {
            // The difference D_{k+1} = ∇^{k+1} y just computed completes the order-(k+1) history.
            if k < cap {
                self.order = k + 1;
            }
            return self.spacing;
        }
        if plan.lands && self.spacing < self.core.options.min_step {
            // A stop time cut the step below the floor, and the history lives on that grid:
            // stretching it back would amplify its round-off, so the next step restarts.
            self.core.needs_start = true;
            return self.spacing;
        }
        if self.n_equal_steps < k + 1 {
            return self.spacing;
        }
        let (lo, hi) = if self.bdf.fixed_order.is_some() {
            ((k + 1).min(cap), (k + 1).min(cap))
        } else {
            (k.saturating_sub(1).max(1), (k + 1).min(cap))
        };
        let mut best = (0.0, k);
        for q in lo..=hi {
            let estimate = if q == k {
                err
            } else if q < k {
                self.coeffs.error_const[q] * self.weights.norm(self.diffs.row(k))
            } else {
                self.coeffs.error_const[q] * self.weights.norm(self.diffs.row(k + 2))
            };
            let factor = if estimate > 0.0 {
                (self.bdf.error_bias * estimate).powf(-1.0 / (q as f64 + 1.0))
            } else {
                f64::INFINITY
            };
            if factor > best.0 {
                best = (factor, q);
            }
        }
        self.order = best.1;
        let factor = (self.safety * best.0).min(self.bdf.controller_settings.fac_max);
        let h = (self.spacing * factor).min(self.core.options.max_step);
        self.core.jacobian.held_step(self.spacing, h)
    }
}
