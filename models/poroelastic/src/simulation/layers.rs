//! Layered materials: piecewise-constant properties in the reference (Lagrangian) coordinate
//! X (`docs/theory.md`, "Layered materials").
//!
//! Layer `i` occupies `X_{i−1} ≤ X < X_i` (`X_0 = 0`, `X_N = 1`, thicknesses `h_i` summing to
//! 1 within [`THICKNESS_TOLERANCE`]) and has its own relaxed porosity `φ0_i`, laws `σ'_i(J)`,
//! `k_i(φ)` (normalised as every law is) and factors `m_i`, `κ_i` of the reference modulus and
//! permeability, which keep defining the time scale. In the reference units the layer's
//! effective stress is `m_i σ'_i(J)` and its permeability `κ_i k_i(φ)`, so the Lagrangian flux
//! is
//!
//! ```text
//!     −D_L J_X = −K(J) ∂ψ(J)/∂X,   ψ = m_i σ'_i(J),   K = κ_i k_i(φ(J))/J,
//!     D_L = K ψ_J = m_i κ_i k_i σ'_{i,J}/J,            φ(J) = 1 − (1 − φ0_i)/J.
//! ```
//!
//! At an interface `σ' = ψ` and the flux are continuous while `J` and `φ` jump: the finite
//! volumes put a face on it and take the two-point flux of `ψ` with the harmonic mean of `K`
//! (`mol_space::FiniteVolume::with_interfaces`); only the ends between layers whose
//! materials differ are such faces, so identical layers are the homogeneous material.
//!
//! **Drained ends** take the end layer's laws (`docs/theory.md` §3.4): under stress control
//! the Dirichlet value `m_end σ'_end(J) = −S`; under displacement control the flux ends of
//! `super::drainage`, where `both` (q = ȧ/2) needs a stack symmetric under X → 1 − X
//! ([`Layered::mirror_symmetric`]; an asymmetric one splits its outflow by p = 0 at both ends,
//! an unknown that is not solved for, and is refused).
//!
//! **Statics.** At equilibrium `σ'` equals the uniform total stress, so under a load `S`
//! each layer has its own uniform `J_i` with `m_i σ'_i(J_i) = −S` (each law inverted on its
//! branch, `crate::protocol::statics`), and the settlement is
//! `a = 1 − Σ_i h_i J_i(−S)`. A prescribed settlement `a` fixes the common stress by
//! `Σ_i h_i J_i(S) = 1 − a` (monotone in `S`, solved by bisection); `a = 0` is `J = 1`.
//! The fluid volume is `∫ φ dx = ∫ (J − (1 − φ0(X))) dX = φ̄0 − a`, `φ̄0 = Σ h_i φ0_i`.

use crate::constitutive::{
    porosity_of_volume_ratio, Constitutive, Derivatives1, Derivatives2, Diffusivity, Elasticity,
    Permeability,
};
use crate::protocol::StaticBranch;
use crate::PoroError;
use mol_space::Side;

/// Accepted relative deviation of the sum of the thicknesses from 1.
pub const THICKNESS_TOLERANCE: f64 = 1e-9;

/// An elasticity law in the reference units of a layer: `m σ'(J)`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScaledElasticity<E> {
    /// The law.
    pub law: E,
    /// The modulus factor `m > 0`.
    pub modulus: f64,
}

impl<E: Elasticity> Elasticity for ScaledElasticity<E> {
    fn name(&self) -> &str {
        self.law.name()
    }

    fn relaxed_porosity(&self) -> f64 {
        self.law.relaxed_porosity()
    }

    fn evaluate_j(&self, j: f64) -> Derivatives2 {
        let s = self.law.evaluate_j(j);
        Derivatives2 {
            value: self.modulus * s.value,
            first: self.modulus * s.first,
            second: self.modulus * s.second,
        }
    }

    fn max_volume_ratio(&self) -> f64 {
        self.law.max_volume_ratio()
    }
}

/// One layer: its thickness (a fraction of the layer's), laws and factors.
#[derive(Debug, Clone, PartialEq)]
pub struct Layer<E, K> {
    /// Thickness `h_i` as a fraction of the whole, in (0, 1].
    pub thickness: f64,
    /// The laws with the layer's relaxed porosity.
    pub constitutive: Constitutive<E, K>,
    /// Modulus factor `m_i` (the layer's oedometric modulus over the reference).
    pub modulus: f64,
    /// Permeability factor `κ_i` (the layer's k(φ0_i) over the reference).
    pub permeability: f64,
}

