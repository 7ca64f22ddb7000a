//! Very-fast periodic linear-poroelastic solution ("vf", paper §3.4): Stokes' second
//! problem.
//!
//! For √T ≪ 1 the periodic part of the lpe solution (see [`super::LinearPoroelastic`]),
//! ψ_p = A/2 − (A/2) Re[κ cosh(κ(1 − x))/sinh κ e^{iωt}], κ = β(1 + i), β = √(π/T), reduces
//! to κ e^{−κx} up to relative corrections e^{−2β(1−x)}, which gives the paper's formulas
//! (confirmed):
//!
//! ```text
//! φ_vf = φ0 − (1 − φ0)(A/2){1 − β e^{−βx}[cos θ − sin θ]},   θ = ωt − βx, ω = 2π/T,
//! u_vf = (A/2)[1 − x − e^{−βx} cos θ],
//! v_s  = ∂u_vf/∂t = (A/2) ω e^{−βx} sin θ,    v_f = −((1 − φ0)/φ0) v_s.
//! ```
//!
//! The terms (A/2)(1 − x) and A/2 are the static mean compression. u_vf(0) = a(t) exactly;
//! u_vf(1) = −(A/2)e^{−β} cos(ωt − β) is exponentially small, not zero.

use super::linear::check_t;
use super::AnalyticSolution;
use crate::error::PoroError;
use crate::parameters::Parameters;

/// The very-fast periodic solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VeryFast {
    params: Parameters,
}

fn check_x(x: f64) -> Result<f64, PoroError> {
    if (0.0..=1.0).contains(&x) {
        Ok(x)
    } else {
        Err(PoroError::invalid("x (position)", x, "[0, 1]"))
    }
}

impl VeryFast {
    /// The solution for parameters (φ0, A, T).
    pub fn new(params: Parameters) -> Self {
        Self { params }
    }

    fn beta(&self) -> f64 {
        (std::f64::consts::PI / self.params.period()).sqrt()
    }

    /// (e^{−βx}, θ = ωt − βx).
    fn wave(&self, x: f64, t: f64) -> Result<(f64, f64), PoroError> {
        let (x, t) = (check_x(x)?, check_t(t)?);
        let beta = self.beta();
        let omega = 2.0 * std::f64::consts::PI / self.params.period();
        Ok(((-beta * x).exp(), omega * t - beta * x))
    }
}

impl AnalyticSolution for VeryFast {
    fn porosity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (decay, theta) = self.wave(x, t)?;
        let (phi0, a) = (self.params.phi0(), self.params.amplitude());
        let strain = 0.5 * a * (1.0 - self.beta() * decay * (theta.cos() - theta.sin()));
        Ok(phi0 - (1.0 - phi0) * strain)
    }

    fn displacement(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (decay, theta) = self.wave(x, t)?;
        Ok(0.5 * self.params.amplitude() * (1.0 - x - decay * theta.cos()))
    }

    fn solid_velocity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let (decay, theta) = self.wave(x, t)?;
        let omega = 2.0 * std::f64::consts::PI / self.params.period();
        Ok(0.5 * self.params.amplitude() * omega * decay * theta.sin())
    }

    fn fluid_velocity(&self, x: f64, t: f64) -> Result<f64, PoroError> {
        let phi0 = self.params.phi0();
        Ok(-(1.0 - phi0) / phi0 * self.solid_velocity(x, t)?)
    }
}
