//! The three dimensionless control parameters (paper §2.9): relaxed porosity φ0, loading
//! amplitude A (scaled by L: the peak compression of a(t) = (A/2)(1 − cos 2πt/T), whose mean
//! is A/2) and loading period T (scaled by T_pe = μL²/(k0 M)).
//!
//! Admissible set: 0 < φ0 < 1, 0 < A < φ0 (so A < 1 and the quasi-static porosity
//! (φ0 − a)/(1 − a) stays positive), 0 < T < ∞. Deserialisation validates too.

use serde::{Deserialize, Serialize};

use crate::error::{check_open, check_positive, PoroError};
use crate::loading::CosineLoading;

/// Validated (φ0, A, T).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RawParameters")]
pub struct Parameters {
    phi0: f64,
    amplitude: f64,
    period: f64,
}

/// Unvalidated field set, the serde form of [`Parameters`].
#[derive(Debug, Clone, Copy, Deserialize)]
struct RawParameters {
    phi0: f64,
    amplitude: f64,
    period: f64,
}

impl TryFrom<RawParameters> for Parameters {
    type Error = PoroError;
    fn try_from(raw: RawParameters) -> Result<Self, PoroError> {
        Parameters::new(raw.phi0, raw.amplitude, raw.period)
    }
}

impl Parameters {
    /// Validates φ0 ∈ (0, 1), A ∈ (0, φ0), T ∈ (0, ∞), in that order.
    pub fn new(phi0: f64, amplitude: f64, period: f64) -> Result<Self, PoroError> {
        let phi0 = check_open("φ0 (relaxed porosity)", phi0, 0.0, 1.0)?;
        let amplitude = check_open("A (loading amplitude)", amplitude, 0.0, phi0)?;
        let period = check_positive("T (loading period)", period)?;
        Ok(Self {
            phi0,
            amplitude,
            period,
        })
    }

    /// The paper's figure-2 case: φ0 = 0.75, A = 0.2, T = 0.3π.
    pub fn figure2() -> Self {
        Self {
            phi0: 0.75,
            amplitude: 0.2,
            period: 0.3 * std::f64::consts::PI,
        }
    }

    /// Relaxed porosity φ0.
    pub fn phi0(&self) -> f64 {
        self.phi0
    }

    /// Loading amplitude A: the peak compression, max a(t) (the mean of a(t) is A/2).
    pub fn amplitude(&self) -> f64 {
        self.amplitude
    }

    /// Loading period T.
    pub fn period(&self) -> f64 {
        self.period
    }

    /// The paper's cosine loading with this A and T.
    pub fn loading(&self) -> CosineLoading {
        // A ∈ (0, φ0) ⊂ (0, 1) and T > 0 were validated, so this cannot fail; build directly.
        CosineLoading::from_validated(self.amplitude, self.period)
    }
}
