//! The three formulations of the model as conservation laws of the spatial layer
//! (`mol_space::ConservationLaw`), on a fixed or moving interval.
//!
//! * **Eulerian** (E, the paper's; `docs/theory.md`): `u = φ` on `a(t) ≤ x ≤ 1`,
//!   `∂φ/∂t + ∂F/∂x = 0`, `F = −D(φ) ∂φ/∂x`. Mapped to `ξ = (x − a)/(1 − a)` by the spatial
//!   layer, its total flux through the moving piston is `G(0) = F − ȧφ = −(1 − φ)ȧ − ȧφ = −ȧ`
//!   and `G(1) = 0` at the wall, so `∫ φ dx = φ0 − a(t)` exactly.
//! * **Lagrangian** (L): `u = J = ∂x/∂X` on the fixed reference interval `0 ≤ X ≤ 1`,
//!   `∂J/∂t = ∂v_s/∂X`, `v_s = D_L(J) ∂J/∂X`, i.e. a conservation law with flux
//!   `F = −v_s = −D_L(J) J_X`, `F(0) = −ȧ` (the solid moves with the piston) and `F(1) = 0`;
//!   `∫ J dX = 1 − a(t)`.
//! * **Linearised**: `u = φ` on the fixed interval `0 ≤ x ≤ 1`, `∂φ/∂t = ∂²φ/∂x²`,
//!   `∂φ/∂x(0) = (1 − φ0) ȧ` (flux `F(0) = −(1 − φ0)ȧ`), `∂φ/∂x(1) = 0`; linear elasticity and
//!   constant permeability (paper §2.7), `∫ φ dx = φ0 − (1 − φ0) a(t)`.
//!
//! Under stress control ([`Loading::load`] is `Some`) the Lagrangian piston end is a Dirichlet
//! condition instead (the Eulerian form is then `super::creep`, the linearised one refused by
//! `super::model::Model::drained`),
//! `J(0, t) = J_S(t)` with `σ'(J_S) = −S(t)` (the drained piston has p = 0, so the effective
//! stress there carries the whole load; `crate::protocol::statics` inverts the law).
//!
//! **Drainage** ([`Drainage`], `docs/theory.md` §3.2). The fluxes above are the paper's
//! `piston` drainage (total flux q = 0). In general `v_s = q(t) + D_L J_X` (L), so the
//! diffusive flux `−D_L J_X = q − v_s` is `q − ȧ` at the piston and `q` at the base; the
//! linearised form has the same with the factor `1 − φ0`. The Eulerian flux gains the
//! advective part `A = −(1 − φ) q(t)` (the solid flux `−(1 − φ) v_s`), and its ends keep
//! `G(0) = −ȧ`, `G(1) = 0` (they prescribe the solid velocity). Under stress control every
//! drained end is the Dirichlet end `J = J_S(t)`, and a sealed end has zero diffusive flux
//! (`wall`: the sealed piston moves with the fluid, q = ȧ = v_s(0)).
//!
//! **Layers** ([`Layered`], Lagrangian only): the laws are those of the layer at X, and the
//! law has the potential form `−D_L J_X = −K ∂ψ/∂X` for the faces on interfaces
//! (`super::layers`); under stress control each drained end's `J_S` is its own layer's.
//!
//! A constitutive law refusing a state (porosity outside (0, 1), `J ≤ 1 − φ0`, a non-positive
//! diffusivity) becomes a `StateRefused`, which makes the integrator reject the step.

use super::drainage::Drainage;
use super::layers::Layered;
use crate::constitutive::{Constitutive, Elasticity, Permeability};
use crate::loading::Loading;
use crate::protocol::StaticBranch;
use mol_core::StateRefused;
use mol_space::{BoundaryKind, ConservationLaw, Domain, Dual, Potential, Side};

/// Which form of the model is solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Formulation {
    /// Eulerian, moving boundary mapped to `ξ` (the paper's).
    #[default]
    Eulerian,
    /// Lagrangian, fixed reference domain, unknown `J`.
    Lagrangian,
    /// Linear poroelasticity on the fixed domain.
    Linearised,
}

/// The names [`Formulation::parse`] accepts.
pub const FORMULATION_NAMES: [&str; 3] = ["eulerian", "lagrangian", "linearised"];

