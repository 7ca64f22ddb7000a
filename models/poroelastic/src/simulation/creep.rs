//! Stress control in the Eulerian formulation: the piston position as a global unknown
//! (`docs/theory.md` §3.3), a [`PdeSystem<1>`] on the moving interval `a(t) ≤ x ≤ 1`.
//!
//! The porosity obeys the Eulerian law of `super::formulation`,
//!
//! ```text
//!     ∂φ/∂t + ∂F/∂x = 0,    F = −D(φ) φ_x − (1 − φ) q(t) = −(1 − φ) v_s,
//! ```
//!
//! so the solid velocity at any point is `v_s = −F/(1 − φ)`. Under stress control neither the
//! piston position nor the total flux q is prescribed; with `z = (a, w, q)` the globals are
//!
//! ```text
//!     ȧ = w,
//!     0 = (1 − φ(a)) w + F(a)     drained piston: v_s(a) = ȧ      (sealed: 0 = w − q, q = ȧ)
//!     0 = F(1)                    drained base:   v_s(1) = 0      (sealed: 0 = q)
//! ```
//!
//! the velocity `w` and the flux `q` algebraic, so that the domain `[z₀, 1]` moves with
//! velocity `z₁` (as the Stefan problem's front, `mol_space::problems::Stefan`). A drained
//! end is the Dirichlet end `φ = φ_S(t)`, `σ'(φ_S) = −S(t)` (p = 0 there, so the effective
//! stress carries the load; `crate::protocol::statics` inverts the law); a sealed end is a
//! flux end: the mapped flux through the piston is `G(0) = F − wφ = −w` (the solid moves with
//! it) and `G(1) = F(1) = 0` at the base. In every case
//!
//! ```text
//!     d/dt ∫ φ dx = G(0) − G(1) = −w + (the residuals of the algebraic equations),
//! ```
//!
//! so `∫ φ dx + a = φ0` holds as far as the algebraic equations are solved; on finite volumes
//! in conserved variables (`Σ V_i φ̄_i` changes only by the discrete boundary fluxes, which the
//! probes return) this combination is a linear invariant of the discrete system.

use super::formulation::PoroLaw;
use crate::constitutive::{Elasticity, Permeability};
use crate::loading::Loading;
use mol_core::StateRefused;
use mol_space::{
    lift, Condition, ConservationLaw, Domain, PdeSystem, Point, Probes, SMatrix, SVector, Scalar,
    Side,
};

/// The number of global unknowns, `(a, w, q)`.
pub const CREEP_GLOBALS: usize = 3;

/// The Eulerian layer under stress control; see the module documentation.
#[derive(Debug, Clone)]
pub struct Creep<E, K, L> {
    law: PoroLaw<E, K, L>,
}

impl<E: Elasticity, K: Permeability, L: Loading> Creep<E, K, L> {
    /// The creep system of `law` (Eulerian, stress-controlled; checked by the caller).
    pub fn new(law: PoroLaw<E, K, L>) -> Self {
        Self { law }
    }

    /// The law: the constitutive pair, the loading and the drainage.
    pub fn law(&self) -> &PoroLaw<E, K, L> {
        &self.law
    }

    /// Whether `side` drains (a Dirichlet end).
    fn drained(&self, side: Side) -> bool {
        match side {
            Side::Left => self.law.drainage().piston_drained(),
            Side::Right => self.law.drainage().base_drained(),
        }
    }

    /// The porosity φ_S(t) at a drained end, from J_S(t) with σ'(J_S) = −S(t).
    pub fn drained_porosity(&self, t: f64) -> f64 {
        let j = self.law.drained_volume_ratio(t).unwrap_or(1.0);
        1.0 - (1.0 - self.law.phi0()) / j
    }

    /// The uniform initial state in equilibrium with the pre-load, `(φ, a)`:
    /// `a = 1 − J`, `φ = 1 − (1 − φ0)/J`.
    pub fn initial(&self) -> (f64, f64) {
        let j = self.law.preload_volume_ratio().unwrap_or(1.0);
        (1.0 - (1.0 - self.law.phi0()) / j, 1.0 - j)
    }
}

impl<E: Elasticity, K: Permeability, L: Loading> PdeSystem<1> for Creep<E, K, L> {
    fn diffusion<T: Scalar>(&self, p: &Point<'_, T, 1>) -> Result<SMatrix<T, 1, 1>, StateRefused> {
        let u = p.u[0];
        if T::NDERIV == 0 {
            let d = self.law.diffusivity_value(p.x.re(), p.t, u.re())?;
            return Ok(SMatrix::from_element(T::from(d)));
        }
        let d = self.law.diffusivity(p.x.re(), p.t, u.re())?;
        Ok(SMatrix::from_element(lift(u, d.value, d.du)))
    }

    /// `A = −(1 − φ) q`, q the third global.
    fn advection<T: Scalar>(&self, p: &Point<'_, T, 1>) -> Result<SVector<T, 1>, StateRefused> {
        Ok(SVector::from_element((p.u[0] - 1.0) * p.z[2]))
    }

    fn condition(&self, side: Side, _field: usize) -> Condition {
        if self.drained(side) {
            Condition::Dirichlet
        } else {
            Condition::Flux
        }
    }

    fn boundary_data<T: Scalar>(&self, side: Side, _field: usize, t: f64, z: &[T]) -> T {
        match (self.drained(side), side) {
            (true, _) => T::from(self.drained_porosity(t)),
            // The sealed piston: G(0) = −ȧ.
            (false, Side::Left) => -z[1],
            // The sealed base: G(1) = 0.
            (false, Side::Right) => T::zero(),
        }
    }

    fn interval<T: Scalar>(&self, _t: f64, z: &[T]) -> Domain<T> {
        Domain {
            left: z[0],
            left_velocity: z[1],
            right: T::one(),
            right_velocity: T::zero(),
        }
    }

    fn globals(&self) -> usize {
        CREEP_GLOBALS
    }

    fn algebraic_global(&self, j: usize) -> bool {
        j > 0
    }

    fn global_equation<T: Scalar>(
        &self,
        j: usize,
        _t: f64,
        z: &[T],
        probes: &Probes<T, 1>,
    ) -> Result<T, StateRefused> {
        let (w, q) = (z[1], z[2]);
        Ok(match j {
            0 => w,
            1 if self.drained(Side::Left) => {
                -(probes.value(Side::Left, 0) - 1.0) * w + probes.flux(Side::Left, 0)
            }
            1 => w - q,
            _ if self.drained(Side::Right) => probes.flux(Side::Right, 0),
            _ => q,
        })
    }
}
