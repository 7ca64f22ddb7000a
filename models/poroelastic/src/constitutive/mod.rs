//! Constitutive laws as plug-ins: elasticity σ'(φ) and permeability k(φ).
//!
//! Everything is dimensionless (paper §2.9): the effective stress σ' is scaled by the
//! oedometric modulus M (tension positive), the permeability by k0 = k(φ0). In uniaxial
//! deformation of incompressible constituents the local volume ratio is (paper eq. 2.3)
//!
//! ```text
//! J = (1 − φ0)/(1 − φ),   dJ/dφ = J²/(1 − φ0),   d²J/dφ² = 2J³/(1 − φ0)²,
//! ```
//!
//! so a law written in J carries over to φ by the chain rule
//! dσ'/dφ = σ'_J J_φ and d²σ'/dφ² = σ'_JJ J_φ² + σ'_J J_φφ. An elasticity law is implemented
//! in terms of J ([`Elasticity::evaluate_j`]); the φ forms needed by the Eulerian flux
//! D(φ)∂φ/∂x and the J form needed by the Lagrangian flux are provided methods. A permeability
//! law is implemented in terms of φ ([`Permeability::evaluate`]).
//!
//! Both kinds of law are normalised so that k(φ0) = 1 and dσ'/dφ(φ0) = 1/(1 − φ0) (i.e.
//! σ'_J(1) = 1), which makes the poroelastic diffusivity D(φ0) = 1 (eq. 2.15 made
//! dimensionless by D_{f,0} = k0 M/μ, §2.9). The domain of every law is φ ∈ (0, 1), i.e.
//! J ∈ (1 − φ0, ∞), cut at a largest volume ratio for the exponential laws (`holmes_mow.rs`,
//! where the exponential factor reaches e^100); the checked (provided) methods return
//! [`PoroError`] outside it.
//!
//! The built-in laws carry their parameters ([`BuiltinLaw`]) and are chosen at run time by
//! their written form `name:key=value,…` ([`LawSpec`], `law_spec.rs`).
//!
//! A user's own law plugs in by implementing the trait (see
//! `examples/custom_permeability.rs`); the model code is generic over
//! [`Constitutive<E, K>`](Constitutive).

mod builtin;
mod diffusivity;
mod elasticity;
mod elasticity_law;
mod holmes_mow;
mod law_spec;
mod permeability;
mod permeability_law;

pub use diffusivity::{Constitutive, Diffusivity, StandardConstitutive, NORMALISATION_TOLERANCE};
pub use elasticity::{
    CompressibleNeoHookean, Hencky, LinearElastic, LogNeoHookean, Logarithmic, NeoHookean,
    Standard, VolumetricTerm, DEFAULT_LAME_RATIO,
};
pub use elasticity_law::{ElasticityKind, ElasticityLaw};
pub use holmes_mow::{
    HolmesMowPermeability, HolmesMowSolid, DEFAULT_HOLMES_MOW_BETA, DEFAULT_HOLMES_MOW_KAPPA,
    DEFAULT_HOLMES_MOW_M, EXPONENT_CAP,
};
pub use law_spec::{
    describe_parameters, BuiltinLaw, LawKind, LawParameter, LawSpec, ParameterRange,
    MAX_LAW_PARAMETERS,
};
pub use permeability::{ConstantPermeability, KozenyCarman, PowerLaw, DEFAULT_POWER_EXPONENT};
pub use permeability_law::{PermeabilityKind, PermeabilityLaw};

/// An elasticity law with its parameters, before φ0 is known (`hencky`,
/// `neo-hookean:lambda_over_g=0.515`).
pub type ElasticitySpec = LawSpec<ElasticityKind>;

/// A permeability law with its parameters, before φ0 is known (`power-law:n=3`,
/// `holmes-mow:kappa=1,m=4`).
pub type PermeabilitySpec = LawSpec<PermeabilityKind>;

use crate::error::{check_open, PoroError};

/// A value and its first two derivatives with respect to one variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derivatives2 {
    /// The function value.
    pub value: f64,
    /// First derivative.
    pub first: f64,
    /// Second derivative.
    pub second: f64,
}

/// A value and its first derivative with respect to one variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Derivatives1 {
    /// The function value.
    pub value: f64,
    /// First derivative.
    pub first: f64,
}

/// Local volume ratio J = (1 − φ0)/(1 − φ) (paper eq. 2.3).
pub fn volume_ratio(phi0: f64, phi: f64) -> f64 {
    (1.0 - phi0) / (1.0 - phi)
}

/// Porosity of a volume ratio, φ = 1 − (1 − φ0)/J (inverse of [`volume_ratio`]).
pub fn porosity_of_volume_ratio(phi0: f64, j: f64) -> f64 {
    1.0 - (1.0 - phi0) / j
}

/// Validates a relaxed porosity φ0 ∈ (0, 1) for a law's constructor.
pub(crate) fn check_phi0(phi0: f64) -> Result<f64, PoroError> {
    check_open("φ0 (relaxed porosity)", phi0, 0.0, 1.0)
}

/// Refuses a porosity outside (0, 1) (NaN included) on behalf of the law `law`.
pub fn check_porosity(law: &str, phi: f64) -> Result<f64, PoroError> {
    if phi > 0.0 && phi < 1.0 {
        Ok(phi)
    } else {
        Err(PoroError::PorosityOutOfDomain {
            law: law.to_owned(),
            phi,
        })
    }
}

