//! Weighted RMS norm of the error test.
//!
//! ```text
//!     ‖e‖ = sqrt( (1/n) Σ (e_i / w_i)² ),      w_i = atol_i + rtol · max(|y_i|, |ŷ_i|),
//! ```
//!
//! with `y` and `ŷ` the states at the two ends of the step (Hairer & Wanner, *Solving ODEs II*,
//! eq. IV.8.18; CVODE uses `|y_i|` of the start of the step only). A step is accepted when
//! `‖e‖ ≤ 1`.

use crate::Tolerance;

/// Error weights `w_i` for the current step.
#[derive(Debug, Clone)]
pub struct ErrorWeights {
    rtol: f64,
    atol: Tolerance,
    weights: Vec<f64>,
}

impl ErrorWeights {
    /// Weights for tolerances `rtol`, `atol` and dimension `n` (all ones until updated).
    pub fn new(rtol: f64, atol: Tolerance, n: usize) -> Self {
        Self {
            rtol,
            atol,
            weights: vec![1.0; n],
        }
    }

    /// Relative tolerance.
    pub fn rtol(&self) -> f64 {
        self.rtol
    }

    /// `w_i = atol_i + rtol·|y_i|`.
    pub fn update(&mut self, y: &[f64]) {
        for (i, (w, &yi)) in self.weights.iter_mut().zip(y).enumerate() {
            *w = self.atol.get(i) + self.rtol * yi.abs();
        }
    }

    /// `w_i = atol_i + rtol·max(|y_i|, |z_i|)`.
    pub fn update_max(&mut self, y: &[f64], z: &[f64]) {
        for (i, ((w, &yi), &zi)) in self.weights.iter_mut().zip(y).zip(z).enumerate() {
            *w = self.atol.get(i) + self.rtol * yi.abs().max(zi.abs());
        }
    }

    /// The weights.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// Weighted RMS norm of `e`.
    pub fn norm(&self, e: &[f64]) -> f64 {
        rms_weighted(e, &self.weights)
    }
}

/// `sqrt((1/n) Σ (e_i/w_i)²)`; zero for `n = 0`. A zero entry contributes nothing whatever its
/// weight (so `atol_i = 0` on a component that stays exactly zero is harmless); a zero weight
/// with a nonzero entry gives `∞`.
pub fn rms_weighted(e: &[f64], w: &[f64]) -> f64 {
    if e.is_empty() {
        return 0.0;
    }
    let s: f64 = e
        .iter()
        .zip(w)
        .filter(|(&ei, _)| ei != 0.0)
        .map(|(&ei, &wi)| (ei / wi).powi(2))
        .sum();
    (s / e.len() as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn weighted_rms_matches_definition() {
        let mut w = ErrorWeights::new(1e-3, Tolerance::Scalar(1e-6), 2);
        w.update(&[1.0, -2.0]);
        let e = [1.001e-3, 2.001e-3];
        // e_i / w_i = 1 for both components.
        assert_abs_diff_eq!(w.norm(&e), 1.0, epsilon = 1e-12);
        w.update_max(&[0.0, 0.0], &[1.0, -2.0]);
        assert_abs_diff_eq!(w.norm(&e), 1.0, epsilon = 1e-12);
        // Zero weight: harmless for a zero entry, infinite for a nonzero one.
        assert_eq!(rms_weighted(&[0.0, 3.0], &[0.0, 1.0]), (4.5f64).sqrt());
        assert_eq!(rms_weighted(&[1e-300, 0.0], &[0.0, 1.0]), f64::INFINITY);
    }
}
