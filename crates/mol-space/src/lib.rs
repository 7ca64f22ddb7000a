//! # mol-space: spatial discretisations and 1D PDE problems
//!
//! The spatial layer of the `mol` method-of-lines framework. It turns a scalar conservation law
//! on a (possibly moving) interval into the time layer's [`OdeSystem`](mol_core::OdeSystem):
//!
//! * [`ConservationLaw`] ([`law`]): `∂u/∂t + ∂/∂x(−D(x, t, u) u_x + A(x, t, u)) = 0` on
//!   `a(t) ≤ x ≤ b(t)`, mapped to `∂(h u)/∂t + ∂G/∂ξ = 0` on `ξ ∈ [0, 1]` (the paper's appendix D
//!   map), flux or Dirichlet conditions at either end, fallible constitutive functions;
//! * two discretisations behind one trait, [`Discretisation`]: [`Chebyshev`] collocation on
//!   Gauss–Lobatto points (dense Jacobian) and cell-centred [`FiniteVolume`]s on uniform or
//!   clustered grids (tridiagonal Jacobian), plus [`AnyDiscretisation`] to choose at run time;
//! * [`MethodOfLines`]: law + discretisation as an `OdeSystem` with analytic Jacobian, mass
//!   matrix and Jacobian structure declared automatically.
//!
//! `docs/discretisations.md` gives the mathematics, how to choose, how to add a PDE and how to
//! swap discretisations.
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
mod discretisation;
mod error;
pub mod finite_volume;
pub mod law;
mod scratch;
mod system;

pub use chebyshev::{Chebyshev, ChebyshevBoundary};
pub use discretisation::{AnyDiscretisation, Discretisation};
pub use error::SpaceError;
pub use finite_volume::{FaceMean, FiniteVolume, Grid};
pub use law::{total_flux, BoundaryKind, ConservationLaw, Domain, Dual, Side, TotalFlux};
pub use system::{JacobianSource, MethodOfLines, StateForm};
