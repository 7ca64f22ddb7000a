//! The finite-volume residual of a [`PdeSystem`] and the [`Discretisation`] implementation; the
//! formulas are in the [module documentation](super).
//!
//! The residual streams over the cells from left to right: the face between cells `i` and
//! `i + 1` is computed once, used as the right face of `i` and kept as the left face of
//! `i + 1`, and each cell's diffusion matrix is evaluated once. Nothing is allocated.

use super::faces::Face;
use super::{jacobian, reconstruct, FiniteVolume};
use crate::frame::Frame;
use crate::law::at;
use crate::{
    Condition, Discretisation, Domain, Geometry, PdeSystem, ProbeKind, Probes, Scalar, Side,
};
use mol_core::{JacobianStructure, Matrix, SparsityPattern, StateRefused};
use nalgebra::{SMatrix, SVector};
use std::ops::Range;

/// Where the cells' diffusion matrices come from: the system itself, or (for the Jacobian's
/// dual-number passes) values computed once per evaluation.
pub(crate) trait CellDiffusion<T: Scalar, const M: usize> {
    /// `D` of cell `i` at `(x, u)`.
    fn at<S: PdeSystem<M>>(
        &mut self,
        frame: &Frame<'_, T, S, M>,
        i: usize,
        x: T,
        u: &SVector<T, M>,
    ) -> Result<SMatrix<T, M, M>, StateRefused>;
}

/// `D` from the system.
pub(crate) struct Direct;

impl<T: Scalar, const M: usize> CellDiffusion<T, M> for Direct {
    fn at<S: PdeSystem<M>>(
        &mut self,
        frame: &Frame<'_, T, S, M>,
        i: usize,
        x: T,
        u: &SVector<T, M>,
    ) -> Result<SMatrix<T, M, M>, StateRefused> {
        frame
            .sys
            .diffusion(&frame.point(x, *u))
            .map_err(|e| at(e, i * M))
    }
}

/// The three-point Gauss–Legendre rule on `[−1, 1]`, nodes `0, ±√(3/5)`, weights `8/9, 5/9`
/// (exact for degree 5; Abramowitz & Stegun, *Handbook of Mathematical Functions*, 25.4.29).
const GAUSS3: [(f64, f64); 3] = [
    (-0.774_596_669_241_483_4, 5.0 / 9.0),
    (0.0, 8.0 / 9.0),
    (0.774_596_669_241_483_4, 5.0 / 9.0),
];

impl FiniteVolume {
    /// The residual with the cells' `D` from `diffusion`.
    pub(crate) fn residual_with<
        T: Scalar,
        S: PdeSystem<M>,
        C: CellDiffusion<T, M>,
        const M: usize,
    >(
        &self,
        frame: &Frame<'_, T, S, M>,
        u: &[T],
        diffusion: &mut C,
        out: &mut [T],
    ) -> Result<(), StateRefused> {
        let n = self.grid.cells();
        let c = self.grid.centres();
        let f = self.grid.faces();
        let inv_vol = &self.stencil.inverse_volumes;
        let cell = |i: usize| SVector::<T, M>::from_fn(|a, _| u[i * M + a]);
        let x = |xi: f64| frame.domain.x(xi);
        let mut ui = cell(0);
        let mut di = diffusion.at(frame, 0, x(c[0]), &ui)?;
        let periodic = if frame.periodic() {
            let ul = cell(n - 1);
            let dl = diffusion.at(frame, n - 1, x(c[n - 1]), &ul)?;
            let gap = &self.stencil.wrap;
            Some(self.interior_face(frame, 0.0, gap, (&ul, &ui), (&dl, &di), (n - 1) * M)?)
        } else {
            None
        };
        let mut left = match periodic {
            Some(face) => face,
            None => self.boundary_face(frame, u, Side::Left)?,
        };
        let weight = |xi: f64| frame.geometry.weight(x(xi));
        let mut wl = weight(0.0);
        let mut interfaces = self.interfaces.iter().copied();
        let mut interface = interfaces.next().unwrap_or(usize::MAX);
        for i in 0..n {
            let (right, next): (Face<T, M>, _) = if i + 1 < n {
                let un = cell(i + 1);
                let dn = diffusion.at(frame, i + 1, x(c[i + 1]), &un)?;
                let gap = &self.stencil.gaps[i];
                let face = if i == interface {
                    interface = interfaces.next().unwrap_or(usize::MAX);
                    let centres = (x(c[i]), x(c[i + 1]));
                    self.interface_face(frame, f[i + 1], gap, centres, (&ui, &un), (&di, &dn), i)?
                } else {
                    self.interior_face(frame, f[i + 1], gap, (&ui, &un), (&di, &dn), i * M)?
                };
                (face, Some((un, dn)))
            } else {
                match periodic {
                    Some(face) => (face, None),
                    None => (self.boundary_face(frame, u, Side::Right)?, None),
                }
            };
            let wr = weight(f[i + 1]);
            let grad =
                SVector::<T, M>::from_fn(|a, _| (left.grad[a] + right.grad[a]) * 0.5 * frame.inv_h);
            let s = frame
                .sys
                .source(&frame.point(x(c[i]), ui), &grad)
                .map_err(|e| at(e, i * M))?;
            let (mu, _) = self.metric(frame.geometry, &frame.domain, i);
            for a in 0..M {
                let div = if frame.geometry == Geometry::Cartesian {
                    right.flux[a] - left.flux[a]
                } else {
                    right.flux[a] * wr - left.flux[a] * wl
                };
                out[i * M + a] = -div * inv_vol[i] + mu * s[a];
            }
            left = right;
            wl = wr;
            if let Some((un, dn)) = next {
                ui = un;
                di = dn;
            }
        }
        Ok(())
    }

