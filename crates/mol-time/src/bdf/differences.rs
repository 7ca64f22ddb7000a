//! The modified divided-difference array of the quasi-constant-step formulation (Shampine &
//! Reichelt 1997, §2.3; also scipy's `BDF`).
//!
//! Row `j` holds the backward difference `D_j = ∇^j y_n` on the equally spaced grid
//! `t_n, t_n − h, t_n − 2h, …` (rows `0..=k+2` are kept for order `k`). Three operations:
//!
//! * predictor `y⁽⁰⁾_{n+1} = Σ_{j=0}^{k} D_j` (the interpolating polynomial extrapolated to
//!   `t_n + h`) and the history term `ψ = Σ_{j=1}^{k} γ_j D_j / α_k` of the corrector;
//! * after an accepted step with correction `d = y_{n+1} − y⁽⁰⁾_{n+1} = ∇^{k+1} y_{n+1}`:
//!   `D_{k+2} ← d − D_{k+1}`, `D_{k+1} ← d`, then `D_j ← D_j + D_{j+1}` for `j = k, …, 0`;
//! * a change of step size `h → ρh` re-expresses the same polynomial on the new grid:
//!   `D ← (R U)ᵀ D` with `R_{ij}(ρ) = Π_{m=1}^{i} (m − 1 − ρ j)/m` and `U = R(1)`
//!   (Shampine & Reichelt, eq. (2.4)–(2.5)).
//!
//! The polynomial itself is the dense output:
//! `y(t_n + s h) = D_0 + Σ_{j=1}^{k} D_j Π_{m=0}^{j−1} (s + m)/(m + 1)`.

use super::coefficients::{Coefficients, MAX_ORDER};

/// Backward differences `D_0..D_{MAX_ORDER+2}` of dimension `n`.
#[derive(Debug, Clone)]
pub struct Differences {
    rows: Vec<Vec<f64>>,
    scratch: Vec<Vec<f64>>,
}

impl Differences {
    /// Zero differences of dimension `n`.
    pub fn new(n: usize) -> Self {
        Self {
            rows: vec![vec![0.0; n]; MAX_ORDER + 3],
            scratch: vec![vec![0.0; n]; MAX_ORDER + 1],
        }
    }

    /// Row `j`.
    pub fn row(&self, j: usize) -> &[f64] {
        &self.rows[j]
    }

    /// Order-one start: `D_0 = y`, `D_1 = h y'`, higher rows zero.
    pub fn start(&mut self, y: &[f64], h: f64, yp: &[f64]) {
        for row in &mut self.rows {
            row.fill(0.0);
        }
        self.rows[0].copy_from_slice(y);
        for (d, &v) in self.rows[1].iter_mut().zip(yp) {
            *d = h * v;
        }
    }

    /// Order-one start from the state held in `D_0`: `D_1 = h y'`, higher rows zero.
    pub fn restart(&mut self, h: f64, yp: &[f64]) {
        for row in &mut self.rows[1..] {
            row.fill(0.0);
        }
        for (d, &v) in self.rows[1].iter_mut().zip(yp) {
            *d = h * v;
        }
    }

    /// Start from equally spaced values `history[j] = y(t_0 − j h)`: `D_j = ∇^j y(t_0)`.
    pub fn load_history(&mut self, history: &[Vec<f64>]) {
        for row in &mut self.rows {
            row.fill(0.0);
        }
        let m = history.len().min(MAX_ORDER + 1);
        // Row j of the difference table, built in place: after pass j, work[i] = ∇^j y_i.
        let mut work: Vec<Vec<f64>> = history[..m].to_vec();
        for j in 0..m {
            self.rows[j].copy_from_slice(&work[0]);
            for i in 0..m - 1 - j {
                for c in 0..work[i].len() {
                    work[i][c] -= work[i + 1][c];
                }
            }
        }
    }

    /// Predictor `y_pred = Σ_{j≤k} D_j` and history term `psi = Σ_{1≤j≤k} γ_j D_j / α_k`.
    pub fn predict(&self, k: usize, coeffs: &Coefficients, y_pred: &mut [f64], psi: &mut [f64]) {
        y_pred.copy_from_slice(&self.rows[0]);
        psi.fill(0.0);
        for j in 1..=k {
            let g = coeffs.gamma[j] / coeffs.alpha[k];
            for ((p, s), &d) in y_pred.iter_mut().zip(psi.iter_mut()).zip(&self.rows[j]) {
                *p += d;
                *s += g * d;
            }
        }
    }

