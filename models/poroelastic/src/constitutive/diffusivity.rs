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
    porosity_of_volume_ratio, Derivatives1, Elasticity, ElasticityLaw, ElasticitySpec,
    Permeability, PermeabilityLaw, PermeabilitySpec,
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
    /// Both laws from their written forms: a kebab-case name (default parameters) or
    /// `name:key=value,…` (`crate::constitutive::LawSpec`).
    pub fn from_names(elasticity: &str, permeability: &str, phi0: f64) -> Result<Self, PoroError> {
        Constitutive::new(
            ElasticityLaw::parse(elasticity, phi0)?,
            PermeabilityLaw::parse(permeability, phi0)?,
        )
    }

    /// Both laws from their specifications.
    pub fn from_specs(
        elasticity: &ElasticitySpec,
        permeability: &PermeabilitySpec,
        phi0: f64,
    ) -> Result<Self, PoroError> {
        Constitutive::new(
            ElasticityLaw::from_spec(elasticity, phi0)?,
            PermeabilityLaw::from_spec(permeability, phi0)?,
        )
    }
}

/// Accepted deviation from the normalisation k(φ0) = 1, σ'(1) = 0, σ'_J(1) = 1: far above the
/// round-off of a closed form (Kozeny–Carman's c φ0³/(1 − φ0)² is off by a few ulps), far below
/// any change of the model's scales.
pub const NORMALISATION_TOLERANCE: f64 = 1e-12;

/// Checks `value` against `expected` within [`NORMALISATION_TOLERANCE`] (NaN fails).
fn normalised(
    law: &str,
    quantity: &'static str,
    value: f64,
    expected: f64,
) -> Result<(), PoroError> {
    if (value - expected).abs() <= NORMALISATION_TOLERANCE {
        Ok(())
    } else {
        Err(PoroError::NotNormalised {
            law: law.to_owned(),
            quantity,
            value,
            expected,
            tolerance: NORMALISATION_TOLERANCE,
        })
    }
}

