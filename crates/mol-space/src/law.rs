//! Scalar 1D conservation laws with hand-written derivatives, the special case `M = 1` of a
//! [`PdeSystem`] (every `ConservationLaw` is one, through a blanket implementation).
//!
//! A [`ConservationLaw`] is stated in the physical coordinate `x` on `a(t) ≤ x ≤ b(t)`:
//!
//! ```text
//!     ∂u/∂t + ∂F/∂x = 0,      F(x, t, u, u_x) = −D(x, t, u) u_x + A(x, t, u),
//! ```
//!
//! with a diffusivity `D ≥ 0` and an advective (non-gradient) flux `A`, each supplied with its
//! derivative in `u` ([`Dual`]). The map `ξ = (x − a)/(b − a)`, `h = b − a` (the paper's appendix
//! D, there with `b ≡ 1`) turns it into a conservation law on the fixed domain:
//!
//! ```text
//!     ∂(h u)/∂t |_ξ + ∂G/∂ξ = 0,
//!     G(ξ, t, u, u_ξ) = F(x(ξ), t, u, u_ξ / h) − v(ξ, t) u,     v = ȧ (1 − ξ) + ḃ ξ,
//! ```
//!
//! derived from `∂_t u|_ξ = ∂_t u|_x + v u_x` and `∂_ξ(v u) = ḣ u + v u_ξ`. `G` is the flux
//! *through a point moving with the map*; at the ends it is the flux through the moving boundary,
//! which is what a [`BoundaryKind::Flux`] condition prescribes. The partial derivatives the
//! analytic Jacobians need follow from the user's:
//!
//! ```text
//!     ∂G/∂u = −D_u u_ξ / h + A_u − v,        ∂G/∂u_ξ = −D / h.
//! ```
//!
//! The blanket [`PdeSystem<1>`] implementation passes `D` and `A` with their derivatives to the
//! general machinery through [`lift`], so the Jacobian uses exactly the law's `D_u`, `A_u`.
//!
//! For the poroelastic model (Formulation E of the model specification), `u = φ`,
//! `D = D(φ)`, `A = 0`, `a(t)` the piston and `b ≡ 1`, with `G(0) = −ȧ` and `G(1) = 0`.

use crate::{lift, Condition, PdeSystem, Point, Scalar};
use mol_core::StateRefused;
use nalgebra::{SMatrix, SVector};

pub use crate::domain::{Domain, Side};

/// A value and its derivative with respect to `u`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Dual {
    /// The value.
    pub value: f64,
    /// Its derivative with respect to `u`.
    pub du: f64,
}

impl Dual {
    /// Zero with zero derivative.
    pub const ZERO: Dual = Dual {
        value: 0.0,
        du: 0.0,
    };

    /// A value with its derivative.
    pub fn new(value: f64, du: f64) -> Self {
        Self { value, du }
    }

    /// A value independent of `u`.
    pub fn constant(value: f64) -> Self {
        Self { value, du: 0.0 }
    }
}

/// The kind of boundary condition at one end; its value comes from
/// [`ConservationLaw::boundary_value`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BoundaryKind {
    /// Prescribed total flux `G` through the (moving) boundary, positive towards increasing `x`.
    Flux,
    /// Prescribed value of `u`.
    Dirichlet,
}

/// A scalar conservation law `∂u/∂t + ∂/∂x(−D u_x + A) = 0` on `a(t) ≤ x ≤ b(t)`; see the module
/// documentation. Only [`diffusivity`](Self::diffusivity), [`boundary_kind`](Self::boundary_kind)
/// and [`boundary_value`](Self::boundary_value) are required.
///
/// The constitutive functions may refuse a state (return [`StateRefused`], e.g. a porosity
/// outside (0, 1)); the spatial layer replaces the refusal's `index` by the state component at
/// which it occurred.
pub trait ConservationLaw {
    /// `D(x, t, u) ≥ 0` and `∂D/∂u`.
    fn diffusivity(&self, x: f64, t: f64, u: f64) -> Result<Dual, StateRefused>;

    /// `D(x, t, u)` alone, for the right-hand side, which does not need `∂D/∂u` (the value of
    /// [`diffusivity`](Self::diffusivity) unless overridden; an override must return exactly
    /// that value and refuse the same states).
    fn diffusivity_value(&self, x: f64, t: f64, u: f64) -> Result<f64, StateRefused> {
        Ok(self.diffusivity(x, t, u)?.value)
    }

