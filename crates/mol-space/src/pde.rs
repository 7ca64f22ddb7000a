//! Systems of 1D PDEs with sources, boundary conditions of every usual kind, radial geometry,
//! algebraic fields and global unknowns.
//!
//! A [`PdeSystem<M>`] describes `M` fields `u(x, t) ∈ ℝᴹ` on `a(t) ≤ x ≤ b(t)`:
//!
//! ```text
//!     ∂u/∂t + x^{−k} ∂(x^k F)/∂x = S(x, t, u, u_x),      F = −D(x, t, u) u_x + A(x, t, u),
//! ```
//!
//! with an `M × M` diffusion matrix `D` (cross-diffusion allowed), an advective flux `A` and a
//! source `S`, `k` = 0, 1, 2 for slabs, cylinders and spheres ([`Geometry`]). A field declared
//! [`algebraic`](PdeSystem::algebraic) has no time derivative: `0 = S − x^{−k}∂(x^k F)/∂x` at
//! every point (with `D = A = 0`, a pointwise constraint `0 = S(x, t, u, u_x)`). Each field has
//! a [`Condition`] at each end. Global unknowns `z(t) ∈ ℝᴳ` obey their own equations,
//! `ż_j = Z_j` or `0 = Z_j`, with `Z_j(t, z, probes)` a function of boundary values, gradients,
//! fluxes and integrals of the fields ([`Probes`]); the coefficients, the boundary data and the
//! domain's ends may all depend on `z`. A moving end fixed by a condition (a Stefan front) is a
//! global unknown `s` with `ṡ = w`, its velocity `w` an algebraic global `0 = w − V(probes)`,
//! so that the domain's velocity is a function of `z` alone.
//!
//! Every function is generic over [`Scalar`]: the layer evaluates it with `f64` values and with
//! dual numbers, which give the analytic Jacobian by automatic differentiation; a closed-form
//! derivative enters through [`lift`](crate::lift). Functions may refuse a state
//! ([`StateRefused`]); the layer relabels the refusal with the state component where it
//! happened.
//!
//! In the mapped coordinate `ξ = (x − a)/h`, with `v` the map velocity ([`Domain`]) and
//! `w = x^k`, the balance is `∂_t(w h u)|_ξ + ∂_ξ(w G) = w h S` with the flux through a point
//! moving with the map `G = F − v u` (algebraic fields: `G = F`). At the ends `G` is the flux
//! through the moving boundary, which a [`Condition::Flux`] prescribes.
//!
//! A two-field reaction–diffusion system (the Brusselator of Hairer & Wanner II, §IV.1), on
//! finite volumes; changing `FiniteVolume::uniform(200)` to `Chebyshev::new(48)` swaps the
//! discretisation:
//!
//! ```
//! use mol_core::{OdeSystem, StateRefused};
//! use mol_space::{Condition, FiniteVolume, MethodOfLines, PdeSystem, Point, Scalar, Side};
//! use mol_space::{SMatrix, SVector};
//!
//! struct Brusselator;
//! impl PdeSystem<2> for Brusselator {
//!     fn diffusion<T: Scalar>(&self, _p: &Point<'_, T, 2>) -> Result<SMatrix<T, 2, 2>, StateRefused> {
//!         Ok(SMatrix::from_diagonal_element(T::from(0.02)))
//!     }
//!     fn source<T: Scalar>(&self, p: &Point<'_, T, 2>, _ux: &SVector<T, 2>)
//!         -> Result<SVector<T, 2>, StateRefused> {
//!         let (u, v) = (p.u[0], p.u[1]);
//!         Ok(SVector::from([u * u * v - u * 4.0 + 1.0, u * 3.0 - u * u * v]))
//!     }
//!     fn condition(&self, _side: Side, _field: usize) -> Condition { Condition::Dirichlet }
//!     fn boundary_data<T: Scalar>(&self, _side: Side, field: usize, _t: f64, _z: &[T]) -> T {
//!         T::from([1.0, 3.0][field])
//!     }
//! }
//! let sys = MethodOfLines::new(Brusselator, FiniteVolume::uniform(200).unwrap());
//! let y0 = sys.initial_state(0.0, |x| [1.0 + (2.0 * std::f64::consts::PI * x).sin(), 3.0]).unwrap();
//! let report = mol_space::check_jacobian(&sys, 0.0, &y0).unwrap().unwrap();
//! assert!(report.relative_error < 1e-6); // the Jacobian came from automatic differentiation
//! # let mut f = vec![0.0; sys.dim()];
//! # sys.rhs(0.0, &y0, &mut f).unwrap();
//! ```