impl<E: Elasticity, K: Permeability> Constitutive<E, K> {
    /// Pairs two laws. Their relaxed porosities must agree (to 1e-14 relative), and they must
    /// satisfy the normalisation of the dimensionless model (module documentation of
    /// [`crate::constitutive`]): k(φ0) = 1, σ'(1) = 0 and σ'_J(1) = 1, each within
    /// [`NORMALISATION_TOLERANCE`]; the error names the law and the quantity that fails.
    pub fn new(elasticity: E, permeability: K) -> Result<Self, PoroError> {
        let pe = elasticity.relaxed_porosity();
        let pk = permeability.relaxed_porosity();
        if !((pe - pk).abs() <= 1e-14 * pe.abs().max(pk.abs())) {
            return Err(PoroError::MismatchedPorosity {
                elasticity: pe,
                permeability: pk,
            });
        }
        let k0 = permeability.response(pk)?.value;
        normalised(permeability.name(), "k(φ0)", k0, 1.0)?;
        let relaxed = elasticity.response_j(1.0)?;
        normalised(elasticity.name(), "σ'(J = 1)", relaxed.value, 0.0)?;
        normalised(elasticity.name(), "σ'_J(J = 1)", relaxed.first, 1.0)?;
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

    /// D(φ) alone, for the right-hand side of the flow equation, which needs no derivative:
    /// the value of [`diffusivity_with_derivative`](Self::diffusivity_with_derivative), bit
    /// for bit, and `None` on exactly the states it refuses. The domain checks are plain
    /// comparisons (no error value is built), so that the evaluation inlines into the loop
    /// over the cells.
    #[inline]
    pub fn diffusivity_value(&self, phi: f64) -> Option<f64> {
        if !(phi > 0.0 && phi < 1.0) {
            return None;
        }
        // Elasticity::response's chain rule, σ'_φ = σ'_J J_φ.
        let solid0 = 1.0 - self.relaxed_porosity();
        let j = solid0 / (1.0 - phi);
        let j_phi = j * j / solid0;
        let s_phi = self.elasticity.evaluate_j(j).first * j_phi;
        let k = self.permeability.evaluate(phi).value;
        accepted((1.0 - phi) * k * s_phi)
    }

    /// D_L(J) alone, as [`diffusivity_value`](Self::diffusivity_value) is D(φ): the value of
    /// [`lagrangian_diffusivity`](Self::lagrangian_diffusivity), bit for bit, `None` where it
    /// refuses.
    #[inline]
    pub fn lagrangian_diffusivity_value(&self, j: f64) -> Option<f64> {
        let phi0 = self.relaxed_porosity();
        if !(j > 1.0 - phi0 && j.is_finite()) {
            return None;
        }
        let phi = porosity_of_volume_ratio(phi0, j);
        if !(phi > 0.0 && phi < 1.0) {
            return None;
        }
        let s = self.elasticity.evaluate_j(j);
        let k = self.permeability.evaluate(phi);
        accepted(k.value * s.first / j)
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

/// `value` if it is a positive, finite diffusivity.
#[inline]
fn accepted(value: f64) -> Option<f64> {
    (value > 0.0 && value.is_finite()).then_some(value)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::constitutive::{Derivatives1, Derivatives2, Hencky, KozenyCarman};
    use crate::ElasticityKind;

    /// A permeability law k = scale · (φ/φ0): normalised only for scale = 1.
    #[derive(Debug)]
    struct Scaled {
        phi0: f64,
        scale: f64,
    }

    impl Permeability for Scaled {
        fn name(&self) -> &str {
            "scaled"
        }
        fn relaxed_porosity(&self) -> f64 {
            self.phi0
        }
        fn evaluate(&self, phi: f64) -> Derivatives1 {
            Derivatives1 {
                value: self.scale * phi / self.phi0,
                first: self.scale / self.phi0,
            }
        }
    }

    /// An elasticity law σ' = offset + slope (J − 1).
    #[derive(Debug)]
    struct Affine {
        phi0: f64,
        offset: f64,
        slope: f64,
    }

    impl Elasticity for Affine {
        fn name(&self) -> &str {
            "affine"
        }
        fn relaxed_porosity(&self) -> f64 {
            self.phi0
        }
        fn evaluate_j(&self, j: f64) -> Derivatives2 {
            Derivatives2 {
                value: self.offset + self.slope * (j - 1.0),
                first: self.slope,
                second: 0.0,
            }
        }
    }

    fn affine(offset: f64, slope: f64) -> Affine {
        Affine {
            phi0: 0.5,
            offset,
            slope,
        }
    }

    fn scaled(scale: f64) -> Scaled {
        Scaled { phi0: 0.5, scale }
    }

    #[test]
    fn every_broken_normalisation_is_named() {
        let cases = [
            (affine(0.0, 1.0), scaled(1.1), "scaled", "k(φ0)", 1.1),
            (affine(0.1, 1.0), scaled(1.0), "affine", "σ'(J = 1)", 0.1),
            (affine(0.0, 2.0), scaled(1.0), "affine", "σ'_J(J = 1)", 2.0),
        ];
        for (e, k, law_name, what, found) in cases {
            match Constitutive::new(e, k) {
                Err(PoroError::NotNormalised {
                    law,
                    quantity,
                    value,
                    ..
                }) => {
                    assert_eq!((law.as_str(), quantity), (law_name, what));
                    approx::assert_relative_eq!(value, found, max_relative = 1e-15);
                }
                other => panic!("{what}: {other:?}"),
            }
        }
        let message = Constitutive::new(affine(0.0, 1.0), scaled(f64::NAN))
            .unwrap_err()
            .to_string();
        assert!(message.contains("k(φ0) = NaN"), "{message}");
        // Within round-off: accepted.
        assert!(Constitutive::new(affine(1e-14, 1.0 + 1e-14), scaled(1.0 - 1e-14)).is_ok());
    }

    #[test]
    fn every_built_in_pair_is_normalised_at_extreme_porosities() {
        for phi0 in [1e-3, 0.1, 0.5, 0.9, 0.999] {
            for e in ElasticityKind::ALL {
                for k in crate::PermeabilityKind::ALL {
                    let pair = StandardConstitutive::from_names(e.name(), k.name(), phi0);
                    assert!(pair.is_ok(), "{e} × {k} at φ0 = {phi0}: {pair:?}");
                }
            }
            assert!(Constitutive::new(
                Hencky::new(phi0).unwrap(),
                KozenyCarman::new(phi0).unwrap()
            )
            .is_ok());
        }
    }

    #[test]
    fn law_names_are_read_in_any_case() {
        let pair = StandardConstitutive::from_names("Hencky", "KOZENY-CARMAN", 0.75).unwrap();
        assert_eq!(pair.elasticity().kind(), ElasticityKind::Hencky);
        assert_eq!(pair.elasticity().name(), "hencky");
        let message = "rubber".parse::<ElasticityKind>().unwrap_err().to_string();
        assert_eq!(
            message,
            "unknown elasticity law `rubber`; allowed: linear, hencky, neo-hookean, \
             log-neo-hookean, holmes-mow"
        );
    }
}
