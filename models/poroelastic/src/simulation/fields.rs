//! Derived fields of one computed state, on the Lagrangian coordinate `X` (spec "Derived
//! fields"; paper §2 and §3.6).
//!
//! From the porosity (or, in the Lagrangian form, `J`) at time `t`:
//!
//! ```text
//!     x(X): Eulerian  X(ξ) = h ∫₀^ξ (1 − φ)/(1 − φ0) dξ'     (dX/dx = (1 − φ)/(1 − φ0), X(a) = 0)
//!           Lagrangian x(X) = a + ∫₀^X J dX'
//!           Linearised X = x
//!     u_s = x − X          (so u_s(a) = a; equals −∫_x^1 (φ − φ0)/(1 − φ0) dx')
//!     σ' = σ'(φ),  p = σ' − σ,  σ = σ'(φ at a drained end),  Δφ = φ − ⟨φ̄⟩
//!     v_s = q + k(φ) σ'_φ ∂φ/∂x  (Lagrangian: q + D_L(J) ∂J/∂X;  linearised: q + (∂φ/∂x)/(1 − φ0))
//!     q_f = φ v_f = q − (1 − φ) v_s,   v_f = q_f / φ   (linearised: φ0, 1 − φ0 in place of φ, 1 − φ)
//! ```
//!
//! with the total flux `q(t)` of the drainage (`super::drainage`; zero for the paper's, where
//! these reduce to `v_f = −(1 − φ) v_s/φ`). The total stress σ is uniform and the drained end
//! has p = 0, so σ is the effective stress there (the piston for `piston` and `both`, the base
//! for `wall`).
//!
//! At the piston the boundary condition gives `v_s = ȧ` exactly and at the wall `v_s = 0`; those
//! values are used there instead of the reconstructed gradient. Gradients elsewhere are central
//! differences (`δ = 1e-6`) of the discretisation's interpolant: exact inside a linear piece of
//! the finite-volume reconstruction up to round-off `ε|u|/δ ≈ 1e-10`, and within
//! `δ²|u'''| + ε|u|/δ ≈ 1e-10` for the Chebyshev polynomial. Field values at the two ends
//! are the prescribed value of a Dirichlet end, else the discretisation's flux-end value
//! (`mol_space::Discretisation::flux_end_value`: for finite volumes the cubic through the
//! values at the four nearest cell centres, which the scheme makes point values there,
//! `docs/model.md`).
//!
//! The running integrals (X(ξ), x(X)) integrate the interpolant; for finite volumes its
//! integral differs from the cell-average total at second order, so they are rescaled to the
//! exact totals (X(1) = 1, x(1) = 1), which keeps the maps closed at the wall.
//!
//! A layered material (`super::layers`) takes each point's laws from its layer (φ0, σ', k,
//! D_L), and its values and gradients from the linear interpolant of the cells of that layer
//! alone (`Layered::interpolate`), so that φ jumps at an interface; its mass is
//! `∫ φ dx = φ̄0 − a`.
//!
//! Also: `∫ φ dx` (mass; `φ0 − a` exactly for E and L, `φ0 − (1 − φ0) a` for the linearised
//! model) and the Darcy dissipation rate `∫ w²/k dx`, `w = φ(v_f − v_s) = q − v_s` (the
//! energy balance `−σ ȧ = dE/dt + ∫ w²/k dx`).

use super::cumulative::Cumulative;
use super::formulation::{Formulation, PoroLaw};
use crate::constitutive::{Elasticity, Permeability};
use crate::loading::Loading;
use crate::PoroError;
use mol_space::{Discretisation, Side};

/// All derived fields at one point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PointFields {
    /// Lagrangian coordinate X.
    pub lagrangian: f64,
    /// Eulerian position x.
    pub x: f64,
    /// Porosity φ.
    pub phi: f64,
    /// Δφ = φ − ⟨φ̄⟩.
    pub dphi: f64,
    /// Solid displacement u_s.
    pub u_s: f64,
    /// Solid velocity v_s.
    pub v_s: f64,
    /// Fluid velocity v_f.
    pub v_f: f64,
    /// Fluid flux q_f.
    pub q_f: f64,
    /// Effective stress σ'.
    pub sigma: f64,
    /// Pore pressure p.
    pub p: f64,
}