use crate::{Domain, Scalar, Side};
use mol_core::StateRefused;
use nalgebra::{SMatrix, SVector};

/// The local state a coefficient is evaluated at.
#[derive(Debug, Clone, Copy)]
pub struct Point<'a, T, const M: usize> {
    /// Physical position `x`.
    pub x: T,
    /// Time.
    pub t: f64,
    /// The fields `u`.
    pub u: SVector<T, M>,
    /// The global unknowns `z`.
    pub z: &'a [T],
}

/// The condition on one field at one end.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Condition {
    /// `u = g(t, z)`.
    Dirichlet,
    /// The flux through the (moving) end is `g(t, z)`, positive towards increasing `x`: `G` for
    /// a differential field, `F` for an algebraic one.
    Flux,
    /// `α u + β F = g(t, z)`, `β ≠ 0` (`β = 0` is a Dirichlet condition).
    Robin {
        /// `α`.
        alpha: f64,
        /// `β`.
        beta: f64,
    },
    /// `u(a) = u(b)` and equal fluxes; must be set at both ends of every field, on a fixed
    /// domain.
    Periodic,
    /// The axis `x = 0` of a cylinder or sphere (`k ≥ 1`): zero flux, and for collocation the
    /// limit `x^{−k}∂(x^k F)/∂x → (k + 1) ∂F/∂x` there. Left end only, with `a ≡ 0`.
    Symmetry,
}

/// The coordinate system: the exponent `k` of `x^{−k} ∂(x^k F)/∂x`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Geometry {
    /// `k = 0`: a slab.
    #[default]
    Cartesian,
    /// `k = 1`: a cylinder, `x` the radius.
    Cylindrical,
    /// `k = 2`: a sphere, `x` the radius.
    Spherical,
}

impl Geometry {
    /// The exponent `k`.
    pub fn exponent(self) -> i32 {
        match self {
            Geometry::Cartesian => 0,
            Geometry::Cylindrical => 1,
            Geometry::Spherical => 2,
        }
    }

    /// The weight `x^k`.
    pub fn weight<T: Scalar>(self, x: T) -> T {
        match self {
            Geometry::Cartesian => T::one(),
            Geometry::Cylindrical => x,
            Geometry::Spherical => x * x,
        }
    }

    /// `∫ x^k dx` from `lo` to `hi`, `(hi^{k+1} − lo^{k+1})/(k + 1)`.
    pub fn volume<T: Scalar>(self, lo: T, hi: T) -> T {
        match self {
            Geometry::Cartesian => hi - lo,
            Geometry::Cylindrical => (hi * hi - lo * lo) * 0.5,
            Geometry::Spherical => (hi * hi * hi - lo * lo * lo) * (1.0 / 3.0),
        }
    }
}

/// Which measurement of the fields a [`Probes`] entry is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ProbeKind {
    /// `u` at an end.
    Value,
    /// `∂u/∂x` at an end.
    Gradient,
    /// `F` at an end.
    Flux,
}

/// Measurements of the fields that global equations may use: at each end the value, the
/// gradient `∂u/∂x` and the flux `F` of each field, and each field's integral
/// `∫_a^b x^k u dx`, as the discretisation reconstructs them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Probes<T, const M: usize> {
    ends: [[[T; M]; 3]; 2],
    integrals: [T; M],
}

impl<T: Scalar, const M: usize> Probes<T, M> {
    /// All zero.
    pub fn zero() -> Self {
        Self {
            ends: [[[T::zero(); M]; 3]; 2],
            integrals: [T::zero(); M],
        }
    }

    /// Number of entries, `7 M`.
    pub const LEN: usize = 7 * M;

    /// The measurement `kind` of `field` at `side`.
    pub fn at(&self, kind: ProbeKind, side: Side, field: usize) -> T {
        self.ends[side.index()][kind as usize][field]
    }

    /// `u` of `field` at `side`.
    pub fn value(&self, side: Side, field: usize) -> T {
        self.at(ProbeKind::Value, side, field)
    }

    /// `∂u/∂x` of `field` at `side`.
    pub fn gradient(&self, side: Side, field: usize) -> T {
        self.at(ProbeKind::Gradient, side, field)
    }

    /// The flux `F = −D u_x + A` of `field` at `side`.
    pub fn flux(&self, side: Side, field: usize) -> T {
        self.at(ProbeKind::Flux, side, field)
    }

    /// `∫_a^b x^k u dx` of `field`.
    pub fn integral(&self, field: usize) -> T {
        self.integrals[field]
    }

    /// Sets the measurement `kind` of `field` at `side`.
    pub fn set(&mut self, kind: ProbeKind, side: Side, field: usize, value: T) {
        self.ends[side.index()][kind as usize][field] = value;
    }

