//! The one interface over both discretisations.
//!
//! A [`Discretisation`] of `ξ ∈ [0, 1]` owns a set of nodes (collocation points or cells),
//! knows how to integrate, interpolate and reconstruct boundary data from values there, and
//! turns a [`PdeSystem<M>`] into the semi-discrete *residual* of its field rows. With the
//! unknowns numbered node by node (`u_{k,a}` at `k M + a`) and `μ_k(t)` the node's metric
//! ([`metric`](Discretisation::metric)),
//!
//! ```text
//!     d(μ_k u_{k,a})/dt = r_{k,a}     (rows of differential fields),
//!     0 = r_{k,a}                      (algebraic fields and boundary-condition rows),
//! ```
//!
//! with its Jacobian `∂r/∂u` in the storage of [`field_structure`](Discretisation::field_structure),
//! and the [`Probes`] global equations use. [`MethodOfLines`](crate::MethodOfLines) adds the
//! global unknowns, the time dependence of `μ` and the state variable, and is generic over this
//! trait: swapping discretisations is changing a type, or, through [`AnyDiscretisation`], a
//! value.

use crate::domain::Domain;
use crate::{Chebyshev, FiniteVolume, Geometry, PdeSystem, Probes, Scalar, Side};
use mol_core::{JacobianStructure, Matrix, StateRefused};
use std::ops::Range;

/// A spatial discretisation of the unit interval; see the module documentation.
pub trait Discretisation {
    /// Short name, e.g. `"chebyshev"` or `"finite-volume"`.
    fn name(&self) -> &'static str;

    /// Number of nodes (unknowns per field).
    fn len(&self) -> usize;

    /// Whether there are no nodes (never, for a constructed discretisation).
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Location `ξ_k` of each node (collocation point or cell centre), increasing.
    fn nodes(&self) -> &[f64];

    /// Quadrature weights: `∫₀¹ u dξ ≈ Σ_k w_k u_k` (Clenshaw–Curtis or cell volumes).
    fn weights(&self) -> &[f64];

    /// A field given at the nodes, at an arbitrary `ξ ∈ [0, 1]`.
    fn interpolate(&self, values: &[f64], xi: f64) -> f64;

    /// A field given at the nodes, at the end `side`.
    fn boundary_value(&self, values: &[f64], side: Side) -> f64;

    /// `∂u/∂ξ` of a field given at the nodes, at the end `side`.
    fn boundary_gradient(&self, values: &[f64], side: Side) -> f64;

    /// The value at the end `side` of a solution whose flux is prescribed there, from the
    /// scheme's nodal values: [`boundary_value`](Self::boundary_value) unless the
    /// discretisation knows better (finite volumes read their cell values as point values at
    /// the centres there, `finite_volume::reconstruct::flux_end_value`).
    fn flux_end_value(&self, values: &[f64], side: Side) -> f64 {
        self.boundary_value(values, side)
    }

    /// Structure of `∂r/∂u` for `fields` fields (numbered node by node), `periodic` ends or not:
    /// dense for Chebyshev, block-tridiagonal for finite volumes (with corner blocks when
    /// periodic).
    fn field_structure(&self, fields: usize, periodic: bool) -> JacobianStructure;

    /// Structure of `∂r/∂u` for one field without periodic ends.
    fn jacobian_structure(&self) -> JacobianStructure {
        self.field_structure(1, false)
    }

    /// Field rows that are algebraic because of a boundary condition (the rows of algebraic
    /// fields are not listed).
    fn algebraic_rows<S: PdeSystem<M>, const M: usize>(&self, sys: &S) -> Vec<usize>;

    /// The metric `(μ_k, dμ_k/dt)` of node `k` in `geometry` on `domain`.
    fn metric<T: Scalar>(&self, geometry: Geometry, domain: &Domain<T>, k: usize) -> (T, T);

    /// Whether every node has the same metric in `geometry` (then `μ_k = h`).
    fn uniform_metric(&self, geometry: Geometry) -> bool;

    /// The weight `W_k` of node `k` in `∫_a^b x^k u dx ≈ Σ_k W_k u_k`.
    fn integration_weight<T: Scalar>(&self, geometry: Geometry, domain: &Domain<T>, k: usize) -> T;

    /// The initial unknowns of the fields `u0(x)` (node by node): point values for
    /// collocation, cell averages for finite volumes.
    fn initial_values<const M: usize>(
        &self,
        geometry: Geometry,
        domain: &Domain,
        u0: &dyn Fn(f64) -> [f64; M],
    ) -> Vec<f64>;