/// The piston and the total flux measured from the state, when the loading does not
/// prescribe them (stress control).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piston {
    /// Position a = 1 − ∫ J dX.
    pub a: f64,
    /// Velocity ȧ = v_s(0, t).
    pub a_dot: f64,
    /// The total flux q = φ v_f + (1 − φ) v_s (the fluid flux through the base).
    pub q: f64,
    /// The prescribed (Dirichlet) value of the unknown at the piston, if it is drained.
    pub left: Option<f64>,
    /// The prescribed (Dirichlet) value of the unknown at the base, if it is drained.
    pub right: Option<f64>,
}

/// The state at one time, ready to evaluate derived fields.
pub struct Profile<'a, E, K, L, D> {
    law: &'a PoroLaw<E, K, L>,
    disc: &'a D,
    values: &'a [f64],
    a: f64,
    a_dot: f64,
    q: f64,
    /// The Dirichlet value at the piston, where one is prescribed.
    piston_value: Option<f64>,
    /// The Dirichlet value at the base, where one is prescribed.
    base_value: Option<f64>,
    mean_porosity: f64,
    /// The total stress σ, the effective stress at a drained end.
    sigma_total: f64,
}

const GRADIENT_STEP: f64 = 1e-6;

impl<'a, E, K, L, D> Profile<'a, E, K, L, D>
where
    E: Elasticity,
    K: Permeability,
    L: Loading,
    D: Discretisation,
{
    /// The profile of field `values` (φ, or J in the Lagrangian form) at time `t`.
    /// `mean_porosity` is ⟨φ̄⟩, the reference of Δφ.
    pub fn new(
        law: &'a PoroLaw<E, K, L>,
        disc: &'a D,
        values: &'a [f64],
        t: f64,
        mean_porosity: f64,
    ) -> Result<Self, PoroError> {
        let loading = law.loading();
        let a_dot = loading.velocity(t);
        let piston = Piston {
            a: loading.position(t),
            a_dot,
            q: law.drainage().total_flux(a_dot),
            left: None,
            right: None,
        };
        Self::with_piston(law, disc, values, mean_porosity, piston)
    }

    /// The profile of `values` with the piston and the total flux measured from the state
    /// and the Dirichlet values at the drained ends (stress control).
    pub fn with_piston(
        law: &'a PoroLaw<E, K, L>,
        disc: &'a D,
        values: &'a [f64],
        mean_porosity: f64,
        piston: Piston,
    ) -> Result<Self, PoroError> {
        let mut profile = Self {
            law,
            disc,
            values,
            a: piston.a,
            a_dot: piston.a_dot,
            q: piston.q,
            piston_value: piston.left,
            base_value: piston.right,
            mean_porosity,
            sigma_total: 0.0,
        };
        let drained = if law.drainage().piston_drained() {
            0.0
        } else {
            1.0
        };
        let phi_drained = profile.porosity(drained, profile.value(drained));
        profile.sigma_total = profile.stress(drained, phi_drained)?;
        Ok(profile)
    }

    fn phi0(&self) -> f64 {
        self.law.phi0()
    }

    fn porosity(&self, xi: f64, u: f64) -> f64 {
        if let Some(layers) = self.law.layers() {
            return layers.porosity(xi, u);
        }
        match self.law.formulation() {
            Formulation::Lagrangian => 1.0 - (1.0 - self.phi0()) / u,
            _ => u,
        }
    }

    fn stress(&self, xi: f64, phi: f64) -> Result<f64, PoroError> {
        if let Some(layers) = self.law.layers() {
            return layers.stress(xi, phi);
        }
        match self.law.formulation() {
            Formulation::Linearised => Ok((phi - self.phi0()) / (1.0 - self.phi0())),
            _ => self.law.constitutive().elasticity().stress(phi),
        }
    }

    /// The field at `xi`; at the two ends the prescribed value of a Dirichlet end, else the
    /// discretisation's value at a flux end (for finite volumes the cubic through the four
    /// nearest cell centres, where interpolation would extrapolate linearly).
    fn value(&self, xi: f64) -> f64 {
        let layered = self.law.layers().map(|layers| {
            layers
                .interpolate(self.disc.nodes(), self.values, xi.clamp(0.0, 1.0))
                .0
        });
        if xi <= 0.0 {
            self.piston_value
                .or(layered)
                .unwrap_or_else(|| self.disc.flux_end_value(self.values, Side::Left))
        } else if xi >= 1.0 {
            self.base_value
                .or(layered)
                .unwrap_or_else(|| self.disc.flux_end_value(self.values, Side::Right))
        } else if let Some(v) = layered {
            v
        } else {
            self.disc.interpolate(self.values, xi)
        }
    }

    fn gradient(&self, xi: f64) -> f64 {
        if let Some(layers) = self.law.layers() {
            return layers.interpolate(self.disc.nodes(), self.values, xi).1;
        }
        if xi <= GRADIENT_STEP {
            self.disc.boundary_gradient(self.values, Side::Left)
        } else if xi >= 1.0 - GRADIENT_STEP {
            self.disc.boundary_gradient(self.values, Side::Right)
        } else {
            (self.value(xi + GRADIENT_STEP) - self.value(xi - GRADIENT_STEP))
                / (2.0 * GRADIENT_STEP)
        }
    }

    /// Width of the physical domain, h = 1 − a (Eulerian) or 1.
    fn width(&self) -> f64 {
        match self.law.formulation() {
            Formulation::Eulerian => 1.0 - self.a,
            _ => 1.0,
        }
    }

    /// The uniform total stress σ(t), the effective stress at a drained end (at the piston
    /// for the paper's drainage); the piston carries it.
    pub fn piston_stress(&self) -> f64 {
        self.sigma_total
    }

    /// Piston position a(t).
    pub fn piston_position(&self) -> f64 {
        self.a
    }

    /// Solid velocity at node coordinate `xi`, exact at the two ends.
    fn solid_velocity(&self, xi: f64, u: f64) -> Result<f64, PoroError> {
        if xi <= 0.0 {
            return Ok(self.a_dot);
        }
        if xi >= 1.0 {
            return Ok(0.0);
        }
        let grad = self.gradient(xi);
        let c = self.law.constitutive();
        match self.law.formulation() {
            Formulation::Eulerian => {
                let s = c.elasticity().response(u)?;
                let k = c.permeability().permeability(u)?;
                Ok(self.q + k * s.first * grad / self.width())
            }
            Formulation::Lagrangian => {
                let d = match self.law.layers() {
                    Some(layers) => layers.lagrangian_diffusivity(xi, u)?,
                    None => c.lagrangian_diffusivity(u)?,
                };
                Ok(self.q + d.value * grad)
            }
            Formulation::Linearised => Ok(self.q + grad / (1.0 - self.phi0())),
        }
    }

    fn fields_at_node(&self, xi: f64, lagrangian: f64, x: f64) -> Result<PointFields, PoroError> {
        let u = self.value(xi);
        let phi = self.porosity(xi, u);
        let v_s = self.solid_velocity(xi, u)?;
        let (solid, fluid) = match self.law.formulation() {
            Formulation::Linearised => (1.0 - self.phi0(), self.phi0()),
            _ => (1.0 - phi, phi),
        };
        let sigma = self.stress(xi, phi)?;
        let q_f = self.q - solid * v_s;
        Ok(PointFields {
            lagrangian,
            x,
            phi,
            dphi: phi - self.mean_porosity,
            u_s: x - lagrangian,
            v_s,
            v_f: q_f / fluid,
            q_f,
            sigma,
            p: sigma - self.sigma_total,
        })
    }

    /// Fields at the piston, X = 0 (u_s = a there in every formulation).
    pub fn piston(&self) -> Result<PointFields, PoroError> {
        let mut fields = self.fields_at_node(0.0, 0.0, self.a_position_of_piston())?;
        fields.u_s = self.a;
        Ok(fields)
    }

    fn a_position_of_piston(&self) -> f64 {
        match self.law.formulation() {
            Formulation::Linearised => 0.0,
            _ => self.a,
        }
    }

    /// Fields at the wall, X = 1.
    pub fn wall(&self) -> Result<PointFields, PoroError> {
        self.fields_at_node(1.0, 1.0, 1.0)
    }

    /// Fields at each Lagrangian coordinate of `targets` (each in [0, 1]).
    pub fn at_lagrangian(&self, targets: &[f64]) -> Result<Vec<PointFields>, PoroError> {
        let intervals = (8 * self.disc.len()).max(1024);
        let phi0 = self.phi0();
        match self.law.formulation() {
            Formulation::Eulerian => {
                let h = self.width();
                let map =
                    Cumulative::new(|xi| h * (1.0 - self.value(xi)) / (1.0 - phi0), intervals);
                // X(1) = 1 exactly by the mass identity; rescale the quadrature to it.
                let scale = map.total();
                targets
                    .iter()
                    .map(|&big_x| {
                        let xi = map.inverse(big_x * scale);
                        self.fields_at_node(xi, big_x, self.a + h * xi)
                    })
                    .collect()
            }
            Formulation::Lagrangian => {
                let positions = Cumulative::new(|big_x| self.value(big_x), intervals);
                // ∫₀¹ J dX = 1 − a exactly; rescale the quadrature to it.
                let scale = (1.0 - self.a) / positions.total();
                targets
                    .iter()
                    .map(|&big_x| {
                        let x = self.a + scale * positions.value(big_x);
                        self.fields_at_node(big_x, big_x, x)
                    })
                    .collect()
            }
            Formulation::Linearised => {
                // Linear theory: X = x; u_s = −∫_x^1 (φ − φ0)/(1 − φ0) dx'.
                let strain = Cumulative::new(|x| (self.value(x) - phi0) / (1.0 - phi0), intervals);
                targets
                    .iter()
                    .map(|&x| {
                        let mut f = self.fields_at_node(x, x, x)?;
                        f.u_s = -(strain.total() - strain.value(x));
                        Ok(f)
                    })
                    .collect()
            }
        }
    }

    /// `∫ φ dx` over the layer, by the discretisation's quadrature.
    pub fn porosity_integral(&self) -> f64 {
        let w = self.disc.weights();
        if let Some(layers) = self.law.layers() {
            let nodes = self.disc.nodes();
            return (0..w.len())
                .map(|k| {
                    let solid0 = 1.0 - layers.porosity(nodes[k], 1.0);
                    w[k] * (self.values[k] - solid0)
                })
                .sum();
        }
        let phi0 = self.phi0();
        let sum: f64 = match self.law.formulation() {
            // φ dx = (J − (1 − φ0)) dX.
            Formulation::Lagrangian => w
                .iter()
                .zip(self.values)
                .map(|(wk, jk)| wk * (jk - (1.0 - phi0)))
                .sum(),
            _ => w.iter().zip(self.values).map(|(wk, uk)| wk * uk).sum(),
        };
        sum * self.width()
    }

    /// The exact value of [`porosity_integral`](Self::porosity_integral) implied by mass
    /// conservation.
    pub fn porosity_integral_exact(&self) -> f64 {
        if let Some(layers) = self.law.layers() {
            return layers.mean_porosity() - self.a;
        }
        match self.law.formulation() {
            Formulation::Linearised => self.phi0() - (1.0 - self.phi0()) * self.a,
            _ => self.phi0() - self.a,
        }
    }

    /// Darcy dissipation rate `∫ w²/k dx`, `w = q − v_s`, by the discretisation's quadrature.
    pub fn dissipation_rate(&self) -> Result<f64, PoroError> {
        let nodes = self.disc.nodes();
        let weights = self.disc.weights();
        let c = self.law.constitutive();
        let mut sum = 0.0;
        for ((&xi, &w), &u) in nodes.iter().zip(weights).zip(self.values) {
            let v_s = self.solid_velocity(xi, u)?;
            let (k, dx_dnode) = match self.law.formulation() {
                Formulation::Eulerian => (c.permeability().permeability(u)?, self.width()),
                Formulation::Lagrangian => match self.law.layers() {
                    Some(layers) => (layers.permeability(xi, self.porosity(xi, u))?, u),
                    None => (c.permeability().permeability(self.porosity(xi, u))?, u),
                },
                Formulation::Linearised => (1.0, 1.0),
            };
            let relative = self.q - v_s;
            sum += w * dx_dnode * relative * relative / k;
        }
        Ok(sum)
    }
}
