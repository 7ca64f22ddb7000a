//! # mol-space: spatial discretisations and 1D PDE systems
//!
//! The spatial layer of the `mol` method-of-lines framework. It turns a system of 1D PDEs on a
//! (possibly moving) interval into the time layer's [`OdeSystem`](mol_core::OdeSystem):
//!
//! * [`PdeSystem<M>`] ([`pde`]): `M` fields with
//!   `∂u/∂t + x^{−k} ∂(x^k F)/∂x = S(x, t, u, u_x)`, `F = −D(x, t, u) u_x + A(x, t, u)`, a full
//!   diffusion matrix, slab, cylinder or sphere, Dirichlet, flux, Robin, periodic or symmetry
//!   conditions per field and end, algebraic fields, and global unknowns `z(t)` with their own
//!   equations in terms of boundary values, fluxes and integrals, on which coefficients,
//!   boundary data and the domain's ends may depend; written once over a [`Scalar`], so that
//!   the Jacobian comes from automatic differentiation (hand derivatives through [`lift`]);
//! * [`ConservationLaw`] ([`law`]): the scalar law `∂u/∂t + ∂/∂x(−D u_x + A) = 0` with
//!   hand-written `u`-derivatives, a `PdeSystem<1>` through a blanket implementation;
//! * two discretisations behind one trait, [`Discretisation`]: [`Chebyshev`] collocation on
//!   Gauss–Lobatto points (dense Jacobian) and cell-centred [`FiniteVolume`]s on uniform or
//!   clustered grids (block-tridiagonal Jacobian), plus [`AnyDiscretisation`] to choose at run
//!   time;
//! * [`MethodOfLines`]: system + discretisation as an `OdeSystem` with analytic Jacobian, mass
//!   matrix and Jacobian structure declared automatically (bordered by the global unknowns),
//!   and [`check_jacobian`] to test any analytic Jacobian against finite differences.
//!
//! `docs/discretisations.md` gives the mathematics, how to choose, how to write a system and
//! how to swap discretisations.
//!
//! ```
//! use mol_space::{BoundaryKind, ConservationLaw, Dual, FiniteVolume, MethodOfLines, Side};
//! use mol_core::{OdeSystem, StateRefused};
//!
//! /// The heat equation u_t = u_xx with zero flux at both ends.
//! struct Heat;
//! impl ConservationLaw for Heat {
//!     fn diffusivity(&self, _x: f64, _t: f64, _u: f64) -> Result<Dual, StateRefused> {
//!         Ok(Dual::constant(1.0))
//!     }
//!     fn boundary_kind(&self, _side: Side) -> BoundaryKind { BoundaryKind::Flux }
//!     fn boundary_value(&self, _side: Side, _t: f64) -> f64 { 0.0 }
//! }
//! let sys = MethodOfLines::new(Heat, FiniteVolume::uniform(50).unwrap());
//! let y0 = sys.initial_state(0.0, |x| (std::f64::consts::PI * x).cos()).unwrap();
//! let mut f = vec![0.0; sys.dim()];
//! sys.rhs(0.0, &y0, &mut f).unwrap();
//! // u_t = −π² cos(πx), to second order in the cell width.
//! assert!((f[25] + std::f64::consts::PI.powi(2) * y0[25]).abs() < 1e-2);
//! ```

pub mod chebyshev;
mod check;
mod discretisation;
mod domain;
mod error;
pub mod finite_volume;
mod frame;
pub mod law;
pub mod pde;
pub mod problems;
mod scalar;
mod scratch;
mod system;

pub use chebyshev::{Chebyshev, ChebyshevBoundary};
pub use check::{check_jacobian, JacobianCheck};
pub use discretisation::{AnyDiscretisation, Discretisation};
pub use domain::{Domain, Side};
pub use error::SpaceError;
pub use finite_volume::{FaceMean, FiniteVolume, Grid};
pub use law::{total_flux, BoundaryKind, ConservationLaw, Dual, Potential, TotalFlux};
pub use pde::{Condition, Geometry, PdeSystem, Point, ProbeKind, Probes};
pub use scalar::{lift, Scalar};
pub use system::{FieldValues, JacobianSource, MethodOfLines, StateForm, JACOBIAN_WARNING};

/// Fixed-size vectors and matrices of the fields (from `nalgebra`).
pub use nalgebra::{SMatrix, SVector};
/// The dual number the Jacobians are computed with (from `num-dual`).
pub use num_dual::Dual64;
