//! Quasi-static solution of the full nonlinear model ("qs", paper §3.5, eqs 3.14–3.16),
//! exact as T → ∞ for any amplitude and any constitutive laws.
//!
//! With ∂φ/∂t ≪ ∂F/∂x the flux is uniform, hence zero, so φ is uniform; mass conservation
//! ∫_a^1 φ dx = φ0 − a (solid volume 1 − φ0 in a layer of length 1 − a) gives
//!
//! ```text
//! φ_qs(t) = (φ0 − a)/(1 − a),   J = 1 − a,   u_s = a(1 − x)/(1 − a),   x ∈ [a, 1].
//! ```
//!
//! Material points move as x = a + (1 − a)X, so v_s = ȧ(1 − X) = ȧ(1 − x)/(1 − a)
//! (v_s(a) = ȧ, v_s(1) = 0) and, by eq. 2.20, with (1 − φ)/φ = (1 − φ0)/(φ0 − a),
//!
//! ```text
//! v_f,qs = −[(1 − φ0)/(φ0 − a)] · ȧ(1 − x)/(1 − a).
//! ```
//!
//! The paper's eq. 3.16 prints (1 − a)² in the last denominator; that version violates
//! v_s(a) = ȧ by the factor 1/(1 − a) and continuity (docs/theory.md).

use super::linear::check_t;
use super::AnalyticSolution;
use crate::error::{check_open, PoroError};
use crate::loading::{CosineLoading, Loading};
use crate::parameters::Parameters;

/// The quasi-static solution for any loading a(t) with sup a < φ0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuasiStatic<L> {
    phi0: f64,
    loading: L,
}

impl QuasiStatic<CosineLoading> {
    /// The solution for the paper's cosine loading with parameters (φ0, A, T).
    pub fn from_parameters(params: Parameters) -> Self {
        Self {
            phi0: params.phi0(),
            loading: params.loading(),
        }
    }
}

impl<L: Loading> QuasiStatic<L> {
    /// The solution for relaxed porosity φ0 ∈ (0, 1) and a loading with sup a < φ0.
    pub fn new(phi0: f64, loading: L) -> Result<Self, PoroError> {
        let phi0 = check_open("φ0 (relaxed porosity)", phi0, 0.0, 1.0)?;
        check_open(
            "sup a (loading amplitude)",
            loading.max_position(),
            f64::NEG_INFINITY,
            phi0,
        )?;
        Ok(Self { phi0, loading })
    }

    /// The uniform porosity (φ0 − a)/(1 − a) at time t.
    pub fn uniform_porosity(&self, t: f64) -> Result<f64, PoroError> {
        let a = self.loading.position(check_t(t)?);
        Ok((self.phi0 - a) / (1.0 - a))
    }

    /// (a, ȧ) at t after checking x ∈ [a(t), 1].
    fn state(&self, x: f64, t: f64) -> Result<(f64, f64), PoroError> {
        let t = check_t(t)?;
        let a = self.loading.position(t);
        if !(x >= a && x <= 1.0) {
            return Err(PoroError::invalid(
                "x (position)",
                x,
                format!("[a(t) = {a}, 1]"),
            ));
        }
        Ok((a, self.loading.velocity(t)))
    }
}

impl<L: Loading> AnalyticSolution for QuasiStatic<L> {
    fn porosity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        self.state(x, t)?;
        self.uniform_porosity(t)
    }

    fn displacement(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (a, _) = self.state(x, t)?;
        Ok(a * (1.0 - x) / (1.0 - a))
    }

    fn solid_velocity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (a, adot) = self.state(x, t)?;
        Ok(adot * (1.0 - x) / (1.0 - a))
    }

    fn fluid_velocity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (a, adot) = self.state(x, t)?;
        Ok(-(1.0 - self.phi0) / (self.phi0 - a) * adot * (1.0 - x) / (1.0 - a))
    }
}
