//! One evaluation's fixed data, shared by both discretisations: the system, the time, the
//! global unknowns and the domain at that time, and the flux formula
//! `F = −D u_ξ / h + A`, `G = F − v u` (differential fields) or `G = F` (algebraic fields).

use crate::{Condition, Domain, Geometry, PdeSystem, Point, Scalar, Side};
use mol_core::StateRefused;
use nalgebra::{SMatrix, SVector};

/// One evaluation's fixed data: the system, the time, the globals and the domain.
pub(crate) struct Frame<'a, T, S, const M: usize> {
    pub(crate) sys: &'a S,
    pub(crate) t: f64,
    pub(crate) z: &'a [T],
    pub(crate) domain: Domain<T>,
    pub(crate) h: T,
    /// `1/h`, so that the fluxes multiply.
    pub(crate) inv_h: T,
    pub(crate) geometry: Geometry,
    /// Whether each field is algebraic (its flux has no map term `−v u`).
    pub(crate) algebraic: [bool; M],
    /// The condition of each field at each end (indexed by [`Side::index`]).
    pub(crate) conditions: [[Condition; M]; 2],
}

impl<'a, T: Scalar, S: PdeSystem<M>, const M: usize> Frame<'a, T, S, M> {
    pub(crate) fn new(sys: &'a S, t: f64, z: &'a [T]) -> Result<Self, StateRefused> {
        let domain = sys.interval(t, z).checked()?;
        Ok(Self {
            sys,
            t,
            z,
            h: domain.width(),
            inv_h: T::one().quotient(domain.width()),
            domain,
            geometry: sys.geometry(),
            algebraic: std::array::from_fn(|a| sys.algebraic(a)),
            conditions: [Side::Left, Side::Right]
                .map(|side| std::array::from_fn(|a| sys.condition(side, a))),
        })
    }

    /// The condition of `field` at `side`.
    pub(crate) fn condition(&self, side: Side, field: usize) -> Condition {
        self.conditions[side.index()][field]
    }

    /// The datum `g(t, z)` of `field` at `side`.
    pub(crate) fn data(&self, side: Side, field: usize) -> T {
        self.sys.boundary_data(side, field, self.t, self.z)
    }

    /// Whether the ends are periodic (validated to hold for every field or none).
    pub(crate) fn periodic(&self) -> bool {
        self.conditions[0][0] == Condition::Periodic
    }

    pub(crate) fn point(&self, x: T, u: SVector<T, M>) -> Point<'_, T, M> {
        Point {
            x,
            t: self.t,
            u,
            z: self.z,
        }
    }

    /// `F = −D u_ξ / h + A` and `G = F − v u` (differential fields) at `(x, u)`.
    pub(crate) fn fluxes(
        &self,
        d: &SMatrix<T, M, M>,
        grad: &SVector<T, M>,
        a: &SVector<T, M>,
        v: T,
        u: &SVector<T, M>,
    ) -> (SVector<T, M>, SVector<T, M>) {
        let f = SVector::<T, M>::from_fn(|i, _| {
            let mut s = d[(i, 0)] * grad[0];
            for j in 1..M {
                s += d[(i, j)] * grad[j];
            }
            -s * self.inv_h + a[i]
        });
        let g = SVector::<T, M>::from_fn(|i, _| {
            if self.algebraic[i] {
                f[i]
            } else {
                f[i] - v * u[i]
            }
        });
        (f, g)
    }
}