impl<E: PartialEq, K: PartialEq> Layer<E, K> {
    /// Whether the two layers are of the same material (thickness aside).
    fn same_material(&self, other: &Self) -> bool {
        self.constitutive == other.constitutive
            && self.modulus == other.modulus
            && self.permeability == other.permeability
    }
}

/// The layers of a material, from the piston (X = 0) to the base (X = 1); see the module
/// documentation.
#[derive(Debug, Clone)]
pub struct Layered<E, K> {
    layers: Vec<Layer<E, K>>,
    /// `X_i`, the end of each layer (the last is 1).
    ends: Vec<f64>,
    /// The ends between layers of different materials.
    interfaces: Vec<f64>,
    /// Each layer's scaled elasticity and its static branch.
    elasticities: Vec<(ScaledElasticity<E>, StaticBranch)>,
    /// Whether the material is invariant under X → 1 − X ([`Layered::mirror_symmetric`]).
    mirror_symmetric: bool,
}

fn positive(name: &'static str, value: f64) -> Result<f64, PoroError> {
    if value > 0.0 && value.is_finite() {
        Ok(value)
    } else {
        Err(PoroError::InvalidSetting {
            name,
            value,
            allowed: "(0, inf)",
        })
    }
}

impl<E, K> Layered<E, K>
where
    E: Elasticity + Clone + PartialEq,
    K: Permeability + PartialEq,
{
    /// The layers, checked: at least one, positive thicknesses summing to 1 (within
    /// [`THICKNESS_TOLERANCE`]; [`PoroError::LayerThicknesses`]), positive factors.
    pub fn new(layers: Vec<Layer<E, K>>) -> Result<Self, PoroError> {
        if layers.is_empty() {
            return Err(PoroError::LayerThicknesses {
                thicknesses: Vec::new(),
                sum: 0.0,
            });
        }
        for layer in &layers {
            positive("layer.thickness", layer.thickness)?;
            positive("layer.modulus", layer.modulus)?;
            positive("layer.permeability", layer.permeability)?;
        }
        let thicknesses: Vec<f64> = layers.iter().map(|l| l.thickness).collect();
        let sum: f64 = thicknesses.iter().sum();
        if !((sum - 1.0).abs() <= THICKNESS_TOLERANCE) {
            return Err(PoroError::LayerThicknesses { thicknesses, sum });
        }
        let mut ends: Vec<f64> = thicknesses
            .iter()
            .scan(0.0, |x, h| {
                *x += h;
                Some(*x)
            })
            .collect();
        if let Some(last) = ends.last_mut() {
            *last = 1.0;
        }
        let interfaces: Vec<f64> = (0..layers.len() - 1)
            .filter(|&i| !layers[i].same_material(&layers[i + 1]))
            .map(|i| ends[i])
            .collect();
        let elasticities = layers
            .iter()
            .map(|l| {
                let scaled = ScaledElasticity {
                    law: l.constitutive.elasticity().clone(),
                    modulus: l.modulus,
                };
                let branch = StaticBranch::of(&scaled);
                (scaled, branch)
            })
            .collect();
        let mirror_symmetric = mirrored(&layers, &interfaces, &ends);
        Ok(Self {
            layers,
            ends,
            interfaces,
            elasticities,
            mirror_symmetric,
        })
    }
}

/// Whether `layers`, with these `interfaces` between different materials and layer `ends`,
/// are invariant under X → 1 − X: the interfaces at mirrored positions (within
/// [`THICKNESS_TOLERANCE`]) and the material at the middle of each stretch between them that
/// at its mirror image.
fn mirrored<E: PartialEq, K: PartialEq>(
    layers: &[Layer<E, K>],
    interfaces: &[f64],
    ends: &[f64],
) -> bool {
    let n = interfaces.len();
    let index = |x: f64| {
        ends.iter()
            .position(|&end| x < end)
            .unwrap_or(layers.len() - 1)
    };
    let positions = (0..n)
        .all(|i| (interfaces[i] - (1.0 - interfaces[n - 1 - i])).abs() <= THICKNESS_TOLERANCE);
    let stretches: Vec<f64> = std::iter::once(0.0)
        .chain(interfaces.iter().copied())
        .chain(std::iter::once(1.0))
        .collect();
    positions
        && stretches.windows(2).all(|w| {
            let middle = 0.5 * (w[0] + w[1]);
            layers[index(middle)].same_material(&layers[index(1.0 - middle)])
        })
}

