//! The collocation residual of a [`PdeSystem`] and the [`Discretisation`] implementation.
//!
//! With `u_ξ = D u` (`D` the first differentiation matrix on `[0, 1]`, applied field by field)
//! and `F_k`, `G_k` the fluxes at point `k`, dividing the mapped balance
//! `∂_t(w h u) + ∂_ξ(w G) = w h S` (`w = x^k`) by `w` gives at every point
//!
//! ```text
//!     d(h u_k)/dt = −(D G̃)_k − k h F̃_k / x_k + h S_k,
//! ```
//!
//! since `∂_t w / w = k v / x`, `∂_ξ w / w = k h / x` and `G + v u = F`. At the axis `x = 0`
//! (a [`Condition::Symmetry`] end) `F̃ = 0` and `h F̃/x → ∂_ξ F̃`, so the geometric term there is
//! `k (D F̃)_0`. `G̃ = G` and `F̃ = F` except at ends whose flux is *substituted*
//! ([`ChebyshevBoundary::Substituted`]): a flux condition puts the prescribed `G`, a Robin
//! condition `F̃ = (g − α u_b)/β`, the axis zero. Algebraic rows replace the balance rows at the
//! ends: `u_b − g` (Dirichlet), `u_0 − u_N` and `G_0 − G_N` (periodic, left and right), and in the
//! [`ChebyshevBoundary::Algebraic`] treatment `G_b − g` (flux), `α u_b + β F_b − g` (Robin),
//! `G_b` (axis).

use super::{Chebyshev, ChebyshevBoundary};
use crate::frame::Frame;
use crate::law::at;
use crate::{
    Condition, Discretisation, Domain, Geometry, PdeSystem, ProbeKind, Probes, Scalar, Side,
};
use mol_core::{JacobianStructure, Matrix, StateRefused};
use nalgebra::{SMatrix, SVector};
use std::ops::Range;

/// The coefficients of the flux `F = −D u_ξ / h + A` at one point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct NodeCoefficients<T, const M: usize> {
    /// `D`.
    pub(crate) d: SMatrix<T, M, M>,
    /// `A`.
    pub(crate) a: SVector<T, M>,
}

/// The fluxes and source at one point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct NodeValues<T, const M: usize> {
    /// `G` as computed.
    pub(crate) g: SVector<T, M>,
    /// `F` as computed.
    pub(crate) f: SVector<T, M>,
    /// `G̃`, substituted at the ends.
    pub(crate) g_sub: SVector<T, M>,
    /// `F̃`, substituted at the ends.
    pub(crate) f_sub: SVector<T, M>,
    /// `S`.
    pub(crate) s: SVector<T, M>,
}

impl Chebyshev {
    pub(crate) fn boundary_index(&self, side: Side) -> usize {
        match side {
            Side::Left => 0,
            Side::Right => self.degree,
        }
    }

    /// The end at node `k`, if it is one.
    pub(crate) fn end_of(&self, k: usize) -> Option<Side> {
        if k == 0 {
            Some(Side::Left)
        } else if k == self.degree {
            Some(Side::Right)
        } else {
            None
        }
    }

    /// Whether the balance row of a field with `condition` at an end is replaced by an
    /// algebraic row.
    pub(crate) fn is_algebraic(&self, condition: Condition) -> bool {
        match condition {
            Condition::Dirichlet | Condition::Periodic => true,
            Condition::Flux | Condition::Robin { .. } | Condition::Symmetry => {
                self.boundary == ChebyshevBoundary::Algebraic
            }
        }
    }