    /// Updates the differences after an accepted step of order `k` with correction `d`.
    pub fn accept(&mut self, k: usize, d: &[f64]) {
        let (low, high) = self.rows.split_at_mut(k + 2);
        let (d_k1, d_k2) = (&mut low[k + 1], &mut high[0]);
        for c in 0..d.len() {
            d_k2[c] = d[c] - d_k1[c];
            d_k1[c] = d[c];
        }
        for j in (0..=k).rev() {
            let (low, high) = self.rows.split_at_mut(j + 1);
            for (a, &b) in low[j].iter_mut().zip(&high[0]) {
                *a += b;
            }
        }
    }

    /// Re-expresses rows `0..=k` for the step size `factor · h`.
    pub fn rescale(&mut self, k: usize, factor: f64) {
        if factor == 1.0 {
            return;
        }
        let r = r_matrix(k, factor);
        let u = r_matrix(k, 1.0);
        // (R U)[b][a]; new D_a = Σ_b (RU)[b][a] D_b, for a ≥ 1 (row 0 is unchanged).
        let mut ru = [[0.0; MAX_ORDER + 1]; MAX_ORDER + 1];
        for b in 0..=k {
            for a in 0..=k {
                ru[b][a] = (0..=k).map(|m| r[b][m] * u[m][a]).sum();
            }
        }
        for a in 1..=k {
            let out = &mut self.scratch[a];
            out.fill(0.0);
            for b in 1..=k {
                let coef = ru[b][a];
                if coef != 0.0 {
                    for (o, &v) in out.iter_mut().zip(&self.rows[b]) {
                        *o += coef * v;
                    }
                }
            }
        }
        for a in 1..=k {
            std::mem::swap(&mut self.rows[a], &mut self.scratch[a]);
        }
    }
}

/// `R_{ij}(ρ) = Π_{m=1}^{i} (m − 1 − ρ j)/m` for `i, j = 0..=k`.
fn r_matrix(k: usize, rho: f64) -> [[f64; MAX_ORDER + 1]; MAX_ORDER + 1] {
    let mut r = [[0.0; MAX_ORDER + 1]; MAX_ORDER + 1];
    for j in 0..=k {
        r[0][j] = 1.0;
        for i in 1..=k {
            r[i][j] = r[i - 1][j] * ((i as f64 - 1.0) - rho * j as f64) / i as f64;
        }
    }
    r
}

/// The interpolating polynomial of the last accepted step (see the module documentation).
#[derive(Debug, Clone)]
pub struct DenseOutput {
    t: f64,
    h: f64,
    /// Storage for the rows; only the first `len` are the polynomial's (the others are kept,
    /// so that an order raised again after a lowering needs no allocation).
    rows: Vec<Vec<f64>>,
    len: usize,
}

impl DenseOutput {
    /// The constant polynomial `y` at `t` (before the first step).
    pub fn constant(t: f64, y: &[f64]) -> Self {
        Self {
            t,
            h: 0.0,
            // Storage for every order up front: the step loop then never allocates.
            rows: (0..=MAX_ORDER)
                .map(|j| {
                    if j == 0 {
                        y.to_vec()
                    } else {
                        vec![0.0; y.len()]
                    }
                })
                .collect(),
            len: 1,
        }
    }

    /// Makes the polynomial the constant `y` at `t`, keeping the storage.
    pub fn set_constant(&mut self, t: f64, y: &[f64]) {
        self.t = t;
        self.h = 0.0;
        self.rows[0].copy_from_slice(y);
        self.len = 1;
    }

    /// Stores the polynomial of order `k` through the grid ending at `t` with spacing `h`.
    pub fn store(&mut self, t: f64, h: f64, k: usize, diffs: &Differences) {
        self.t = t;
        self.h = h;
        if self.rows.len() < k + 1 {
            self.rows.resize_with(k + 1, Vec::new);
        }
        self.len = k + 1;
        for (dst, src) in self.rows[..=k].iter_mut().zip(&diffs.rows) {
            dst.clear();
            dst.extend_from_slice(src);
        }
    }

    /// Evaluates the polynomial at `t` into `out`.
    pub fn evaluate(&self, t: f64, out: &mut [f64]) {
        out.copy_from_slice(&self.rows[0]);
        if self.h == 0.0 {
            return;
        }
        let s = (t - self.t) / self.h;
        let mut p = 1.0;
        for (j, row) in self.rows[..self.len].iter().enumerate().skip(1) {
            let m = (j - 1) as f64;
            p *= (s + m) / (m + 1.0);
            for (o, &d) in out.iter_mut().zip(row) {
                *o += p * d;
            }
        }
    }
}
