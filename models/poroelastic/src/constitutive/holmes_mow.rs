//! The Holmes–Mow laws of cartilage (Holmes & Mow 1990, *J. Biomech.* 23:1145–1156): an
//! exponential strain-dependent permeability and an exponential strain-stiffening solid, in
//! the model's variables (J = (1 − φ0)/(1 − φ), φ_s0 = 1 − φ0, stress scaled by M, permeability
//! by k0).
//!
//! **Permeability** (`holmes-mow:kappa=κ,m=M`, Holmes & Mow 1990, eq. for k(J)):
//!
//! ```text
//! k/k0 = [(J − φ_s0)/(1 − φ_s0)]^κ e^{M(J² − 1)/2} = r^κ e^{M(J² − 1)/2},
//! r = (J − φ_s0)/(1 − φ_s0) = (1 − φ0)φ/(φ0(1 − φ)),
//! dk/dφ = k [κ/(φ(1 − φ)) + M J³/(1 − φ0)]      (J_φ = J²/(1 − φ0), r_φ/r = 1/(φ(1 − φ))).
//! ```
//!
//! k(φ0) = 1 (r = J = 1); κ = M = 0 is the constant law.
//!
//! **Solid** (`holmes-mow:beta=β`): the Holmes–Mow strain energy as FEBio implements it (FEBio
//! User's Manual, material "Holmes-Mow"; after Holmes & Mow 1990),
//!
//! ```text
//! W = (c/2)(e^Q − 1),  Q = β/(Λ + 2G) [(2G − Λ)(I1 − 3) + Λ(I2 − 3) − (Λ + 2G) ln J²],
//! c = (Λ + 2G)/(2β),
//! ```
//!
//! in confined (uniaxial) deformation F = diag(J, 1, 1): I1 = J² + 2, I2 = 2J² + 1, so
//! Q = β(J² − 1 − 2 ln J), independent of the Lamé ratio Λ/G: only the aggregate modulus
//! H_A = Λ + 2G = M and β remain. The Cauchy stress along the load is σ' = (1/J) J ∂W/∂J =
//! dW/dJ, scaled by M:
//!
//! ```text
//! σ'(J)  = g e^Q,                                  g = (J − 1/J)/2,
//! σ'_J   = (g' + 4β g²) e^Q,                        g' = (1 + 1/J²)/2,  Q' = 4β g,
//! σ'_JJ  = (g'' + 12β g g' + 16β² g³) e^Q,          g'' = −1/J³,        Q'' = 4β g'.
//! ```
//!
//! Small strain, J = 1 + ε: σ' = ε + O(ε²), the linear law with modulus M (σ'(1) = 0,
//! σ'_J(1) = 1, the model's normalisation). β = 0 is the Neo-Hookean law with Λ = 0; β > 0
//! stiffens exponentially in tension and compression. σ'_J > 0 for every J, so the
//! diffusivity is positive wherever k is.
//!
//! **Representable range.** Both exponential factors grow like e^{cJ²}; each law evaluates
//! J only up to the J_max at which its exponent reaches [`EXPONENT_CAP`] = 100 (e^100 ≈ 2.7e43,
//! so the diffusivity, a product of such factors and powers of J, stays far below the overflow
//! of double precision, ≈ e^709): J_max = √(1 + 2·100/M) for the permeability, the root of
//! β(J² − 1 − 2 ln J) = 100 above 1 for the solid (∞ for M = 0, β = 0). Beyond, the checked
//! methods return `PoroError::BeyondExponentialRange`. For the defaults J_max ≈ 7.1
//! (permeability) and ≈ 14.4 (solid): strains of several hundred percent in tension.
//!
//! The defaults κ = 1, M = 4, β = 0.5 are illustrative (of the order of cartilage fits);
//! set the values of the tissue at hand.

use super::{check_phi0, BuiltinLaw, Derivatives1, Derivatives2, Elasticity, ElasticityKind};
use super::{LawParameter, ParameterRange, Permeability, PermeabilityKind, MAX_LAW_PARAMETERS};
use crate::error::PoroError;

/// The largest exponent of an exponential factor that a law evaluates (module documentation).
pub const EXPONENT_CAP: f64 = 100.0;

/// Default κ of the Holmes–Mow permeability.
pub const DEFAULT_HOLMES_MOW_KAPPA: f64 = 1.0;
/// Default M of the Holmes–Mow permeability.
pub const DEFAULT_HOLMES_MOW_M: f64 = 4.0;
/// Default β of the Holmes–Mow solid.
pub const DEFAULT_HOLMES_MOW_BETA: f64 = 0.5;

/// The Holmes–Mow exponential permeability (module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HolmesMowPermeability {
    phi0: f64,
    kappa: f64,
    m: f64,
    max_j: f64,
}

impl HolmesMowPermeability {
    /// The law with the default κ = 1, M = 4.
    pub fn new(phi0: f64) -> Result<Self, PoroError> {
        Self::with_exponents(phi0, DEFAULT_HOLMES_MOW_KAPPA, DEFAULT_HOLMES_MOW_M)
    }

    /// The law with κ ∈ [0, 10] and M ∈ [0, 50].
    pub fn with_exponents(phi0: f64, kappa: f64, m: f64) -> Result<Self, PoroError> {
        let phi0 = check_phi0(phi0)?;
        let [kappa_range, m_range] = [0, 1].map(|i| Self::PARAMETERS[i].range);
        if !kappa_range.contains(kappa) {
            return Err(PoroError::invalid(
                "κ (Holmes–Mow exponent of the void ratio)",
                kappa,
                kappa_range.to_string(),
            ));
        }
        if !m_range.contains(m) {
            return Err(PoroError::invalid(
                "M (Holmes–Mow exponential coefficient)",
                m,
                m_range.to_string(),
            ));
        }
        let max_j = if m > 0.0 {
            (1.0 + 2.0 * EXPONENT_CAP / m).sqrt()
        } else {
            f64::INFINITY
        };
        Ok(Self {
            phi0,
            kappa,
            m,
            max_j,
        })
    }