impl<E: Elasticity, K: Permeability> Layered<E, K> {
    /// The layers.
    pub fn layers(&self) -> &[Layer<E, K>] {
        &self.layers
    }

    /// The ends `X_i` between the layers (all of them, `N − 1`).
    pub fn boundaries(&self) -> &[f64] {
        &self.ends[..self.ends.len() - 1]
    }

    /// The ends between layers of different materials: the interfaces of the finite volumes.
    pub fn interfaces(&self) -> &[f64] {
        &self.interfaces
    }

    /// Whether the material is invariant under the reflection X → 1 − X (its interfaces at
    /// mirrored positions, the same material at X and 1 − X). Only then does a
    /// displacement-controlled layer drained at both ends split its outflow equally,
    /// q = ȧ/2 (`super::drainage`); otherwise the split is an unknown of the run, which is not
    /// built, and [`super::model::Model::layered`] refuses the `both` drainage.
    pub fn mirror_symmetric(&self) -> bool {
        self.mirror_symmetric
    }

    /// The index of the layer at `x` (the first whose end is beyond it; the last at X = 1).
    pub fn index(&self, x: f64) -> usize {
        self.ends
            .iter()
            .position(|&end| x < end)
            .unwrap_or(self.layers.len() - 1)
    }

    /// The layer at the end `side`.
    pub fn end_index(&self, side: Side) -> usize {
        match side {
            Side::Left => 0,
            Side::Right => self.layers.len() - 1,
        }
    }

    /// Layer `i`'s elasticity in the reference units, `m_i σ'_i`.
    pub fn elasticity(&self, i: usize) -> &ScaledElasticity<E> {
        &self.elasticities[i].0
    }

    /// The mean relaxed porosity `φ̄0 = Σ h_i φ0_i`.
    pub fn mean_porosity(&self) -> f64 {
        self.layers
            .iter()
            .map(|l| l.thickness * l.constitutive.relaxed_porosity())
            .sum()
    }

    /// `φ = 1 − (1 − φ0_i)/J` at `x`.
    pub fn porosity(&self, x: f64, j: f64) -> f64 {
        porosity_of_volume_ratio(self.layer(x).constitutive.relaxed_porosity(), j)
    }

    /// The effective stress `m_i σ'_i(φ)` at `x`.
    pub fn stress(&self, x: f64, phi: f64) -> Result<f64, PoroError> {
        let l = self.layer(x);
        Ok(l.modulus * l.constitutive.elasticity().stress(phi)?)
    }

    /// The permeability `κ_i k_i(φ)` at `x`.
    pub fn permeability(&self, x: f64, phi: f64) -> Result<f64, PoroError> {
        let l = self.layer(x);
        Ok(l.permeability * l.constitutive.permeability().permeability(phi)?)
    }

    /// `D_L(J)` and `D_L'(J)` at `x`.
    pub fn lagrangian_diffusivity(&self, x: f64, j: f64) -> Result<Diffusivity, PoroError> {
        let l = self.layer(x);
        let factor = l.modulus * l.permeability;
        let d = l.constitutive.lagrangian_diffusivity(j)?;
        Ok(Diffusivity {
            value: factor * d.value,
            first: factor * d.first,
        })
    }

    /// `D_L(J)` alone at `x` (`None` where it is refused).
    pub fn lagrangian_diffusivity_value(&self, x: f64, j: f64) -> Option<f64> {
        let l = self.layer(x);
        let d = l.constitutive.lagrangian_diffusivity_value(j)?;
        Some(l.modulus * l.permeability * d)
    }