    /// The physical end positions `x_{i∓1/2}` of cell `i`.
    fn cell_ends<T: Scalar>(&self, domain: &Domain<T>, i: usize) -> (T, T) {
        let f = self.grid.faces();
        (domain.x(f[i]), domain.x(f[i + 1]))
    }
}

impl Discretisation for FiniteVolume {
    fn name(&self) -> &'static str {
        "finite-volume"
    }

    fn len(&self) -> usize {
        self.grid.cells()
    }

    fn nodes(&self) -> &[f64] {
        self.grid.centres()
    }

    fn weights(&self) -> &[f64] {
        self.grid.volumes()
    }

    fn interpolate(&self, values: &[f64], xi: f64) -> f64 {
        reconstruct::interpolate(&self.grid, values, xi)
    }

    fn boundary_value(&self, values: &[f64], side: Side) -> f64 {
        reconstruct::boundary_value_and_gradient(&self.grid, values, side).0
    }

    fn boundary_gradient(&self, values: &[f64], side: Side) -> f64 {
        reconstruct::boundary_value_and_gradient(&self.grid, values, side).1
    }

    fn flux_end_value(&self, values: &[f64], side: Side) -> f64 {
        reconstruct::flux_end_value(&self.grid, values, side)
    }

    fn field_structure(&self, fields: usize, periodic: bool) -> JacobianStructure {
        let m = fields;
        let n = self.grid.cells();
        if !periodic {
            return JacobianStructure::Banded {
                lower: 2 * m - 1,
                upper: 2 * m - 1,
            };
        }
        let mut entries = Vec::with_capacity(3 * n * m * m);
        for i in 0..n {
            for j in [(i + n - 1) % n, i, (i + 1) % n] {
                for a in 0..m {
                    for b in 0..m {
                        entries.push((i * m + a, j * m + b));
                    }
                }
            }
        }
        // The positions are in range by construction.
        match SparsityPattern::from_entries(n * m, &entries) {
            Ok(p) => JacobianStructure::Sparse(p),
            Err(_) => JacobianStructure::Dense,
        }
    }

    fn algebraic_rows<S: PdeSystem<M>, const M: usize>(&self, _sys: &S) -> Vec<usize> {
        Vec::new()
    }

    fn metric<T: Scalar>(&self, geometry: Geometry, domain: &Domain<T>, k: usize) -> (T, T) {
        if geometry == Geometry::Cartesian {
            return (domain.width(), domain.width_rate());
        }
        let f = self.grid.faces();
        let (lo, hi) = self.cell_ends(domain, k);
        let v = self.grid.volumes()[k];
        let rate = geometry.weight(hi) * domain.map_velocity(f[k + 1])
            - geometry.weight(lo) * domain.map_velocity(f[k]);
        (geometry.volume(lo, hi) / v, rate / v)
    }

    fn uniform_metric(&self, geometry: Geometry) -> bool {
        geometry == Geometry::Cartesian
    }

    fn integration_weight<T: Scalar>(&self, geometry: Geometry, domain: &Domain<T>, k: usize) -> T {
        if geometry == Geometry::Cartesian {
            return domain.width() * self.grid.volumes()[k];
        }
        let (lo, hi) = self.cell_ends(domain, k);
        geometry.volume(lo, hi)
    }

    fn initial_values<const M: usize>(
        &self,
        geometry: Geometry,
        domain: &Domain,
        u0: &dyn Fn(f64) -> [f64; M],
    ) -> Vec<f64> {
        let n = self.grid.cells();
        let mut out = Vec::with_capacity(n * M);
        for i in 0..n {
            // Cell average ∫ x^k u0 dx / ∫ x^k dx by three-point Gauss–Legendre.
            let (lo, hi) = self.cell_ends(domain, i);
            let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
            let mut sum = [0.0; M];
            let mut weight = 0.0;
            for (s, w) in GAUSS3 {
                let x = mid + half * s;
                let wk = w * geometry.weight(x);
                let v = u0(x);
                for a in 0..M {
                    sum[a] += wk * v[a];
                }
                weight += wk;
            }
            out.extend(sum.iter().map(|s| s / weight));
        }
        out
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
        self.residual_with(&frame, u, &mut Direct, out)
    }

    fn field_jacobian<S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[f64],
        z: &[f64],
        jac: &mut Matrix,
    ) -> Result<(), StateRefused> {
        jacobian::coloured(self, sys, t, u, z, jac)
    }

    fn probes<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        sys: &S,
        t: f64,
        u: &[T],
        z: &[T],
    ) -> Result<Probes<T, M>, StateRefused> {
        let frame = Frame::new(sys, t, z)?;
        let n = self.grid.cells();
        let mut probes = Probes::zero();
        let periodic = if frame.periodic() {
            let c = self.grid.centres();
            let cell = |i: usize| SVector::<T, M>::from_fn(|a, _| u[i * M + a]);
            let (ul, ur) = (cell(n - 1), cell(0));
            let x = |i: usize| frame.domain.x(c[i]);
            let dl = Direct.at(&frame, n - 1, x(n - 1), &ul)?;
            let dr = Direct.at(&frame, 0, x(0), &ur)?;
            let gap = &self.stencil.wrap;
            Some(self.interior_face(&frame, 0.0, gap, (&ul, &ur), (&dl, &dr), (n - 1) * M)?)
        } else {
            None
        };
        for side in Side::BOTH {
            let face = match periodic {
                Some(face) => face,
                None => self.boundary_face(&frame, u, side)?,
            };
            let (cells, vw, gw) = self.end_weights[side.index()];
            let v = frame.domain.map_velocity(side.index() as f64);
            for a in 0..M {
                let reconstructed = matches!(
                    sys.condition(side, a),
                    Condition::Flux | Condition::Symmetry
                );
                let (value, grad, flux) = if reconstructed {
                    let value = (0..3).fold(T::zero(), |s, k| s + u[cells[k] * M + a] * vw[k]);
                    let grad = (0..3).fold(T::zero(), |s, k| s + u[cells[k] * M + a] * gw[k]);
                    let flux = if frame.algebraic[a] {
                        face.flux[a]
                    } else {
                        face.flux[a] + v * value
                    };
                    (value, grad, flux)
                } else {
                    (face.value[a], face.grad[a], face.physical[a])
                };
                probes.set(ProbeKind::Value, side, a, value);
                probes.set(ProbeKind::Gradient, side, a, grad.quotient(frame.h));
                probes.set(ProbeKind::Flux, side, a, flux);
            }
        }
        for a in 0..M {
            let total = (0..n).fold(T::zero(), |s, i| {
                s + u[i * M + a] * self.integration_weight(frame.geometry, &frame.domain, i)
            });
            probes.set_integral(a, total);
        }
        Ok(probes)
    }

    fn probe_support(&self) -> [Range<usize>; 2] {
        let n = self.grid.cells();
        [0..3, n - 3..n]
    }
}
