//! The figure-2 finite-volume system written out by hand for the diffsol peer
//! (`benches/benches/peer_diffsol.rs`), so that the peer is measured with a right-hand side as
//! a careful user of diffsol would write it, not with the model's general one.
//!
//! The system is the model's (`poroelastic::simulation::model::Model`, Eulerian form, uniform
//! finite volumes; restated in `benches/peers/scipy_peer.py`, which re-implements it in numpy):
//! with `a(t) = A(1 − cos ωt)/2`, `h = 1 − a`, the porosity `u = (z + φ0 − a)/h` of the state
//! `z` (conserved `y = h u`, shifted by its exact total `φ0 − a`), `N` cells of width `Δ = 1/N`
//! on `ξ ∈ [0, 1]`, the face fluxes
//!
//! ```text
//! G_0 = −a',  G_N = 0,
//! G_k = −D̄_k (u_k − u_{k−1})/(Δ h) − a'(1 − ξ_k) (u_{k−1} + u_k)/2,   D̄_k = (D(u_{k−1}) + D(u_k))/2,
//! ```
//!
//! and `ż_i = −(G_{i+1} − G_i)/Δ + a'`. The laws are Hencky and Kozeny–Carman (paper
//! eqs 2.15, 2.16: `σ'(J) = ln J / J`, `J = (1 − φ0)/(1 − φ)`, `k = (1 − φ0)²/φ0³ · φ³/(1 − φ)²`),
//! for which `D(φ) = (1 − φ) k dσ'/dφ` simplifies (`dσ'/dφ = (1 − ln J)/(1 − φ0)`) to
//!
//! ```text
//! D(φ) = C φ³ (1 − ln J)/(1 − φ),   C = (1 − φ0)/φ0³,
//! D'(φ) = C φ²/(1 − φ) · [(3 + φ/(1 − φ))(1 − ln J) − φ/(1 − φ)].
//! ```
//!
//! One pass over the cells evaluates `D` once per cell (one logarithm) and each face reuses
//! the two values of its cells; the Jacobian action multiplies the analytic tridiagonal
//! Jacobian `∂ż/∂z` (from `D'`) without assembling it. [`PeerFiniteVolume::check_against`]
//! compares both with the model's own `OdeSystem` at given states.

use mol_core::{Matrix, OdeSystem};

/// The hand-written figure-2 finite-volume system (module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct PeerFiniteVolume {
    n: usize,
    phi0: f64,
    amplitude: f64,
    omega: f64,
    /// `C = (1 − φ0)/φ0³`.
    c: f64,
    /// `ln(1 − φ0)`.
    ln_solid0: f64,
}

/// Where the hand-written system and the model's disagree.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum PeerMismatch {
    /// The model refused a state.
    #[error("the model refused the check state at t = {t}")]
    Refused {
        /// Time of the state.
        t: f64,
    },
    /// The right-hand sides differ beyond `tolerance` (max difference over max magnitude).
    #[error("right-hand sides differ by {relative:e} (relative, > {tolerance:e}) at t = {t}")]
    Rhs {
        /// Time of the state.
        t: f64,
        /// Relative max difference.
        relative: f64,
        /// Allowed.
        tolerance: f64,
    },
    /// The Jacobian actions differ beyond `tolerance`.
    #[error("Jacobian actions differ by {relative:e} (relative, > {tolerance:e}) at t = {t}")]
    Jacobian {
        /// Time of the state.
        t: f64,
        /// Relative max difference.
        relative: f64,
        /// Allowed.
        tolerance: f64,
    },
}

