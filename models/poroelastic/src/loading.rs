//! Piston position a(t) (dimensionless, scaled by L; a > 0 is compression).
//!
//! - [`CosineLoading`], the paper's eq. 2.1: a = (A/2)(1 − cos 2πt/T),
//!   ȧ = (πA/T) sin 2πt/T, period T; a(0) = ȧ(0) = 0, max a = A at t = T/2.
//! - [`RampHold`]: a = A s(t/τ) with the quintic smooth step s(u) = 10u³ − 15u⁴ + 6u⁵ on
//!   [0, 1] and s = 1 after, so a, ȧ and ä are continuous (ȧ = ä = 0 at both ends of the
//!   ramp); no period. A monotonic compression, then a hold during which the layer relaxes
//!   to the uniform state φ = (φ0 − A)/(1 − A).
//! - [`Ramped`]: any loading a(t) with its amplitude grown smoothly from 0 over a ramp time
//!   τ, a_r(t) = s(t/τ) a(t), ȧ_r = s'(t/τ) a(t)/τ + s(t/τ) ȧ(t), with the same smooth step
//!   s (a_r, ȧ_r and ä_r continuous). With τ = N T the cosine loading reaches its full
//!   amplitude after N cycles, as a dynamic testing machine does, and is exactly periodic
//!   from t = N T on ([`Loading::settled_time`]). Linear poroelasticity shows why this
//!   matters: started from rest at full amplitude, the first compression strains the piston
//!   by 0.949 A √(π/T) (the early-time solution's I_max), more than the periodic regime's
//!   (½ + 0.707 √(π/T)) A, so a periodic state may exist where a start from rest closes the
//!   pores (`docs/figures.md`, figures 3 and 4).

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
    /// The time from which the loading is exactly periodic (0 unless it is ramped up first).
    fn settled_time(&self) -> f64 {
        0.0
    }
    /// The load S(t) on the piston (compression positive, scaled by M) when the piston is
    /// stress-controlled ([`crate::protocol::Protocol::stress`]); `None` (the default) when
    /// [`position`](Self::position) prescribes it. Under stress control the position is an
    /// outcome of the model, which measures it from the state.
    fn load(&self, _t: f64) -> Option<f64> {
        None
    }
    /// Under stress control, the load S(0⁻) the layer is in equilibrium with at t = 0 (before
    /// a step); `None` under displacement control.
    fn preload(&self) -> Option<f64> {
        None
    }
}

/// The quintic smooth step s(u) = 10u³ − 15u⁴ + 6u⁵ on [0, 1] (u clamped), and its
/// derivative s'(u) = 30u²(1 − u)².
fn smooth_step(u: f64) -> (f64, f64) {
    let u = u.clamp(0.0, 1.0);
    let w = u * (1.0 - u);
    (u * u * u * (10.0 + u * (-15.0 + 6.0 * u)), 30.0 * w * w)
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
}

impl Loading for RampHold {
    fn position(&self, t: f64) -> f64 {
        self.amplitude * smooth_step(t / self.ramp_time).0
    }
    fn velocity(&self, t: f64) -> f64 {
        self.amplitude * smooth_step(t / self.ramp_time).1 / self.ramp_time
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

/// A loading whose amplitude grows smoothly from 0 to full over a ramp time τ (module
/// documentation); τ = 0 is the loading itself.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ramped<L> {
    inner: L,
    ramp_time: f64,
}

impl<L: Loading> Ramped<L> {
    /// `inner` ramped up over τ = `ramp_time` ≥ 0 (0: no ramp).
    pub fn new(inner: L, ramp_time: f64) -> Result<Self, PoroError> {
        if !(ramp_time >= 0.0 && ramp_time.is_finite()) {
            return Err(PoroError::InvalidSetting {
                name: "τ (ramp time)",
                value: ramp_time,
                allowed: "[0, inf): 0 for no ramp",
            });
        }
        Ok(Self { inner, ramp_time })
    }

    /// `inner` ramped up over `cycles` of its period (the loading itself if it has none or
    /// `cycles` is 0).
    pub fn over_cycles(inner: L, cycles: usize) -> Self {
        let ramp_time = inner.period().map_or(0.0, |t| cycles as f64 * t);
        Self { inner, ramp_time }
    }

    /// The ramp time τ.
    pub fn ramp_time(&self) -> f64 {
        self.ramp_time
    }

    /// The loading being ramped.
    pub fn inner(&self) -> &L {
        &self.inner
    }

    fn envelope(&self, t: f64) -> (f64, f64) {
        if self.ramp_time > 0.0 {
            let (s, ds) = smooth_step(t / self.ramp_time);
            (s, ds / self.ramp_time)
        } else {
            (1.0, 0.0)
        }
    }
}

impl<L: Loading> Loading for Ramped<L> {
    fn position(&self, t: f64) -> f64 {
        self.envelope(t).0 * self.inner.position(t)
    }
    fn velocity(&self, t: f64) -> f64 {
        let (s, ds) = self.envelope(t);
        ds * self.inner.position(t) + s * self.inner.velocity(t)
    }
    fn period(&self) -> Option<f64> {
        self.inner.period()
    }
    fn max_position(&self) -> f64 {
        self.inner.max_position()
    }
    fn time_scale(&self) -> f64 {
        self.inner.time_scale()
    }
    fn settled_time(&self) -> f64 {
        self.ramp_time.max(self.inner.settled_time())
    }
}