    /// Whether node `k` is the axis of a radial geometry.
    pub(crate) fn is_axis<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        frame: &Frame<'_, T, S, M>,
        k: usize,
    ) -> bool {
        k == 0
            && frame.geometry != Geometry::Cartesian
            && frame.condition(Side::Left, 0) == Condition::Symmetry
    }

    /// The fluxes and source at node `k` from `u_k` and `(u_ξ)_k`.
    #[inline]
    pub(crate) fn node_values<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        frame: &Frame<'_, T, S, M>,
        k: usize,
        u: &SVector<T, M>,
        grad: &SVector<T, M>,
    ) -> Result<NodeValues<T, M>, StateRefused> {
        let coefficients = self.node_coefficients(frame, k, u)?;
        self.node_values_with(frame, k, u, grad, &coefficients)
    }

    /// The coefficients `D` and `A` at node `k`, which depend on `u_k` but not on `(u_ξ)_k`.
    #[inline]
    pub(crate) fn node_coefficients<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        frame: &Frame<'_, T, S, M>,
        k: usize,
        u: &SVector<T, M>,
    ) -> Result<NodeCoefficients<T, M>, StateRefused> {
        let p = frame.point(frame.domain.x(self.nodes[k]), *u);
        Ok(NodeCoefficients {
            d: frame.sys.diffusion(&p).map_err(|e| at(e, k * M))?,
            a: frame.sys.advection(&p).map_err(|e| at(e, k * M))?,
        })
    }

    /// [`Self::node_values`] with the coefficients at `u_k` given.
    #[inline]
    pub(crate) fn node_values_with<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        frame: &Frame<'_, T, S, M>,
        k: usize,
        u: &SVector<T, M>,
        grad: &SVector<T, M>,
        coefficients: &NodeCoefficients<T, M>,
    ) -> Result<NodeValues<T, M>, StateRefused> {
        let xi = self.nodes[k];
        let p = frame.point(frame.domain.x(xi), *u);
        let v = frame.domain.map_velocity(xi);
        let (f, g) = frame.fluxes(&coefficients.d, grad, &coefficients.a, v, u);
        let ux = SVector::<T, M>::from_fn(|i, _| grad[i].quotient(frame.h));
        let s = frame.sys.source(&p, &ux).map_err(|e| at(e, k * M))?;
        let (mut g_sub, mut f_sub) = (g, f);
        if let Some(side) = self.end_of(k) {
            for i in 0..M {
                let condition = frame.condition(side, i);
                if self.is_algebraic(condition) {
                    continue;
                }
                let moving = if frame.algebraic[i] {
                    T::zero()
                } else {
                    v * u[i]
                };
                match condition {
                    Condition::Flux => {
                        g_sub[i] = frame.data(side, i);
                        f_sub[i] = g_sub[i] + moving;
                    }
                    Condition::Robin { alpha, beta } => {
                        f_sub[i] = (frame.data(side, i) - u[i] * alpha) / beta;
                        g_sub[i] = f_sub[i] - moving;
                    }
                    _ => {
                        g_sub[i] = T::zero();
                        f_sub[i] = T::zero();
                    }
                }
            }
        }
        Ok(NodeValues {
            g,
            f,
            g_sub,
            f_sub,
            s,
        })
    }

    /// `out = D u` field by field (node-major, `M` fields).
    pub(crate) fn differentiate_fields<T: Scalar, const M: usize>(&self, u: &[T], out: &mut [T]) {
        out.iter_mut().for_each(|o| *o = T::zero());
        if M == 1 {
            // Contiguous columns: the loop vectorises.
            for (l, &ul) in u.iter().enumerate() {
                for (o, &d) in out.iter_mut().zip(self.d1.col_as_slice(l)) {
                    *o += ul * d;
                }
            }
            return;
        }
        for (l, ul) in u.chunks_exact(M).enumerate() {
            for (k, o) in out.chunks_exact_mut(M).zip(self.d1.col_as_slice(l)) {
                for a in 0..M {
                    k[a] += ul[a] * *o;
                }
            }
        }
    }

    /// The algebraic row of `field` at `side` (for an end whose row is algebraic).
    #[allow(clippy::too_many_arguments)]
    fn boundary_row<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        frame: &Frame<'_, T, S, M>,
        side: Side,
        field: usize,
        u: &[T],
        ends: &[NodeValues<T, M>; 2],
    ) -> T {
        let b = self.boundary_index(side);
        let ub = u[b * M + field];
        let values = &ends[side.index()];
        match frame.condition(side, field) {
            Condition::Dirichlet => ub - frame.data(side, field),
            Condition::Periodic => match side {
                Side::Left => u[field] - u[self.degree * M + field],
                Side::Right => ends[0].g[field] - ends[1].g[field],
            },
            Condition::Flux => values.g[field] - frame.data(side, field),
            Condition::Robin { alpha, beta } => {
                ub * alpha + values.f[field] * beta - frame.data(side, field)
            }
            Condition::Symmetry => values.g[field],
        }
    }

    /// The residual; see the module documentation.
    fn residual_in<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        frame: &Frame<'_, T, S, M>,
        u: &[T],
        out: &mut [T],
    ) -> Result<(), StateRefused> {
        let n = self.len();
        T::with_work_pool(|pool| {
            let [grad, g_sub, f_sub, dg] = &mut pool.vectors;
            for v in [&mut *grad, &mut *g_sub, &mut *f_sub, &mut *dg] {
                v.resize(n * M, T::zero());
            }
            self.differentiate_fields::<T, M>(u, grad);
            let mut ends = [None, None];
            for k in 0..n {
                let uk = SVector::<T, M>::from_fn(|a, _| u[k * M + a]);
                let gk = SVector::<T, M>::from_fn(|a, _| grad[k * M + a]);
                let values = self.node_values(frame, k, &uk, &gk)?;
                for a in 0..M {
                    g_sub[k * M + a] = values.g_sub[a];
                    f_sub[k * M + a] = values.f_sub[a];
                    out[k * M + a] = values.s[a] * frame.h;
                }
                if let Some(side) = self.end_of(k) {
                    ends[side.index()] = Some(values);
                }
            }
            self.differentiate_fields::<T, M>(g_sub, dg);
            let kg = f64::from(frame.geometry.exponent());
            let axis = self.is_axis(frame, 0);
            for k in 0..n {
                for a in 0..M {
                    let mut r = -dg[k * M + a];
                    if kg > 0.0 {
                        r -= if axis && k == 0 {
                            let dfa = (0..n)
                                .fold(T::zero(), |s, l| s + f_sub[l * M + a] * self.d1[(0, l)]);
                            dfa * kg
                        } else {
                            (frame.h * f_sub[k * M + a] * kg)
                                .quotient(frame.domain.x(self.nodes[k]))
                        };
                    }
                    out[k * M + a] = r + out[k * M + a];
                }
            }
            let [Some(left), Some(right)] = ends else {
                return Ok(());
            };
            let ends = [left, right];
            for side in Side::BOTH {
                let b = self.boundary_index(side);
                for a in 0..M {
                    if self.is_algebraic(frame.condition(side, a)) {
                        out[b * M + a] = self.boundary_row(frame, side, a, u, &ends);
                    }
                }
            }
            Ok(())
        })
    }
}