impl PeerFiniteVolume {
    /// The system on `n` uniform cells for φ0, A and T.
    pub fn new(n: usize, phi0: f64, amplitude: f64, period: f64) -> Self {
        Self {
            n,
            phi0,
            amplitude,
            omega: 2.0 * std::f64::consts::PI / period,
            c: (1.0 - phi0) / (phi0 * phi0 * phi0),
            ln_solid0: (1.0 - phi0).ln(),
        }
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether there are no cells.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// `(a, a', h)` at `t`.
    fn loading(&self, t: f64) -> (f64, f64, f64) {
        let (sin, cos) = (self.omega * t).sin_cos();
        let a = 0.5 * self.amplitude * (1.0 - cos);
        (a, 0.5 * self.amplitude * self.omega * sin, 1.0 - a)
    }

    /// `D(φ)` (module documentation).
    #[inline]
    fn diffusivity(&self, phi: f64) -> f64 {
        let solid = 1.0 - phi;
        let one_minus_lnj = 1.0 - (self.ln_solid0 - solid.ln());
        self.c * phi * phi * phi * one_minus_lnj / solid
    }

    /// `(D(φ), D'(φ))` (module documentation).
    #[inline]
    fn diffusivity_with_derivative(&self, phi: f64) -> (f64, f64) {
        let solid = 1.0 - phi;
        let one_minus_lnj = 1.0 - (self.ln_solid0 - solid.ln());
        let ratio = phi / solid;
        let value = self.c * phi * phi * phi * one_minus_lnj / solid;
        let first = self.c * phi * phi / solid * ((3.0 + ratio) * one_minus_lnj - ratio);
        (value, first)
    }

    /// `ż = f(t, z)` into `out` (both of length `n`).
    pub fn rhs(&self, t: f64, z: &[f64], out: &mut [f64]) {
        let n = self.n;
        let (a, adot, h) = self.loading(t);
        let shift = self.phi0 - a;
        let inv_h = 1.0 / h;
        let width = 1.0 / n as f64;
        let n_f = n as f64;
        // Face 0: the piston's prescribed flux.
        let mut g_left = -adot;
        let mut u_left = (z[0] + shift) * inv_h;
        let mut d_left = self.diffusivity(u_left);
        for i in 0..n {
            let g_right = if i + 1 < n {
                let u_right = (z[i + 1] + shift) * inv_h;
                let d_right = self.diffusivity(u_right);
                let xi = (i + 1) as f64 * width;
                let g = -0.5 * (d_left + d_right) * (u_right - u_left) * n_f * inv_h
                    - adot * (1.0 - xi) * 0.5 * (u_left + u_right);
                u_left = u_right;
                d_left = d_right;
                g
            } else {
                0.0
            };
            out[i] = -(g_right - g_left) * n_f + adot;
            g_left = g_right;
        }
    }

    /// `out = (∂f/∂z)(t, z) · v`, the analytic tridiagonal Jacobian applied without assembly.
    pub fn jacobian_mul(&self, t: f64, z: &[f64], v: &[f64], out: &mut [f64]) {
        let n = self.n;
        let (a, adot, h) = self.loading(t);
        let shift = self.phi0 - a;
        let inv_h = 1.0 / h;
        let width = 1.0 / n as f64;
        let n_f = n as f64;
        // dG_k = g_l v_{k−1} + g_r v_k with g_l = ∂G_k/∂u_{k−1}, g_r = ∂G_k/∂u_k; ∂u/∂z = 1/h.
        let mut dg_left = 0.0;
        let mut u_left = (z[0] + shift) * inv_h;
        let (mut d_left, mut dd_left) = self.diffusivity_with_derivative(u_left);
        for i in 0..n {
            let dg_right = if i + 1 < n {
                let u_right = (z[i + 1] + shift) * inv_h;
                let (d_right, dd_right) = self.diffusivity_with_derivative(u_right);
                let xi = (i + 1) as f64 * width;
                let grad = (u_right - u_left) * n_f;
                let mean = 0.5 * (d_left + d_right);
                let advection = -adot * (1.0 - xi) * 0.5;
                let g_l = -0.5 * dd_left * grad * inv_h + mean * n_f * inv_h + advection;
                let g_r = -0.5 * dd_right * grad * inv_h - mean * n_f * inv_h + advection;
                u_left = u_right;
                d_left = d_right;
                dd_left = dd_right;
                (g_l * v[i] + g_r * v[i + 1]) * inv_h
            } else {
                0.0
            };
            out[i] = -(dg_right - dg_left) * n_f;
            dg_left = dg_right;
        }
    }

    /// Compares [`rhs`](Self::rhs) and [`jacobian_mul`](Self::jacobian_mul) with `model`'s
    /// `rhs` and analytic `jacobian` at each `(t, z)` of `states` (for the Jacobian, applied to
    /// an alternating vector); the largest difference relative to the largest magnitude must be
    /// at most `tolerance`. Returns the largest relative differences `(rhs, jacobian)`.
    pub fn check_against<S: OdeSystem + ?Sized>(
        &self,
        model: &S,
        states: &[(f64, Vec<f64>)],
        tolerance: f64,
    ) -> Result<(f64, f64), PeerMismatch> {
        let n = self.n;
        let (mut ours, mut theirs) = (vec![0.0; n], vec![0.0; n]);
        let mut jacobian = Matrix::zeros(n, &model.jacobian_structure());
        let v: Vec<f64> = (0..n).map(|i| 1.0 + 0.5 * (i % 3) as f64).collect();
        let (mut worst_rhs, mut worst_jac) = (0.0_f64, 0.0_f64);
        for (t, z) in states {
            let t = *t;
            self.rhs(t, z, &mut ours);
            model
                .rhs(t, z, &mut theirs)
                .map_err(|_| PeerMismatch::Refused { t })?;
            let relative = relative_max_difference(&ours, &theirs);
            worst_rhs = worst_rhs.max(relative);
            if relative.is_nan() || relative > tolerance {
                return Err(PeerMismatch::Rhs {
                    t,
                    relative,
                    tolerance,
                });
            }
            self.jacobian_mul(t, z, &v, &mut ours);
            jacobian.set_zero();
            match model.jacobian(t, z, &mut jacobian) {
                Some(Ok(())) => jacobian.mul_vec(&v, &mut theirs),
                _ => return Err(PeerMismatch::Refused { t }),
            }
            let relative = relative_max_difference(&ours, &theirs);
            worst_jac = worst_jac.max(relative);
            if relative.is_nan() || relative > tolerance {
                return Err(PeerMismatch::Jacobian {
                    t,
                    relative,
                    tolerance,
                });
            }
        }
        Ok((worst_rhs, worst_jac))
    }
}

/// `max |x − y| / max |y|`.
fn relative_max_difference(x: &[f64], y: &[f64]) -> f64 {
    let scale = y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let difference = x
        .iter()
        .zip(y)
        .fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
    difference / scale
}