    /// The potential `ψ = m_i σ'_i(J)` and the mobility `K = κ_i k_i(φ(J))/J` at `x`, each
    /// with its J-derivative (`k_J = k_φ (1 − φ0)/J²`).
    pub fn potential(&self, x: f64, j: f64) -> Result<(Derivatives1, Derivatives1), PoroError> {
        let i = self.index(x);
        let l = &self.layers[i];
        let s = self.elasticities[i].0.response_j(j)?;
        let phi0 = l.constitutive.relaxed_porosity();
        let k = l
            .constitutive
            .permeability()
            .response(porosity_of_volume_ratio(phi0, j))?;
        let k_j = k.first * (1.0 - phi0) / (j * j);
        let mobility = Derivatives1 {
            value: l.permeability * k.value / j,
            first: l.permeability * (k_j / j - k.value / (j * j)),
        };
        Ok((
            Derivatives1 {
                value: s.value,
                first: s.first,
            },
            mobility,
        ))
    }

    /// Layer `i`'s uniform volume ratio under the load `s` (`m_i σ'_i(J) = −s`).
    pub fn volume_ratio(&self, i: usize, s: f64) -> f64 {
        let (law, branch) = &self.elasticities[i];
        branch.volume_ratio(law, s)
    }

    /// The static settlement under the load `s`, `1 − Σ h_i J_i(s)`.
    pub fn settlement(&self, s: f64) -> f64 {
        1.0 - self.solid_length(s)
    }

    fn solid_length(&self, s: f64) -> f64 {
        (0..self.layers.len())
            .map(|i| self.layers[i].thickness * self.volume_ratio(i, s))
            .sum()
    }

    /// The uniform load in equilibrium with the settlement `a` (module documentation): 0 for
    /// `a = 0`, else the root of `Σ h_i J_i(S) = 1 − a`, the solid length decreasing with the
    /// load, on the loads every layer carries. The root is bracketed by doubling from a unit
    /// load (a compression for `a > 0`, a tension for `a < 0`) up to the nearest limit of the
    /// layers' loads, which is infinite for a law whose stress diverges as the pores close
    /// (Holmes–Mow), then bisected.
    pub fn load_of_settlement(&self, a: f64) -> f64 {
        if a == 0.0 {
            return 0.0;
        }
        let least = self
            .elasticities
            .iter()
            .map(|(_, b)| b.load_min)
            .fold(f64::MIN, f64::max);
        let most = self
            .elasticities
            .iter()
            .map(|(_, b)| b.load_max)
            .fold(f64::MAX, f64::min);
        let target = 1.0 - a;
        // `inside(s)`: the load s is still short of the root (on the side of zero).
        let inside = |s: f64| (self.solid_length(s) > target) == (a > 0.0);
        let limit = if a > 0.0 { most } else { least };
        let (mut near, mut far) = (0.0, a.signum());
        while far.abs() < limit.abs() && inside(far) {
            near = far;
            far *= 2.0;
        }
        if far.abs() >= limit.abs() {
            far = limit;
        }
        for _ in 0..200 {
            let mid = 0.5 * (near + far);
            if mid == near || mid == far {
                break;
            }
            if inside(mid) {
                near = mid;
            } else {
                far = mid;
            }
        }
        0.5 * (near + far)
    }

    fn layer(&self, x: f64) -> &Layer<E, K> {
        &self.layers[self.index(x)]
    }

    /// The value and slope at `xi` of the piecewise-linear interpolant of the cell values
    /// `values` at the centres `nodes` within the layer of `xi` (extrapolated linearly from its
    /// two nearest cells near the layer's ends; constant in a layer of one cell), so that no
    /// interpolation mixes two materials.
    pub fn interpolate(&self, nodes: &[f64], values: &[f64], xi: f64) -> (f64, f64) {
        let i = self.index(xi);
        let start = if i == 0 { 0.0 } else { self.ends[i - 1] };
        let lo = nodes.partition_point(|&c| c < start);
        let hi = nodes.partition_point(|&c| c < self.ends[i]).max(lo + 1);
        if hi - lo == 1 {
            return (values[lo], 0.0);
        }
        let k = nodes
            .partition_point(|&c| c < xi)
            .saturating_sub(1)
            .clamp(lo, hi - 2);
        let slope = (values[k + 1] - values[k]) / (nodes[k + 1] - nodes[k]);
        (values[k] + slope * (xi - nodes[k]), slope)
    }
}