impl Discretisation for Chebyshev {
    fn name(&self) -> &'static str {
        "chebyshev"
    }

    fn len(&self) -> usize {
        self.degree + 1
    }

    fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    fn weights(&self) -> &[f64] {
        &self.weights
    }

    fn interpolate(&self, values: &[f64], xi: f64) -> f64 {
        self.interpolate_at(values, xi)
    }

    fn boundary_value(&self, values: &[f64], side: Side) -> f64 {
        values[self.boundary_index(side)]
    }

    fn boundary_gradient(&self, values: &[f64], side: Side) -> f64 {
        let b = self.boundary_index(side);
        (0..values.len()).map(|k| self.d1[(b, k)] * values[k]).sum()
    }

    fn field_structure(&self, _fields: usize, _periodic: bool) -> JacobianStructure {
        JacobianStructure::Dense
    }

    fn algebraic_rows<S: PdeSystem<M>, const M: usize>(&self, sys: &S) -> Vec<usize> {
        let mut rows = Vec::new();
        for side in Side::BOTH {
            for a in 0..M {
                if self.is_algebraic(sys.condition(side, a)) {
                    rows.push(self.boundary_index(side) * M + a);
                }
            }
        }
        rows.sort_unstable();
        rows
    }

    fn metric<T: Scalar>(&self, _geometry: Geometry, domain: &Domain<T>, _k: usize) -> (T, T) {
        (domain.width(), domain.width_rate())
    }

    fn uniform_metric(&self, _geometry: Geometry) -> bool {
        true
    }

    fn integration_weight<T: Scalar>(&self, geometry: Geometry, domain: &Domain<T>, k: usize) -> T {
        geometry.weight(domain.x(self.nodes[k])) * domain.width() * self.weights[k]
    }

    fn initial_values<const M: usize>(
        &self,
        _geometry: Geometry,
        domain: &Domain,
        u0: &dyn Fn(f64) -> [f64; M],
    ) -> Vec<f64> {
        self.nodes.iter().flat_map(|&xi| u0(domain.x(xi))).collect()
    }

    fn field_residual<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[T],
        z: &[T],
        out: &mut [T],
    ) -> Result<(), StateRefused> {
        let frame = Frame::new(sys, t, z)?;
        self.residual_in(&frame, u, out)
    }

    fn field_jacobian<S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[f64],
        z: &[f64],
        jac: &mut Matrix,
    ) -> Result<(), StateRefused> {
        super::jacobian::assemble(self, sys, t, u, z, jac)
    }

    fn probes<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[T],
        z: &[T],
    ) -> Result<Probes<T, M>, StateRefused> {
        let frame = Frame::new(sys, t, z)?;
        let n = self.len();
        let mut probes = Probes::zero();
        for side in Side::BOTH {
            let b = self.boundary_index(side);
            let ub = SVector::<T, M>::from_fn(|a, _| u[b * M + a]);
            let grad = SVector::<T, M>::from_fn(|a, _| {
                (0..n).fold(T::zero(), |s, l| s + u[l * M + a] * self.d1[(b, l)])
            });
            let values = self.node_values(&frame, b, &ub, &grad)?;
            for a in 0..M {
                probes.set(ProbeKind::Value, side, a, ub[a]);
                probes.set(ProbeKind::Gradient, side, a, grad[a].quotient(frame.h));
                probes.set(ProbeKind::Flux, side, a, values.f[a]);
            }
        }
        for a in 0..M {
            let total = (0..n).fold(T::zero(), |s, k| {
                s + u[k * M + a] * self.integration_weight(frame.geometry, &frame.domain, k)
            });
            probes.set_integral(a, total);
        }
        Ok(probes)
    }

    fn probe_support(&self) -> [Range<usize>; 2] {
        [0..self.len(), 0..self.len()]
    }
}
