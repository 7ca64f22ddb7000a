//! The one interface over both discretisations.
//!
//! A [`Discretisation`] of `ξ ∈ [0, 1]` owns a set of unknowns (point values at collocation
//! points, or cell averages), knows how to integrate, interpolate and reconstruct boundary data
//! from them, and turns a [`ConservationLaw`] into the semi-discrete *residual*
//!
//! ```text
//!     r_k(t, u) = −(∂G/∂ξ)_k          (balance rows:  d(h u_k)/dt = r_k),
//!     r_k(t, u) = boundary condition  (algebraic rows: 0 = r_k),
//! ```
//!
//! with its Jacobian `∂r/∂u` in the storage of [`jacobian_structure`](Discretisation::jacobian_structure).
//! [`MethodOfLines`](crate::MethodOfLines) adds the time dependence of `h` and the state
//! variable, and is generic over this trait: swapping discretisations is changing a type, or,
//! through [`AnyDiscretisation`], a value.

use crate::{Chebyshev, ConservationLaw, FiniteVolume, Side};
use mol_core::{JacobianStructure, Matrix, StateRefused};

/// A spatial discretisation of the unit interval; see the module documentation.
pub trait Discretisation {
    /// Short name, e.g. `"chebyshev"` or `"finite-volume"`.
    fn name(&self) -> &'static str;

    /// Number of unknowns.
    fn len(&self) -> usize;

    /// Whether there are no unknowns (never, for a constructed discretisation).
    fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Location `ξ_k` of each unknown (collocation point or cell centre), increasing.
    fn nodes(&self) -> &[f64];

    /// Quadrature weights: `∫₀¹ u dξ ≈ Σ_k w_k u_k` (Clenshaw–Curtis or cell volumes).
    fn weights(&self) -> &[f64];

    /// The field at an arbitrary `ξ ∈ [0, 1]`.
    fn interpolate(&self, values: &[f64], xi: f64) -> f64;

    /// The field at the end `side`.
    fn boundary_value(&self, values: &[f64], side: Side) -> f64;

    /// `∂u/∂ξ` at the end `side`.
    fn boundary_gradient(&self, values: &[f64], side: Side) -> f64;

    /// Structure of `∂r/∂u` (dense for Chebyshev, tridiagonal for finite volumes).
    fn jacobian_structure(&self) -> JacobianStructure;

    /// Rows of the residual that are algebraic (boundary conditions) for `law`.
    fn algebraic_rows<L: ConservationLaw + ?Sized>(&self, law: &L) -> Vec<usize>;

    /// The residual `r(t, u)` into `out`.
    fn residual<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        t: f64,
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), StateRefused>;

    /// `∂r/∂u` at `(t, u)` into `jac`, which has the storage of
    /// [`jacobian_structure`](Self::jacobian_structure); every stored entry is overwritten.
    fn residual_jacobian<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        t: f64,
        u: &[f64],
        jac: &mut Matrix,
    ) -> Result<(), StateRefused>;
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
    fn jacobian_structure(&self) -> JacobianStructure {
        dispatch!(self, d => d.jacobian_structure())
    }
    fn algebraic_rows<L: ConservationLaw + ?Sized>(&self, law: &L) -> Vec<usize> {
        dispatch!(self, d => d.algebraic_rows(law))
    }
    fn residual<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        t: f64,
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), StateRefused> {
        dispatch!(self, d => d.residual(law, t, u, out))
    }
    fn residual_jacobian<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        t: f64,
        u: &[f64],
        jac: &mut Matrix,
    ) -> Result<(), StateRefused> {
        dispatch!(self, d => d.residual_jacobian(law, t, u, jac))
    }
}