    /// κ.
    pub fn kappa(&self) -> f64 {
        self.kappa
    }

    /// M.
    pub fn m(&self) -> f64 {
        self.m
    }
}

impl BuiltinLaw for HolmesMowPermeability {
    const PARAMETERS: &'static [LawParameter] = &[
        LawParameter {
            key: "kappa",
            meaning: "exponent κ of (J − φs0)/(1 − φs0)",
            default: DEFAULT_HOLMES_MOW_KAPPA,
            range: ParameterRange::closed(0.0, 10.0),
        },
        LawParameter {
            key: "m",
            meaning: "coefficient M of the exponential e^{M(J² − 1)/2}",
            default: DEFAULT_HOLMES_MOW_M,
            range: ParameterRange::closed(0.0, 50.0),
        },
    ];
    fn with_parameters(phi0: f64, values: &[f64]) -> Result<Self, PoroError> {
        Self::with_exponents(phi0, values[0], values[1])
    }
    fn parameter_values(&self) -> [f64; MAX_LAW_PARAMETERS] {
        [self.kappa, self.m]
    }
}

impl Permeability for HolmesMowPermeability {
    fn name(&self) -> &str {
        PermeabilityKind::HolmesMow.name()
    }
    fn relaxed_porosity(&self) -> f64 {
        self.phi0
    }
    fn max_volume_ratio(&self) -> f64 {
        self.max_j
    }
    fn evaluate(&self, phi: f64) -> Derivatives1 {
        let solid0 = 1.0 - self.phi0;
        let solid = 1.0 - phi;
        let j = solid0 / solid;
        let r = solid0 * phi / (self.phi0 * solid);
        let value = r.powf(self.kappa) * (0.5 * self.m * (j * j - 1.0)).exp();
        Derivatives1 {
            value,
            first: value * (self.kappa / (phi * solid) + self.m * j * j * j / solid0),
        }
    }
}

/// The Holmes–Mow exponential strain-stiffening solid in confined compression (module
/// documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HolmesMowSolid {
    phi0: f64,
    beta: f64,
    max_j: f64,
}

/// Q(J) = β(J² − 1 − 2 ln J).
fn exponent(beta: f64, j: f64) -> f64 {
    beta * (j * j - 1.0 - 2.0 * j.ln())
}

impl HolmesMowSolid {
    /// The law with the default β = 0.5.
    pub fn new(phi0: f64) -> Result<Self, PoroError> {
        Self::with_beta(phi0, DEFAULT_HOLMES_MOW_BETA)
    }

    /// The law with β ∈ [0, 10].
    pub fn with_beta(phi0: f64, beta: f64) -> Result<Self, PoroError> {
        let phi0 = check_phi0(phi0)?;
        let range = Self::PARAMETERS[0].range;
        if !range.contains(beta) {
            return Err(PoroError::invalid(
                "β (Holmes–Mow stiffening exponent)",
                beta,
                range.to_string(),
            ));
        }
        Ok(Self {
            phi0,
            beta,
            max_j: Self::largest_volume_ratio(beta),
        })
    }

    /// The J > 1 at which Q(J) = [`EXPONENT_CAP`], by bisection (Q increases for J > 1);
    /// ∞ for β = 0.
    fn largest_volume_ratio(beta: f64) -> f64 {
        if beta == 0.0 {
            return f64::INFINITY;
        }
        let (mut lo, mut hi) = (1.0f64, 2.0f64);
        while exponent(beta, hi) < EXPONENT_CAP {
            lo = hi;
            hi *= 2.0;
        }
        while hi - lo > 4.0 * f64::EPSILON * hi {
            let mid = 0.5 * (lo + hi);
            if exponent(beta, mid) < EXPONENT_CAP {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    }

    /// β.
    pub fn beta(&self) -> f64 {
        self.beta
    }
}

impl BuiltinLaw for HolmesMowSolid {
    const PARAMETERS: &'static [LawParameter] = &[LawParameter {
        key: "beta",
        meaning: "stiffening exponent β of e^{β(J² − 1 − 2 ln J)}",
        default: DEFAULT_HOLMES_MOW_BETA,
        range: ParameterRange::closed(0.0, 10.0),
    }];
    fn with_parameters(phi0: f64, values: &[f64]) -> Result<Self, PoroError> {
        Self::with_beta(phi0, values[0])
    }
    fn parameter_values(&self) -> [f64; MAX_LAW_PARAMETERS] {
        [self.beta, 0.0]
    }
}

impl Elasticity for HolmesMowSolid {
    fn name(&self) -> &str {
        ElasticityKind::HolmesMow.name()
    }
    fn relaxed_porosity(&self) -> f64 {
        self.phi0
    }
    fn max_volume_ratio(&self) -> f64 {
        self.max_j
    }
    fn evaluate_j(&self, j: f64) -> Derivatives2 {
        let inv = 1.0 / j;
        let b = self.beta;
        let g = 0.5 * (j - inv);
        let g1 = 0.5 * (1.0 + inv * inv);
        let g2 = -inv * inv * inv;
        let e = exponent(b, j).exp();
        Derivatives2 {
            value: g * e,
            first: (g1 + 4.0 * b * g * g) * e,
            second: (g2 + 12.0 * b * g * g1 + 16.0 * b * b * g * g * g) * e,
        }
    }
}