impl Formulation {
    /// Kebab-case name.
    pub fn name(self) -> &'static str {
        match self {
            Formulation::Eulerian => "eulerian",
            Formulation::Lagrangian => "lagrangian",
            Formulation::Linearised => "linearised",
        }
    }

    /// Every formulation, in the order of [`FORMULATION_NAMES`].
    pub const ALL: [Formulation; 3] = [
        Formulation::Eulerian,
        Formulation::Lagrangian,
        Formulation::Linearised,
    ];

    /// The formulation of a name in [`FORMULATION_NAMES`], in any case.
    pub fn parse(name: &str) -> Option<Self> {
        Self::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(name.trim()))
    }
}

impl std::fmt::Display for Formulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The model as a conservation law: a formulation, the constitutive pair and the loading.
#[derive(Debug, Clone)]
pub struct PoroLaw<E, K, L> {
    formulation: Formulation,
    drainage: Drainage,
    constitutive: Constitutive<E, K>,
    loading: L,
    /// The invertible branch of the elasticity law, under stress control.
    branch: Option<StaticBranch>,
    /// The layers of a layered material (Lagrangian form), which replace `constitutive`.
    layers: Option<Layered<E, K>>,
}

const REFUSAL: &str =
    "porosity must stay in (0, 1) with a positive diffusivity (J > 1 − φ0 in the Lagrangian form)";

impl<E: Elasticity, K: Permeability, L: Loading> PoroLaw<E, K, L> {
    /// The law of `formulation` with `drainage`, the given constitutive pair and loading.
    pub fn new(
        formulation: Formulation,
        drainage: Drainage,
        constitutive: Constitutive<E, K>,
        loading: L,
    ) -> Self {
        let branch = loading
            .preload()
            .map(|_| StaticBranch::of(constitutive.elasticity()));
        Self {
            formulation,
            drainage,
            constitutive,
            loading,
            branch,
            layers: None,
        }
    }

    /// The same law on the layered material `layers` (Lagrangian form).
    pub fn with_layers(mut self, layers: Layered<E, K>) -> Self {
        self.layers = Some(layers);
        self
    }

    /// The layers of a layered material.
    pub fn layers(&self) -> Option<&Layered<E, K>> {
        self.layers.as_ref()
    }

    /// Under stress control, the volume ratio J_S(t) at the drained end `side` (its layer's).
    pub fn drained_volume_ratio_at(&self, side: Side, t: f64) -> Option<f64> {
        match &self.layers {
            Some(layers) if self.branch.is_some() => {
                let load = self.loading.load(t)?;
                Some(layers.volume_ratio(layers.end_index(side), load))
            }
            _ => self.drained_volume_ratio(t),
        }
    }

    /// Under stress control, the volume ratio J_S(t) at the drained ends (σ'(J_S) = −S(t)).
    pub fn drained_volume_ratio(&self, t: f64) -> Option<f64> {
        let branch = self.branch.as_ref()?;
        let load = self.loading.load(t)?;
        Some(branch.volume_ratio(self.constitutive.elasticity(), load))
    }

    /// Under stress control, the volume ratio the layer is in equilibrium with at t = 0.
    pub fn preload_volume_ratio(&self) -> Option<f64> {
        let branch = self.branch.as_ref()?;
        let load = self.loading.preload()?;
        Some(branch.volume_ratio(self.constitutive.elasticity(), load))
    }

    /// The formulation.
    pub fn formulation(&self) -> Formulation {
        self.formulation
    }

    /// Which ends drain.
    pub fn drainage(&self) -> Drainage {
        self.drainage
    }

    /// Whether the loading prescribes the load (stress control) rather than the position.
    pub fn stress_controlled(&self) -> bool {
        self.branch.is_some()
    }

    /// Whether the end `side` is a Dirichlet end: drained, under stress control.
    fn dirichlet(&self, side: Side) -> bool {
        self.stress_controlled()
            && match side {
                Side::Left => self.drainage.piston_drained(),
                Side::Right => self.drainage.base_drained(),
            }
    }

    /// The constitutive pair.
    pub fn constitutive(&self) -> &Constitutive<E, K> {
        &self.constitutive
    }

    /// The loading.
    pub fn loading(&self) -> &L {
        &self.loading
    }

    /// Relaxed porosity φ0.
    pub fn phi0(&self) -> f64 {
        self.constitutive.relaxed_porosity()
    }