    /// The residual `r(t, u, z)` of the field rows into `out`.
    fn field_residual<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[T],
        z: &[T],
        out: &mut [T],
    ) -> Result<(), StateRefused>;

    /// `∂r/∂u` at `(t, u, z)` into `jac`, whose storage holds
    /// [`field_structure`](Self::field_structure) (and possibly more); every stored entry is
    /// overwritten, those outside the field rows' dependence with zero.
    fn field_jacobian<S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[f64],
        z: &[f64],
        jac: &mut Matrix,
    ) -> Result<(), StateRefused>;

    /// The measurements of the fields at `(t, u, z)`.
    fn probes<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[T],
        z: &[T],
    ) -> Result<Probes<T, M>, StateRefused>;

    /// The nodes the end measurements of [`probes`](Self::probes) depend on (the integrals
    /// depend on every node, through [`integration_weight`](Self::integration_weight)).
    fn probe_support(&self) -> [Range<usize>; 2];

    /// The residual of a system without global unknowns, `r(t, u)`, into `out`.
    fn residual<S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), StateRefused> {
        self.field_residual(sys, t, u, &[], out)
    }

    /// `∂r/∂u` of a system without global unknowns; see [`field_jacobian`](Self::field_jacobian).
    fn residual_jacobian<S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[f64],
        jac: &mut Matrix,
    ) -> Result<(), StateRefused> {
        self.field_jacobian(sys, t, u, &[], jac)
    }
}

/// Either discretisation, chosen at run time.
#[derive(Debug, Clone)]
pub enum AnyDiscretisation {
    /// Chebyshev collocation.
    Chebyshev(Chebyshev),
    /// Cell-centred finite volumes.
    FiniteVolume(FiniteVolume),
}

impl From<Chebyshev> for AnyDiscretisation {
    fn from(c: Chebyshev) -> Self {
        AnyDiscretisation::Chebyshev(c)
    }
}

impl From<FiniteVolume> for AnyDiscretisation {
    fn from(f: FiniteVolume) -> Self {
        AnyDiscretisation::FiniteVolume(f)
    }
}

macro_rules! dispatch {
    ($self:ident, $d:ident => $e:expr) => {
        match $self {
            AnyDiscretisation::Chebyshev($d) => $e,
            AnyDiscretisation::FiniteVolume($d) => $e,
        }
    };
}

impl Discretisation for AnyDiscretisation {
    fn name(&self) -> &'static str {
        dispatch!(self, d => d.name())
    }
    fn len(&self) -> usize {
        dispatch!(self, d => d.len())
    }
    fn nodes(&self) -> &[f64] {
        dispatch!(self, d => d.nodes())
    }
    fn weights(&self) -> &[f64] {
        dispatch!(self, d => d.weights())
    }
    fn interpolate(&self, values: &[f64], xi: f64) -> f64 {
        dispatch!(self, d => d.interpolate(values, xi))
    }
    fn boundary_value(&self, values: &[f64], side: Side) -> f64 {
        dispatch!(self, d => d.boundary_value(values, side))
    }
    fn boundary_gradient(&self, values: &[f64], side: Side) -> f64 {
        dispatch!(self, d => d.boundary_gradient(values, side))
    }
    fn flux_end_value(&self, values: &[f64], side: Side) -> f64 {
        dispatch!(self, d => d.flux_end_value(values, side))
    }
    fn field_structure(&self, fields: usize, periodic: bool) -> JacobianStructure {
        dispatch!(self, d => d.field_structure(fields, periodic))
    }
    fn algebraic_rows<S: PdeSystem<M>, const M: usize>(&self, sys: &S) -> Vec<usize> {
        dispatch!(self, d => d.algebraic_rows(sys))
    }
    fn metric<T: Scalar>(&self, geometry: Geometry, domain: &Domain<T>, k: usize) -> (T, T) {
        dispatch!(self, d => d.metric(geometry, domain, k))
    }
    fn uniform_metric(&self, geometry: Geometry) -> bool {
        dispatch!(self, d => d.uniform_metric(geometry))
    }
    fn integration_weight<T: Scalar>(&self, geometry: Geometry, domain: &Domain<T>, k: usize) -> T {
        dispatch!(self, d => d.integration_weight(geometry, domain, k))
    }
    fn initial_values<const M: usize>(
        &self,
        geometry: Geometry,
        domain: &Domain,
        u0: &dyn Fn(f64) -> [f64; M],
    ) -> Vec<f64> {
        dispatch!(self, d => d.initial_values(geometry, domain, u0))
    }
    fn field_residual<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[T],
        z: &[T],
        out: &mut [T],
    ) -> Result<(), StateRefused> {
        dispatch!(self, d => d.field_residual(sys, t, u, z, out))
    }
    fn field_jacobian<S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[f64],
        z: &[f64],
        jac: &mut Matrix,
    ) -> Result<(), StateRefused> {
        dispatch!(self, d => d.field_jacobian(sys, t, u, z, jac))
    }
    fn probes<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[T],
        z: &[T],
    ) -> Result<Probes<T, M>, StateRefused> {
        dispatch!(self, d => d.probes(sys, t, u, z))
    }
    fn probe_support(&self) -> [Range<usize>; 2] {
        dispatch!(self, d => d.probe_support())
    }
}
