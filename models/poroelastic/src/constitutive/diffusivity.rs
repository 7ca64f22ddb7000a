//! The pair of laws the model is generic over, and the poroelastic diffusivities built
//! from it.
//!
//! Eulerian (paper eqs 2.15 and 2.25, dimensionless): with σ' = σ'(φ), k = k(φ),
//!
//! ```text
//! D(φ)  = (1 − φ) k σ'_φ,
//! D'(φ) = −k σ'_φ + (1 − φ) k_φ σ'_φ + (1 − φ) k σ'_φφ,
//! ```
//!
//! the Jacobian of the flux −D(φ)∂φ/∂x needs D'(φ).
//!
//! Lagrangian (reference coordinate X, v_s = D_L(J) ∂J/∂X): with k(J) = k(φ(J)),
//! dk/dJ = k_φ (1 − φ0)/J²,
//!
//! ```text
//! D_L(J)  = k σ'_J / J,
//! D_L'(J) = (k_J σ'_J + k σ'_JJ)/J − k σ'_J/J².
//! ```
//!
//! Both equal 1 at the relaxed state. A non-positive value (Hencky beyond J = e) is refused
//! with [`PoroError::NonPositiveDiffusivity`]: the flow equation is ill-posed there.

use super::{
    porosity_of_volume_ratio, Derivatives1, Elasticity, ElasticityLaw, Permeability,
    PermeabilityLaw,
};
use crate::error::PoroError;

/// A diffusivity and its derivative with respect to its argument (φ or J).
pub type Diffusivity = Derivatives1;

/// An elasticity law and a permeability law with the same relaxed porosity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Constitutive<E, K> {
    elasticity: E,
    permeability: K,
}

/// The built-in laws chosen at run time.
pub type StandardConstitutive = Constitutive<ElasticityLaw, PermeabilityLaw>;

impl StandardConstitutive {
    /// Both laws from their kebab-case names, with default parameters.
    pub fn from_names(elasticity: &str, permeability: &str, phi0: f64) -> Result<Self, PoroError> {
        Constitutive::new(
            ElasticityLaw::parse(elasticity, phi0)?,
            PermeabilityLaw::parse(permeability, phi0)?,
        )
    }
}

impl<E: Elasticity, K: Permeability> Constitutive<E, K> {
    /// Pairs two laws; their relaxed porosities must agree (to 1e-14 relative).
    pub fn new(elasticity: E, permeability: K) -> Result<Self, PoroError> {
        let pe = elasticity.relaxed_porosity();
        let pk = permeability.relaxed_porosity();
        if !((pe - pk).abs() <= 1e-14 * pe.abs().max(pk.abs())) {
            return Err(PoroError::MismatchedPorosity {
                elasticity: pe,
                permeability: pk,
            });
        }
        Ok(Self {
            elasticity,
            permeability,
        })
    }

    /// The elasticity law.
    pub fn elasticity(&self) -> &E {
        &self.elasticity
    }

    /// The permeability law.
    pub fn permeability(&self) -> &K {
        &self.permeability
    }

    /// The relaxed porosity φ0.
    pub fn relaxed_porosity(&self) -> f64 {
        self.elasticity.relaxed_porosity()
    }

    /// D(φ) = (1 − φ) k(φ) dσ'/dφ.
    pub fn diffusivity(&self, phi: f64) -> Result<f64, PoroError> {
        Ok(self.diffusivity_with_derivative(phi)?.value)
    }

    /// D(φ) and D'(φ).
    pub fn diffusivity_with_derivative(&self, phi: f64) -> Result<Diffusivity, PoroError> {
        let s = self.elasticity.response(phi)?;
        let k = self.permeability.response(phi)?;
        let solid = 1.0 - phi;
        let value = solid * k.value * s.first;
        let first = -k.value * s.first + solid * k.first * s.first + solid * k.value * s.second;
        self.positive(phi, value)?;
        Ok(Diffusivity { value, first })
    }

    /// D_L(J) = k σ'_J / J and D_L'(J), for the Lagrangian form v_s = D_L(J) ∂J/∂X.
    pub fn lagrangian_diffusivity(&self, j: f64) -> Result<Diffusivity, PoroError> {
        let s = self.elasticity.response_j(j)?;
        let phi0 = self.relaxed_porosity();
        let phi = porosity_of_volume_ratio(phi0, j);
        let k = self.permeability.response(phi)?;
        let k_j = k.first * (1.0 - phi0) / (j * j);
        let value = k.value * s.first / j;
        let first = (k_j * s.first + k.value * s.second) / j - value / j;
        self.positive(phi, value)?;
        Ok(Diffusivity { value, first })
    }

    fn positive(&self, phi: f64, value: f64) -> Result<(), PoroError> {
        if value > 0.0 && value.is_finite() {
            Ok(())
        } else {
            Err(PoroError::NonPositiveDiffusivity {
                phi,
                value,
                elasticity: self.elasticity.name().to_owned(),
                permeability: self.permeability.name().to_owned(),
            })
        }
    }
}
