//! The four elasticity laws of the paper (eqs 2.16, 2.22 and A.1–A.2), written in the
//! volume ratio J = (1 − φ0)/(1 − φ) and scaled by the oedometric modulus M = Λ + 2G:
//!
//! | law | σ'(J) | σ'_J | σ'_JJ |
//! |---|---|---|---|
//! | linear | 1 − 1/J = (φ − φ0)/(1 − φ0) | 1/J² | −2/J³ |
//! | Hencky | ln J / J | (1 − ln J)/J² | (2 ln J − 3)/J³ |
//! | Neo-Hookean | [(J − 1/J) + r(J − 1)]/(r + 2) | [1 + 1/J² + r]/(r + 2) | −2/(J³(r + 2)) |
//! | log-Neo-Hookean | [(J − 1/J) + r ln J/J]/(r + 2) | [1 + 1/J² + r(1 − ln J)/J²]/(r + 2) | [−2 + r(2 ln J − 3)]/(J³(r + 2)) |
//!
//! with r = Λ/G (the paper's appendix A uses r = 0.515 after Ferguson et al. 2004). Every law
//! has σ'(1) = 0 and σ'_J(1) = 1. Hencky's σ'_J changes sign at J = e (the stress peaks at
//! σ' = 1/e in tension), so its diffusivity is positive only for φ < 1 − (1 − φ0)/e.

use super::{check_phi0, BuiltinLaw, Derivatives2, Elasticity, ElasticityKind};
use super::{LawParameter, ParameterRange, MAX_LAW_PARAMETERS};
use crate::error::PoroError;
use std::marker::PhantomData;

/// Λ/G used for both Neo-Hookean laws in the paper's appendix A.
pub const DEFAULT_LAME_RATIO: f64 = 0.515;

fn check_lame_ratio(ratio: f64) -> Result<f64, PoroError> {
    if ratio >= 0.0 && ratio.is_finite() {
        Ok(ratio)
    } else {
        Err(PoroError::invalid(
            "Λ/G (Lamé ratio)",
            ratio,
            "[0, ∞) (Poisson ratio ≥ 0)",
        ))
    }
}

/// Linear elasticity σ' = (φ − φ0)/(1 − φ0) (paper eq. 2.22).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearElastic {
    phi0: f64,
}

impl LinearElastic {
    /// The law for relaxed porosity φ0 ∈ (0, 1).
    pub fn new(phi0: f64) -> Result<Self, PoroError> {
        Ok(Self {
            phi0: check_phi0(phi0)?,
        })
    }
}

impl BuiltinLaw for LinearElastic {
    const PARAMETERS: &'static [LawParameter] = &[];
    fn with_parameters(phi0: f64, _values: &[f64]) -> Result<Self, PoroError> {
        Self::new(phi0)
    }
    fn parameter_values(&self) -> [f64; MAX_LAW_PARAMETERS] {
        [0.0; MAX_LAW_PARAMETERS]
    }
}

impl Elasticity for LinearElastic {
    fn name(&self) -> &str {
        ElasticityKind::Linear.name()
    }
    fn relaxed_porosity(&self) -> f64 {
        self.phi0
    }
    fn evaluate_j(&self, j: f64) -> Derivatives2 {
        let inv = 1.0 / j;
        Derivatives2 {
            value: 1.0 - inv,
            first: inv * inv,
            second: -2.0 * inv * inv * inv,
        }
    }
}

/// Hencky elasticity σ' = ln J / J (paper eq. 2.16).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hencky {
    phi0: f64,
}

impl Hencky {
    /// The law for relaxed porosity φ0 ∈ (0, 1).
    pub fn new(phi0: f64) -> Result<Self, PoroError> {
        Ok(Self {
            phi0: check_phi0(phi0)?,
        })
    }
}

impl BuiltinLaw for Hencky {
    const PARAMETERS: &'static [LawParameter] = &[];
    fn with_parameters(phi0: f64, _values: &[f64]) -> Result<Self, PoroError> {
        Self::new(phi0)
    }
    fn parameter_values(&self) -> [f64; MAX_LAW_PARAMETERS] {
        [0.0; MAX_LAW_PARAMETERS]
    }
}

impl Elasticity for Hencky {
    fn name(&self) -> &str {
        ElasticityKind::Hencky.name()
    }
    fn relaxed_porosity(&self) -> f64 {
        self.phi0
    }
    fn evaluate_j(&self, j: f64) -> Derivatives2 {
        let l = j.ln();
        let inv = 1.0 / j;
        Derivatives2 {
            value: l * inv,
            first: (1.0 - l) * inv * inv,
            second: (2.0 * l - 3.0) * inv * inv * inv,
        }
    }
}

