//! Order and step-size selection after an accepted step (Shampine & Reichelt 1997, §2.3;
//! scipy's `BDF`): see the module documentation of [`super`].

use super::Bdf;

impl Bdf {
    /// Chooses the order and step size of the next step; `err` is the scaled error estimate of
    /// the accepted step at the current order, `safety` its safety factor. The weights still
    /// hold those of the step's error test.
    pub(super) fn select_order_and_step(&mut self, err: f64, safety: f64) {
        let k = self.order;
        let cap = self.order_cap();
        if self.options.fixed_step.is_some() {
            // The difference D_{k+1} = ∇^{k+1} y just computed completes the order-(k+1) history.
            if k < cap {
                self.order = k + 1;
            }
            return;
        }
        if self.n_equal_steps < k + 1 {
            return;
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
        let factor = (safety * best.0).min(self.bdf.max_factor);
        let h = (self.h * factor).min(self.options.max_step);
        self.set_step_size(h);
    }
}