    /// Sets the integral of `field`.
    pub fn set_integral(&mut self, field: usize, value: T) {
        self.integrals[field] = value;
    }

    /// The entries in a fixed order (ends, kinds, fields; then the integrals).
    pub(crate) fn entries_mut(&mut self) -> impl Iterator<Item = &mut T> {
        self.ends
            .iter_mut()
            .flat_map(|e| e.iter_mut().flat_map(|k| k.iter_mut()))
            .chain(self.integrals.iter_mut())
    }

    /// The entries in the order of [`entries_mut`](Self::entries_mut).
    pub(crate) fn entries(&self) -> impl Iterator<Item = &T> {
        self.ends
            .iter()
            .flat_map(|e| e.iter().flat_map(|k| k.iter()))
            .chain(self.integrals.iter())
    }

    /// The position of the integral of `field` in [`entries`](Self::entries).
    pub(crate) fn integral_index(field: usize) -> usize {
        6 * M + field
    }
}

/// A system of `M` PDEs on a possibly moving interval; see the module documentation. Only
/// [`diffusion`](Self::diffusion) and [`condition`](Self::condition) are required.
pub trait PdeSystem<const M: usize> {
    /// The diffusion matrix `D(x, t, u, z)`.
    fn diffusion<T: Scalar>(&self, p: &Point<'_, T, M>) -> Result<SMatrix<T, M, M>, StateRefused>;

    /// The advective flux `A(x, t, u, z)` (zero unless overridden).
    fn advection<T: Scalar>(&self, _p: &Point<'_, T, M>) -> Result<SVector<T, M>, StateRefused> {
        Ok(SVector::zeros())
    }

    /// The potential form of the diffusive flux, field by field: a potential `ψ(x, t, u, z)`
    /// and a mobility `K(x, t, u, z) > 0` with `(D u_x)_a = K_a ∂ψ_a/∂x` where the coefficients
    /// are smooth (so `D_ab = K_a ∂ψ_a/∂u_b`), returned as `(ψ, K)`. It is what stays
    /// continuous across a material interface where `D` and `u` jump (the flux and `ψ`), and
    /// finite volumes use it on the faces declared interfaces
    /// ([`FiniteVolume::with_interfaces`](crate::FiniteVolume::with_interfaces)): the
    /// two-point flux `−(ψ_R − ψ_L)/(d_L/K_L + d_R/K_R)`. `None` (the default): the system has
    /// no potential form, and interface faces are ordinary faces.
    #[allow(clippy::type_complexity)]
    fn potential<T: Scalar>(
        &self,
        _p: &Point<'_, T, M>,
    ) -> Result<Option<(SVector<T, M>, SVector<T, M>)>, StateRefused> {
        Ok(None)
    }

    /// The source `S(x, t, u, u_x, z)`, `ux = ∂u/∂x` (zero unless overridden).
    fn source<T: Scalar>(
        &self,
        _p: &Point<'_, T, M>,
        _ux: &SVector<T, M>,
    ) -> Result<SVector<T, M>, StateRefused> {
        Ok(SVector::zeros())
    }

    /// The condition on `field` at `side`; must not change with time.
    fn condition(&self, side: Side, field: usize) -> Condition;

    /// The datum `g(t, z)` of the condition on `field` at `side` (zero unless overridden;
    /// unused for periodic and symmetry conditions).
    fn boundary_data<T: Scalar>(&self, _side: Side, _field: usize, _t: f64, _z: &[T]) -> T {
        T::zero()
    }

    /// The coordinate system (Cartesian unless overridden).
    fn geometry(&self) -> Geometry {
        Geometry::Cartesian
    }

    /// The physical domain at time `t` (the fixed unit interval unless overridden).
    fn interval<T: Scalar>(&self, _t: f64, _z: &[T]) -> Domain<T> {
        Domain::fixed(T::zero(), T::one())
    }

    /// Whether `field` is algebraic (no time derivative); `false` unless overridden.
    fn algebraic(&self, _field: usize) -> bool {
        false
    }

    /// The number `G` of global unknowns (none unless overridden).
    fn globals(&self) -> usize {
        0
    }

    /// Whether global `j` is algebraic (`0 = Z_j`) rather than an ODE (`ż_j = Z_j`).
    fn algebraic_global(&self, _j: usize) -> bool {
        false
    }

    /// `Z_j(t, z, probes)`.
    fn global_equation<T: Scalar>(
        &self,
        _j: usize,
        _t: f64,
        _z: &[T],
        _probes: &Probes<T, M>,
    ) -> Result<T, StateRefused> {
        Ok(T::zero())
    }
}