/// The volumetric term of the compressible Neo-Hookean family (paper appendix A): with the
/// Lamé ratio r = Λ/G,
///
/// ```text
/// σ'(J) = [(J − 1/J) + r g(J)]/(r + 2),
/// ```
///
/// `g(J) = J − 1` for [`NeoHookean`] and `g(J) = ln J / J` for [`LogNeoHookean`]; g(1) = 0 and
/// g'(1) = 1 give σ'(1) = 0 and σ'_J(1) = 1.
pub trait VolumetricTerm {
    /// Which built-in law the term makes.
    const KIND: ElasticityKind;
    /// r g(J), r g'(J), r g''(J), given `inv` = 1/J.
    fn scaled(r: f64, j: f64, inv: f64) -> Derivatives2;
}

/// `g(J) = J − 1`: the Neo-Hookean law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Standard;

impl VolumetricTerm for Standard {
    const KIND: ElasticityKind = ElasticityKind::NeoHookean;
    fn scaled(r: f64, j: f64, _inv: f64) -> Derivatives2 {
        Derivatives2 {
            value: r * (j - 1.0),
            first: r,
            second: 0.0,
        }
    }
}

/// `g(J) = ln J / J`: the logarithmic Neo-Hookean law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Logarithmic;

impl VolumetricTerm for Logarithmic {
    const KIND: ElasticityKind = ElasticityKind::LogNeoHookean;
    fn scaled(r: f64, j: f64, inv: f64) -> Derivatives2 {
        let l = j.ln();
        Derivatives2 {
            value: r * l * inv,
            first: r * (1.0 - l) * inv * inv,
            second: r * (2.0 * l - 3.0) * inv * inv * inv,
        }
    }
}

/// A compressible Neo-Hookean law σ' = [G(J² − 1)/J + Λ g(J)]/(Λ + 2G) with the volumetric
/// term `V` ([`VolumetricTerm`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CompressibleNeoHookean<V> {
    phi0: f64,
    ratio: f64,
    term: PhantomData<V>,
}

/// Neo-Hookean elasticity σ' = [G(J² − 1)/J + Λ(J − 1)]/(Λ + 2G) (paper appendix A).
pub type NeoHookean = CompressibleNeoHookean<Standard>;

/// Logarithmic Neo-Hookean elasticity σ' = [G(J² − 1)/J + Λ ln J / J]/(Λ + 2G)
/// (paper appendix A).
pub type LogNeoHookean = CompressibleNeoHookean<Logarithmic>;

impl<V> CompressibleNeoHookean<V> {
    /// The law with the paper's Λ/G = 0.515.
    pub fn new(phi0: f64) -> Result<Self, PoroError> {
        Self::with_lame_ratio(phi0, DEFAULT_LAME_RATIO)
    }

    /// The law with Lamé ratio Λ/G ∈ [0, ∞).
    pub fn with_lame_ratio(phi0: f64, lame_ratio: f64) -> Result<Self, PoroError> {
        Ok(Self {
            phi0: check_phi0(phi0)?,
            ratio: check_lame_ratio(lame_ratio)?,
            term: PhantomData,
        })
    }

    /// Λ/G.
    pub fn lame_ratio(&self) -> f64 {
        self.ratio
    }
}

impl<V> BuiltinLaw for CompressibleNeoHookean<V> {
    const PARAMETERS: &'static [LawParameter] = &[LawParameter {
        key: "lambda_over_g",
        meaning: "Lamé ratio Λ/G",
        default: DEFAULT_LAME_RATIO,
        range: ParameterRange::at_least(0.0),
    }];
    fn with_parameters(phi0: f64, values: &[f64]) -> Result<Self, PoroError> {
        Self::with_lame_ratio(phi0, values[0])
    }
    fn parameter_values(&self) -> [f64; MAX_LAW_PARAMETERS] {
        [self.ratio, 0.0]
    }
}

impl<V: VolumetricTerm> Elasticity for CompressibleNeoHookean<V> {
    fn name(&self) -> &str {
        V::KIND.name()
    }
    fn relaxed_porosity(&self) -> f64 {
        self.phi0
    }
    fn evaluate_j(&self, j: f64) -> Derivatives2 {
        let inv = 1.0 / j;
        let scale = 1.0 / (self.ratio + 2.0);
        let g = V::scaled(self.ratio, j, inv);
        Derivatives2 {
            value: ((j - inv) + g.value) * scale,
            first: (1.0 + inv * inv + g.first) * scale,
            second: (-2.0 * inv * inv * inv + g.second) * scale,
        }
    }
}
