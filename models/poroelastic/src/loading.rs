//! Piston position a(t) (dimensionless, scaled by L; a > 0 is compression).
//!
//! - [`CosineLoading`], the paper's eq. 2.1: a = (A/2)(1 − cos 2πt/T),
//!   ȧ = (πA/T) sin 2πt/T, period T; a(0) = ȧ(0) = 0, max a = A at t = T/2.
//! - [`RampHold`]: a = A s(t/τ) with the quintic smooth step s(u) = 10u³ − 15u⁴ + 6u⁵ on
//!   [0, 1] and s = 1 after, so a, ȧ and ä are continuous (ȧ = ä = 0 at both ends of the
//!   ramp); no period. A monotonic compression, then a hold during which the layer relaxes
//!   to the uniform state φ = (φ0 − A)/(1 − A).

use crate::error::{check_open, check_positive, PoroError};

/// A prescribed piston motion.
pub trait Loading {
    /// Piston position a(t).
    fn position(&self, t: f64) -> f64;
    /// Piston velocity ȧ(t).
    fn velocity(&self, t: f64) -> f64;
    /// The period, if the loading is periodic.
    fn period(&self) -> Option<f64>;
    /// sup over t of a(t) (must stay below φ0 for the pores to stay open).
    fn max_position(&self) -> f64;
    /// The time over which the loading changes appreciably (the period, or a ramp time); the
    /// model caps its time steps at a tenth of it.
    fn time_scale(&self) -> f64;
}

/// The paper's cosine loading a = (A/2)(1 − cos 2πt/T).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CosineLoading {
    amplitude: f64,
    period: f64,
}

impl CosineLoading {
    /// Amplitude A ∈ (0, 1) and period T ∈ (0, ∞).
    pub fn new(amplitude: f64, period: f64) -> Result<Self, PoroError> {
        Ok(Self {
            amplitude: check_open("A (loading amplitude)", amplitude, 0.0, 1.0)?,
            period: check_positive("T (loading period)", period)?,
        })
    }

    /// Built from values already validated by [`crate::Parameters`].
    pub(crate) fn from_validated(amplitude: f64, period: f64) -> Self {
        Self { amplitude, period }
    }

    /// The amplitude A.
    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }

    /// Angular frequency ω = 2π/T.
    pub fn angular_frequency(&self) -> f64 {
        2.0 * std::f64::consts::PI / self.period
    }
}

impl Loading for CosineLoading {
    fn position(&self, t: f64) -> f64 {
        0.5 * self.amplitude * (1.0 - (self.angular_frequency() * t).cos())
    }
    fn velocity(&self, t: f64) -> f64 {
        std::f64::consts::PI * self.amplitude / self.period * (self.angular_frequency() * t).sin()
    }
    fn period(&self) -> Option<f64> {
        Some(self.period)
    }
    fn time_scale(&self) -> f64 {
        self.period
    }
    fn max_position(&self) -> f64 {
        self.amplitude
    }
}

/// Smooth ramp to a = A over a time τ, then hold.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RampHold {
    amplitude: f64,
    ramp_time: f64,
}

impl RampHold {
    /// Final position A ∈ (0, 1) reached at ramp time τ ∈ (0, ∞).
    pub fn new(amplitude: f64, ramp_time: f64) -> Result<Self, PoroError> {
        Ok(Self {
            amplitude: check_open("A (ramp amplitude)", amplitude, 0.0, 1.0)?,
            ramp_time: check_positive("τ (ramp time)", ramp_time)?,
        })
    }

    /// The ramp time τ.
    pub fn ramp_time(&self) -> f64 {
        self.ramp_time
    }

    fn fraction(&self, t: f64) -> f64 {
        (t / self.ramp_time).clamp(0.0, 1.0)
    }
}

impl Loading for RampHold {
    fn position(&self, t: f64) -> f64 {
        let u = self.fraction(t);
        self.amplitude * u * u * u * (10.0 + u * (-15.0 + 6.0 * u))
    }
    fn velocity(&self, t: f64) -> f64 {
        let u = self.fraction(t);
        // d/du (10u³ − 15u⁴ + 6u⁵) = 30u²(1 − u)²
        let w = u * (1.0 - u);
        self.amplitude * 30.0 * w * w / self.ramp_time
    }
    fn period(&self) -> Option<f64> {
        None
    }
    fn time_scale(&self) -> f64 {
        self.ramp_time
    }
    fn max_position(&self) -> f64 {
        self.amplitude
    }
}
