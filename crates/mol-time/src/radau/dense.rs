//! The collocation polynomial of the last step: dense output and Newton starting values.
//!
//! After a step from `t_n` to `t_{n+1} = t_n + h` with stage increments `Z_i = Y_i − y_n` the
//! collocation polynomial `u` of degree 3 interpolates `(t_n, y_n)` and `(t_n + c_i h, y_n + Z_i)`.
//! In the variable `s = (t − t_{n+1})/h ∈ [−1, 0]` its nodes are `s₀ = 0` (value `Z₃`, since
//! `c₃ = 1`), `s₁ = c₂ − 1`, `s₂ = c₁ − 1` and `s₃ = −1` (value 0), and Newton's divided
//! differences give
//!
//! ```text
//!     u(s) = y_{n+1} + s (d₁ + (s − s₁)(d₂ + (s − s₂) d₃)),
//!     d₁ = [s₀, s₁],  d₂ = [s₀, s₁, s₂],  d₃ = [s₀, s₁, s₂, s₃]
//! ```
//!
//! (Hairer & Wanner, *Solving ODEs II*, §IV.8, "continuous output"; RADAU5's `CONTR5`). The same
//! polynomial, evaluated beyond the step at `s = c_i h_new/h`, gives the starting values
//! `Z_i⁰ = u(s) − y_{n+1}` of the next step's Newton iteration (IV.8.23 and the text after it).

use super::coefficients::{C1, C2};

const S1: f64 = C2 - 1.0;
const S2: f64 = C1 - 1.0;

/// Divided-difference coefficients `d₁, d₂, d₃` of the last accepted step.
#[derive(Debug, Clone)]
pub struct Collocation {
    d: [Vec<f64>; 3],
}

impl Collocation {
    /// Zero coefficients for dimension `n`.
    pub fn new(n: usize) -> Self {
        Self {
            d: [vec![0.0; n], vec![0.0; n], vec![0.0; n]],
        }
    }

    /// Builds the coefficients from the stage increments `Z` of the accepted step.
    pub fn update(&mut self, z: &[Vec<f64>; 3]) {
        for k in 0..z[0].len() {
            let (z1, z2, z3) = (z[0][k], z[1][k], z[2][k]);
            // First differences on (s₀, s₁), (s₁, s₂), (s₂, s₃).
            let d01 = (z2 - z3) / S1;
            let d12 = (z1 - z2) / (S2 - S1);
            let d23 = (0.0 - z1) / (-1.0 - S2);
            // Second differences.
            let d012 = (d12 - d01) / S2;
            let d123 = (d23 - d12) / (-1.0 - S1);
            self.d[0][k] = d01;
            self.d[1][k] = d012;
            self.d[2][k] = (d123 - d012) / -1.0;
        }
    }

    /// `u(s) − y_{n+1}` for component `k`.
    fn offset(&self, k: usize, s: f64) -> f64 {
        s * (self.d[0][k] + (s - S1) * (self.d[1][k] + (s - S2) * self.d[2][k]))
    }

    /// Dense output `u(s)` into `out`, given `y_end = y_{n+1}`.
    pub fn evaluate(&self, y_end: &[f64], s: f64, out: &mut [f64]) {
        for (k, o) in out.iter_mut().enumerate() {
            *o = y_end[k] + self.offset(k, s);
        }
    }

    /// Starting stage increments for a next step of size `ratio · h`.
    pub fn extrapolate(&self, ratio: f64, z: &mut [Vec<f64>; 3]) {
        for (i, c) in super::coefficients::C.iter().enumerate() {
            let s = c * ratio;
            for k in 0..z[i].len() {
                z[i][k] = self.offset(k, s);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::{abs_diff_eq, assert_abs_diff_eq};

    #[test]
    fn polynomial_interpolates_the_stages_and_reproduces_cubics() {
        // y(t) = 1 + t − 2t² + 0.5t³ on a step from 0 to h = 0.7: u must equal it exactly.
        let h = 0.7;
        let y = |t: f64| 1.0 + t - 2.0 * t * t + 0.5 * t * t * t;
        let z = [
            vec![y(C1 * h) - y(0.0)],
            vec![y(C2 * h) - y(0.0)],
            vec![y(h) - y(0.0)],
        ];
        let mut p = Collocation::new(1);
        p.update(&z);
        let mut out = [0.0];
        for &t in &[0.0, 0.1, C1 * h, 0.5, h, 1.3 * h] {
            p.evaluate(&[y(h)], (t - h) / h, &mut out);
            // Exact for a cubic up to round-off in the divided differences (values O(1)).
            assert!(abs_diff_eq!(out[0], y(t), epsilon = 1e-13), "t = {t}");
        }
        // Extrapolation to a step of 1.5 h starting at h.
        let mut z0 = [vec![0.0], vec![0.0], vec![0.0]];
        p.extrapolate(1.5, &mut z0);
        for (i, c) in super::super::coefficients::C.iter().enumerate() {
            let t = h + c * 1.5 * h;
            assert_abs_diff_eq!(z0[i][0], (y(t) - y(h)), epsilon = 1e-13);
        }
    }
}
