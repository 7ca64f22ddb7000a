//! Averages and scales of the paper's §3.1 and §3.6.
//!
//! The layer holds solid volume 1 − φ0 in length 1 − a, so the spatial mean porosity is
//! ⟨φ⟩(t) = (φ0 − a)/(1 − a) = 1 − (1 − φ0)/(1 − a) (eq. 3.1). Over a cycle of
//! a = (A/2)(1 − cos θ), 1 − a = p + q cos θ with p = 1 − A/2, q = A/2, and
//! (1/2π)∮ dθ/(p + q cos θ) = 1/√(p² − q²) = 1/√(1 − A), hence (eq. 3.2)
//! ⟨φ̄⟩ = 1 − (1 − φ0)/√(1 − A). The scales (eqs 3.18–3.21) are
//! Δφ^M = |(φ0 − A)/(1 − A) − ⟨φ̄⟩| (the paper prints it without the absolute value, which
//! is negative), v_s* = 2A/T (mean piston speed), v_f* = ((1 − φ0)/φ0) v_s*,
//! q_f* = φ0 v_f*.

use crate::parameters::Parameters;

/// The spatial mean porosity (φ0 − a)/(1 − a) for piston position a.
pub fn spatial_mean_porosity(phi0: f64, a: f64) -> f64 {
    (phi0 - a) / (1.0 - a)
}

/// The normalising scales of the figures.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scales {
    /// ⟨φ̄⟩ = 1 − (1 − φ0)/√(1 − A), the cycle mean of the spatial mean porosity.
    pub mean_porosity: f64,
    /// Δφ^M = |(φ0 − A)/(1 − A) − ⟨φ̄⟩|.
    pub porosity_change: f64,
    /// v_s* = 2A/T.
    pub solid_velocity: f64,
    /// v_f* = ((1 − φ0)/φ0) 2A/T.
    pub fluid_velocity: f64,
    /// q_f* = φ0 v_f*.
    pub fluid_flux: f64,
}

impl Scales {
    /// The scales for parameters (φ0, A, T).
    pub fn new(params: &Parameters) -> Self {
        let (phi0, a, period) = (params.phi0(), params.amplitude(), params.period());
        let mean_porosity = 1.0 - (1.0 - phi0) / (1.0 - a).sqrt();
        let solid_velocity = 2.0 * a / period;
        let fluid_velocity = (1.0 - phi0) / phi0 * solid_velocity;
        Self {
            mean_porosity,
            porosity_change: (spatial_mean_porosity(phi0, a) - mean_porosity).abs(),
            solid_velocity,
            fluid_velocity,
            fluid_flux: phi0 * fluid_velocity,
        }
    }
}