    /// The initial (relaxed) value of the unknown: φ0, or J = 1.
    pub fn relaxed_value(&self) -> f64 {
        match self.formulation {
            Formulation::Lagrangian => 1.0,
            _ => self.phi0(),
        }
    }
}

impl<E: Elasticity, K: Permeability, L: Loading> ConservationLaw for PoroLaw<E, K, L> {
    fn diffusivity(&self, x: f64, _t: f64, u: f64) -> Result<Dual, StateRefused> {
        let refuse = |_| StateRefused {
            index: 0,
            value: u,
            reason: REFUSAL,
        };
        if let Some(layers) = &self.layers {
            let d = layers.lagrangian_diffusivity(x, u).map_err(refuse)?;
            return Ok(Dual::new(d.value, d.first));
        }
        match self.formulation {
            Formulation::Eulerian => {
                let d = self
                    .constitutive
                    .diffusivity_with_derivative(u)
                    .map_err(refuse)?;
                Ok(Dual::new(d.value, d.first))
            }
            Formulation::Lagrangian => {
                let d = self
                    .constitutive
                    .lagrangian_diffusivity(u)
                    .map_err(refuse)?;
                Ok(Dual::new(d.value, d.first))
            }
            Formulation::Linearised => Ok(Dual::constant(1.0)),
        }
    }

    fn diffusivity_value(&self, x: f64, _t: f64, u: f64) -> Result<f64, StateRefused> {
        let value = match self.formulation {
            _ if self.layers.is_some() => self
                .layers
                .as_ref()
                .and_then(|layers| layers.lagrangian_diffusivity_value(x, u)),
            Formulation::Eulerian => self.constitutive.diffusivity_value(u),
            Formulation::Lagrangian => self.constitutive.lagrangian_diffusivity_value(u),
            Formulation::Linearised => Some(1.0),
        };
        value.ok_or(StateRefused {
            index: 0,
            value: u,
            reason: REFUSAL,
        })
    }

    /// The potential form of a layered material (`super::layers`); none otherwise.
    fn potential(&self, x: f64, _t: f64, u: f64) -> Result<Option<Potential>, StateRefused> {
        let Some(layers) = &self.layers else {
            return Ok(None);
        };
        let (psi, k) = layers.potential(x, u).map_err(|_| StateRefused {
            index: 0,
            value: u,
            reason: REFUSAL,
        })?;
        Ok(Some(Potential {
            potential: Dual::new(psi.value, psi.first),
            mobility: Dual::new(k.value, k.first),
        }))
    }

    /// The Eulerian solid flux's part carried by the total flux, `−(1 − φ) q(t)` (zero in the
    /// other forms, whose boundary fluxes carry q instead, and for the `piston` drainage).
    fn advective_flux(&self, _x: f64, t: f64, u: f64) -> Result<Dual, StateRefused> {
        if self.formulation != Formulation::Eulerian || self.drainage == Drainage::Piston {
            return Ok(Dual::ZERO);
        }
        let q = self.drainage.total_flux(self.loading.velocity(t));
        Ok(Dual::new(-(1.0 - u) * q, q))
    }

    fn boundary_kind(&self, side: Side) -> BoundaryKind {
        if self.dirichlet(side) {
            BoundaryKind::Dirichlet
        } else {
            BoundaryKind::Flux
        }
    }

    fn boundary_value(&self, side: Side, t: f64) -> f64 {
        if self.dirichlet(side) {
            return self.drained_volume_ratio_at(side, t).unwrap_or(1.0);
        }
        if self.stress_controlled() {
            // A sealed end under stress control: zero diffusive flux (module documentation).
            return 0.0;
        }
        let a_dot = self.loading.velocity(t);
        if self.formulation == Formulation::Eulerian {
            // The mapped total flux: the solid velocity at each end (q is in the advective flux).
            return match side {
                Side::Left => -a_dot,
                Side::Right => 0.0,
            };
        }
        let solid = match self.formulation {
            Formulation::Linearised => 1.0 - self.phi0(),
            _ => 1.0,
        };
        let q = self.drainage.total_flux(a_dot);
        match side {
            Side::Left => solid * (q - a_dot),
            Side::Right => solid * q,
        }
    }

    fn domain(&self, t: f64) -> Domain {
        match self.formulation {
            Formulation::Eulerian => {
                Domain::piston(self.loading.position(t), self.loading.velocity(t))
            }
            _ => Domain::UNIT,
        }
    }
}
