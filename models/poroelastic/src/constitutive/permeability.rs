//! The permeability laws of the paper, normalised by k0 = k(φ0):
//!
//! | law | k(φ) | dk/dφ |
//! |---|---|---|
//! | Kozeny–Carman (eq. 2.6) | c φ³/(1 − φ)², c = (1 − φ0)²/φ0³ | c φ²(3 − φ)/(1 − φ)³ |
//! | power law (appendix A) | (φ/φ0)^n, n = 3 in the paper | (n/φ0)(φ/φ0)^(n−1) |
//! | constant | 1 | 0 |
//!
//! All three have k(φ0) = 1 and k > 0 on (0, 1). The Holmes–Mow law is in `holmes_mow.rs`.

use super::{check_phi0, BuiltinLaw, Derivatives1, Permeability, PermeabilityKind};
use super::{LawParameter, ParameterRange, MAX_LAW_PARAMETERS};
use crate::error::PoroError;

/// The power-law exponent used in the paper's appendix A.
pub const DEFAULT_POWER_EXPONENT: f64 = 3.0;

/// Normalised Kozeny–Carman permeability (paper eq. 2.6, after MacMinn et al. 2016).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KozenyCarman {
    phi0: f64,
    prefactor: f64,
}

impl KozenyCarman {
    /// The law for relaxed porosity φ0 ∈ (0, 1).
    pub fn new(phi0: f64) -> Result<Self, PoroError> {
        let phi0 = check_phi0(phi0)?;
        let solid0 = 1.0 - phi0;
        Ok(Self {
            phi0,
            prefactor: solid0 * solid0 / (phi0 * phi0 * phi0),
        })
    }
}

impl BuiltinLaw for KozenyCarman {
    const PARAMETERS: &'static [LawParameter] = &[];
    fn with_parameters(phi0: f64, _values: &[f64]) -> Result<Self, PoroError> {
        Self::new(phi0)
    }
    fn parameter_values(&self) -> [f64; MAX_LAW_PARAMETERS] {
        [0.0; MAX_LAW_PARAMETERS]
    }
}

impl Permeability for KozenyCarman {
    fn name(&self) -> &str {
        PermeabilityKind::KozenyCarman.name()
    }
    fn relaxed_porosity(&self) -> f64 {
        self.phi0
    }
    fn evaluate(&self, phi: f64) -> Derivatives1 {
        let solid = 1.0 - phi;
        let phi2 = phi * phi;
        Derivatives1 {
            value: self.prefactor * phi2 * phi / (solid * solid),
            first: self.prefactor * phi2 * (3.0 - phi) / (solid * solid * solid),
        }
    }
}

/// Power-law permeability k = (φ/φ0)^n (paper appendix A, n = 3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerLaw {
    phi0: f64,
    exponent: f64,
}

impl PowerLaw {
    /// The law with the paper's exponent n = 3.
    pub fn new(phi0: f64) -> Result<Self, PoroError> {
        Self::with_exponent(phi0, DEFAULT_POWER_EXPONENT)
    }

    /// The law with exponent n ∈ (0, ∞) (n = 0 is [`ConstantPermeability`]).
    pub fn with_exponent(phi0: f64, exponent: f64) -> Result<Self, PoroError> {
        let phi0 = check_phi0(phi0)?;
        if !(exponent > 0.0 && exponent.is_finite()) {
            return Err(PoroError::invalid(
                "n (power-law exponent)",
                exponent,
                "(0, ∞)",
            ));
        }
        Ok(Self { phi0, exponent })
    }

    /// The exponent n.
    pub fn exponent(&self) -> f64 {
        self.exponent
    }
}

impl BuiltinLaw for PowerLaw {
    const PARAMETERS: &'static [LawParameter] = &[LawParameter {
        key: "n",
        meaning: "exponent of φ/φ0",
        default: DEFAULT_POWER_EXPONENT,
        range: ParameterRange::above(0.0),
    }];
    fn with_parameters(phi0: f64, values: &[f64]) -> Result<Self, PoroError> {
        Self::with_exponent(phi0, values[0])
    }
    fn parameter_values(&self) -> [f64; MAX_LAW_PARAMETERS] {
        [self.exponent, 0.0]
    }
}

impl Permeability for PowerLaw {
    fn name(&self) -> &str {
        PermeabilityKind::PowerLaw.name()
    }
    fn relaxed_porosity(&self) -> f64 {
        self.phi0
    }
    fn evaluate(&self, phi: f64) -> Derivatives1 {
        let ratio = phi / self.phi0;
        let lower = ratio.powf(self.exponent - 1.0);
        Derivatives1 {
            value: lower * ratio,
            first: self.exponent * lower / self.phi0,
        }
    }
}

/// Constant permeability k = k0 (the linear-poroelastic limit; "non-physical" for large
/// deformations, paper appendix A, but needed for appendix E).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantPermeability {
    phi0: f64,
}

impl ConstantPermeability {
    /// The law for relaxed porosity φ0 ∈ (0, 1).
    pub fn new(phi0: f64) -> Result<Self, PoroError> {
        Ok(Self {
            phi0: check_phi0(phi0)?,
        })
    }
}

impl BuiltinLaw for ConstantPermeability {
    const PARAMETERS: &'static [LawParameter] = &[];
    fn with_parameters(phi0: f64, _values: &[f64]) -> Result<Self, PoroError> {
        Self::new(phi0)
    }
    fn parameter_values(&self) -> [f64; MAX_LAW_PARAMETERS] {
        [0.0; MAX_LAW_PARAMETERS]
    }
}

impl Permeability for ConstantPermeability {
    fn name(&self) -> &str {
        PermeabilityKind::Constant.name()
    }
    fn relaxed_porosity(&self) -> f64 {
        self.phi0
    }
    fn evaluate(&self, _phi: f64) -> Derivatives1 {
        Derivatives1 {
            value: 1.0,
            first: 0.0,
        }
    }
}