/// Refuses a volume ratio beyond `max`, the largest an exponential law evaluates
/// ([`PoroError::BeyondExponentialRange`]); `max = ∞` accepts every J.
pub fn check_exponential_range(law: &str, phi0: f64, j: f64, max: f64) -> Result<f64, PoroError> {
    if j <= max {
        Ok(j)
    } else {
        Err(PoroError::BeyondExponentialRange {
            law: law.to_owned(),
            j,
            max,
            phi_max: porosity_of_volume_ratio(phi0, max),
        })
    }
}

/// Refuses a volume ratio outside (1 − φ0, ∞) (NaN and ∞ included) on behalf of `law`.
pub fn check_volume_ratio(law: &str, phi0: f64, j: f64) -> Result<f64, PoroError> {
    let min = 1.0 - phi0;
    if j > min && j.is_finite() {
        Ok(j)
    } else {
        Err(PoroError::VolumeRatioOutOfDomain {
            law: law.to_owned(),
            j,
            min,
        })
    }
}

/// An elasticity law σ'(J) for confined (uniaxial) compression, scaled by M.
///
/// Implement [`name`](Elasticity::name), [`relaxed_porosity`](Elasticity::relaxed_porosity)
/// and [`evaluate_j`](Elasticity::evaluate_j); the checked J and φ forms are provided.
/// The law must satisfy σ'(1) = 0 and σ'_J(1) = 1 (stress scaled by the oedometric modulus).
pub trait Elasticity {
    /// Name used in messages, e.g. `"hencky"`.
    fn name(&self) -> &str;

    /// The relaxed porosity φ0 at which σ' = 0.
    fn relaxed_porosity(&self) -> f64;

    /// σ'(J), dσ'/dJ and d²σ'/dJ². Called only with J ∈ (1 − φ0, J_max] by the provided
    /// methods ([`max_volume_ratio`](Elasticity::max_volume_ratio)); implementors may assume
    /// that range.
    fn evaluate_j(&self, j: f64) -> Derivatives2;

    /// The largest volume ratio J_max the law evaluates: ∞ (the default) for a law whose
    /// values are finite for every J; an exponential law's factor would approach the overflow
    /// of double precision beyond it.
    fn max_volume_ratio(&self) -> f64 {
        f64::INFINITY
    }

    /// σ'(J) and its first two J-derivatives, checking J ∈ (1 − φ0, J_max].
    fn response_j(&self, j: f64) -> Result<Derivatives2, PoroError> {
        let phi0 = self.relaxed_porosity();
        let j = check_volume_ratio(self.name(), phi0, j)?;
        let j = check_exponential_range(self.name(), phi0, j, self.max_volume_ratio())?;
        Ok(self.evaluate_j(j))
    }

    /// σ'(φ), dσ'/dφ and d²σ'/dφ², checking φ ∈ (0, 1) (and J ≤ J_max).
    fn response(&self, phi: f64) -> Result<Derivatives2, PoroError> {
        let phi = check_porosity(self.name(), phi)?;
        let phi0 = self.relaxed_porosity();
        let solid0 = 1.0 - phi0;
        let j = solid0 / (1.0 - phi);
        let j = check_exponential_range(self.name(), phi0, j, self.max_volume_ratio())?;
        let j_phi = j * j / solid0;
        let j_phiphi = 2.0 * j * j * j / (solid0 * solid0);
        let s = self.evaluate_j(j);
        Ok(Derivatives2 {
            value: s.value,
            first: s.first * j_phi,
            second: s.second * j_phi * j_phi + s.first * j_phiphi,
        })
    }

    /// σ'(φ).
    fn stress(&self, phi: f64) -> Result<f64, PoroError> {
        Ok(self.response(phi)?.value)
    }

    /// dσ'/dφ.
    fn stress_derivative(&self, phi: f64) -> Result<f64, PoroError> {
        Ok(self.response(phi)?.first)
    }

    /// d²σ'/dφ².
    fn stress_second_derivative(&self, phi: f64) -> Result<f64, PoroError> {
        Ok(self.response(phi)?.second)
    }
}

/// A permeability law k(φ)/k0 with k(φ0) = 1.
///
/// Implement [`name`](Permeability::name),
/// [`relaxed_porosity`](Permeability::relaxed_porosity) and
/// [`evaluate`](Permeability::evaluate); the checked forms are provided.
pub trait Permeability {
    /// Name used in messages, e.g. `"kozeny-carman"`.
    fn name(&self) -> &str;

    /// The relaxed porosity φ0 at which k = 1.
    fn relaxed_porosity(&self) -> f64;

    /// k(φ) and dk/dφ. Called only with φ ∈ (0, 1) and J(φ) ≤ J_max by the provided methods
    /// ([`max_volume_ratio`](Permeability::max_volume_ratio)).
    fn evaluate(&self, phi: f64) -> Derivatives1;

    /// The largest volume ratio J_max the law evaluates (as
    /// [`Elasticity::max_volume_ratio`]; ∞ by default).
    fn max_volume_ratio(&self) -> f64 {
        f64::INFINITY
    }

    /// k(φ) and dk/dφ, checking φ ∈ (0, 1) (and J ≤ J_max).
    fn response(&self, phi: f64) -> Result<Derivatives1, PoroError> {
        let phi = check_porosity(self.name(), phi)?;
        let max = self.max_volume_ratio();
        if max < f64::INFINITY {
            let phi0 = self.relaxed_porosity();
            check_exponential_range(self.name(), phi0, volume_ratio(phi0, phi), max)?;
        }
        Ok(self.evaluate(phi))
    }

    /// k(φ).
    fn permeability(&self, phi: f64) -> Result<f64, PoroError> {
        Ok(self.response(phi)?.value)
    }

    /// dk/dφ.
    fn permeability_derivative(&self, phi: f64) -> Result<f64, PoroError> {
        Ok(self.response(phi)?.first)
    }
}