    /// `A(x, t, u)` and `∂A/∂u` (zero unless overridden).
    fn advective_flux(&self, _x: f64, _t: f64, _u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::ZERO)
    }

    /// The potential form `−D u_x = −K(x, t, u) ∂ψ(x, t, u)/∂x` of the diffusive flux
    /// (`D = K ψ_u` where the coefficients are smooth), for coefficients that jump in `x`:
    /// finite-volume faces on declared interfaces take the two-point flux of `ψ` with the
    /// harmonic mean of `K` ([`PdeSystem::potential`]). `None` unless overridden.
    fn potential(&self, _x: f64, _t: f64, _u: f64) -> Result<Option<Potential>, StateRefused> {
        Ok(None)
    }

    /// Kind of condition at `side`; must not change with time.
    fn boundary_kind(&self, side: Side) -> BoundaryKind;

    /// The prescribed flux `G` or value `u` at `side` at time `t`.
    fn boundary_value(&self, side: Side, t: f64) -> f64;

    /// The physical domain at time `t` (the fixed unit interval unless overridden).
    fn domain(&self, _t: f64) -> Domain {
        Domain::UNIT
    }
}

/// The potential `ψ` and the mobility `K` of a law at one point, each with its derivative in
/// `u` ([`ConservationLaw::potential`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Potential {
    /// `ψ` and `ψ_u`.
    pub potential: Dual,
    /// `K > 0` and `K_u`.
    pub mobility: Dual,
}

/// The mapped total flux `G` and its partial derivatives at one point.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TotalFlux {
    /// `G(ξ, t, u, u_ξ)`.
    pub value: f64,
    /// `∂G/∂u`.
    pub du: f64,
    /// `∂G/∂u_ξ`.
    pub dgrad: f64,
}

/// Evaluates the mapped flux `G(ξ, t, u, u_ξ)` of `law` on `domain` (the domain at time `t`),
/// with its partial derivatives; a refusal carries `index`.
pub fn total_flux<L: ConservationLaw + ?Sized>(
    law: &L,
    domain: &Domain,
    t: f64,
    xi: f64,
    u: f64,
    grad: f64,
    index: usize,
) -> Result<TotalFlux, StateRefused> {
    let h = domain.width();
    let x = domain.x(xi);
    let d = law.diffusivity(x, t, u).map_err(|e| at(e, index))?;
    let a = law.advective_flux(x, t, u).map_err(|e| at(e, index))?;
    let v = domain.map_velocity(xi);
    Ok(TotalFlux {
        value: -d.value * grad / h + a.value - v * u,
        du: -d.du * grad / h + a.du - v,
        dgrad: -d.value / h,
    })
}

/// A refusal re-labelled with the state component it happened at.
pub(crate) fn at(refused: StateRefused, index: usize) -> StateRefused {
    StateRefused { index, ..refused }
}

impl<L: ConservationLaw> PdeSystem<1> for L {
    fn diffusion<T: Scalar>(&self, p: &Point<'_, T, 1>) -> Result<SMatrix<T, 1, 1>, StateRefused> {
        let u = p.u[0];
        if T::NDERIV == 0 {
            let d = self.diffusivity_value(p.x.re(), p.t, u.re())?;
            return Ok(SMatrix::from_element(T::from(d)));
        }
        let d = self.diffusivity(p.x.re(), p.t, u.re())?;
        Ok(SMatrix::from_element(lift(u, d.value, d.du)))
    }

    fn advection<T: Scalar>(&self, p: &Point<'_, T, 1>) -> Result<SVector<T, 1>, StateRefused> {
        let u = p.u[0];
        let a = self.advective_flux(p.x.re(), p.t, u.re())?;
        Ok(SVector::from_element(lift(u, a.value, a.du)))
    }

    fn potential<T: Scalar>(
        &self,
        p: &Point<'_, T, 1>,
    ) -> Result<Option<(SVector<T, 1>, SVector<T, 1>)>, StateRefused> {
        let u = p.u[0];
        Ok(
            ConservationLaw::potential(self, p.x.re(), p.t, u.re())?.map(|q| {
                (
                    SVector::from_element(lift(u, q.potential.value, q.potential.du)),
                    SVector::from_element(lift(u, q.mobility.value, q.mobility.du)),
                )
            }),
        )
    }

    fn condition(&self, side: Side, _field: usize) -> Condition {
        match self.boundary_kind(side) {
            BoundaryKind::Flux => Condition::Flux,
            BoundaryKind::Dirichlet => Condition::Dirichlet,
        }
    }

    fn boundary_data<T: Scalar>(&self, side: Side, _field: usize, t: f64, _z: &[T]) -> T {
        T::from(self.boundary_value(side, t))
    }

    fn interval<T: Scalar>(&self, t: f64, _z: &[T]) -> Domain<T> {
        self.domain(t).lift()
    }
}
