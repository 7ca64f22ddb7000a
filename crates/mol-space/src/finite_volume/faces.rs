//! The finite-volume face fluxes of a [`PdeSystem`], generic over the [`Scalar`]; the formulas
//! are in the [module documentation](super).
//!
//! Each face yields the flux `G` through it, the ξ-gradient there, the face value and the
//! physical flux `F` (for the probes). A boundary face with a Robin condition needs the boundary
//! value `u_b`, defined implicitly by `α u_b + β F(u_b, u_ξ(u_b)) = g`; it is found by Newton's
//! method on the real parts (the `M × M` Jacobian by dual numbers, solved with nalgebra's LU),
//! followed by one Newton step in the evaluation's scalar, which carries the exact derivative
//! `∂u_b/∂(ū_0, ū_1, z) = −R_y⁻¹ R_{(ū, z)}` (the implicit function theorem).

use super::{FaceMean, FiniteVolume};
use crate::frame::Frame;
use crate::law::at;
use crate::scalar::seeded;
use crate::{Condition, PdeSystem, Scalar, Side};
use mol_core::StateRefused;
use nalgebra::{SMatrix, SVector};
use num_dual::Dual64;

const ROBIN_ITERATIONS: usize = 25;

/// What a face contributes: the flux through it and the data around it.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Face<T, const M: usize> {
    /// `G`, the flux through the (moving) face.
    pub(crate) flux: SVector<T, M>,
    /// `∂u/∂ξ`.
    pub(crate) grad: SVector<T, M>,
    /// `u` at the face.
    pub(crate) value: SVector<T, M>,
    /// The physical flux `F`.
    pub(crate) physical: SVector<T, M>,
}

/// The geometry of an interior face: the distances `d_L`, `d_R` of the two centres from it,
/// and, computed once with the grid so that a residual only multiplies, `1/Δ` and the
/// interpolation weights `d_R/Δ`, `d_L/Δ` of the left and right cell (`Δ = d_L + d_R`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Gap {
    dl: f64,
    dr: f64,
    inverse: f64,
    left: f64,
    right: f64,
}

impl Gap {
    /// The face `dl` from the left centre and `dr` from the right one.
    pub(crate) fn new(dl: f64, dr: f64) -> Self {
        let del = dl + dr;
        Self {
            dl,
            dr,
            inverse: 1.0 / del,
            left: dr / del,
            right: dl / del,
        }
    }

    /// `(u_R − u_L)/Δ`.
    fn gradient<T: Scalar>(&self, ul: T, ur: T) -> T {
        (ur - ul) * self.inverse
    }

    /// `(d_R u_L + d_L u_R)/Δ`.
    fn mean<T: Scalar>(&self, ul: T, ur: T) -> T {
        ul * self.left + ur * self.right
    }
}

/// `D_f` from the cell matrices across `gap`: the distance-weighted arithmetic mean, or the
/// harmonic mean of the diagonal entries (arithmetic off it).
fn face_matrix<T: Scalar, const M: usize>(
    mean: FaceMean,
    gap: &Gap,
    left: &SMatrix<T, M, M>,
    right: &SMatrix<T, M, M>,
) -> SMatrix<T, M, M> {
    SMatrix::from_fn(|i, j| {
        let (l, r) = (left[(i, j)], right[(i, j)]);
        if mean == FaceMean::Harmonic && i == j {
            let den = r * gap.dl + l * gap.dr;
            if den.re() == 0.0 {
                T::zero()
            } else {
                l * (gap.dl + gap.dr) * r / den
            }
        } else {
            gap.mean(l, r)
        }
    })
}

impl FiniteVolume {
    /// The face between cells `l` and `r` (values `ul`, `ur`, diffusion matrices `dml`, `dmr`)
    /// at `xi`, across `gap`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn interior_face<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        frame: &Frame<'_, T, S, M>,
        xi: f64,
        gap: &Gap,
        (ul, ur): (&SVector<T, M>, &SVector<T, M>),
        (dml, dmr): (&SMatrix<T, M, M>, &SMatrix<T, M, M>),
        index: usize,
    ) -> Result<Face<T, M>, StateRefused> {
        let grad = SVector::<T, M>::from_fn(|a, _| gap.gradient(ul[a], ur[a]));
        let value = SVector::<T, M>::from_fn(|a, _| gap.mean(ul[a], ur[a]));
        let d = face_matrix(self.mean, gap, dml, dmr);
        let x = frame.domain.x(xi);
        let a = frame
            .sys
            .advection(&frame.point(x, value))
            .map_err(|e| at(e, index))?;
        let v = frame.domain.map_velocity(xi);
        let (physical, flux) = frame.fluxes(&d, &grad, &a, v, &value);
        Ok(Face {
            flux,
            grad,
            value,
            physical,
        })
    }

    /// The face between cells `l = cell` and `r = cell + 1` at `xi` on a material interface:
    /// the two-point flux of the system's potential (module documentation), evaluated at the
    /// cells' centres `(xl, xr)`; an ordinary face if the system has no potential form.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn interface_face<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        frame: &Frame<'_, T, S, M>,
        xi: f64,
        gap: &Gap,
        (xl, xr): (T, T),
        (ul, ur): (&SVector<T, M>, &SVector<T, M>),
        (dml, dmr): (&SMatrix<T, M, M>, &SMatrix<T, M, M>),
        cell: usize,
    ) -> Result<Face<T, M>, StateRefused> {
        let left = frame
            .sys
            .potential(&frame.point(xl, *ul))
            .map_err(|e| at(e, cell * M))?;
        let right = frame
            .sys
            .potential(&frame.point(xr, *ur))
            .map_err(|e| at(e, (cell + 1) * M))?;
        let (Some((pl, kl)), Some((pr, kr))) = (left, right) else {
            return self.interior_face(frame, xi, gap, (ul, ur), (dml, dmr), cell * M);
        };
        let grad = SVector::<T, M>::from_fn(|a, _| gap.gradient(ul[a], ur[a]));
        let value = SVector::<T, M>::from_fn(|a, _| gap.mean(ul[a], ur[a]));
        let x = frame.domain.x(xi);
        let a = frame
            .sys
            .advection(&frame.point(x, value))
            .map_err(|e| at(e, cell * M))?;
        let v = frame.domain.map_velocity(xi);
        let physical = SVector::<T, M>::from_fn(|i, _| {
            let resistance =
                (T::from(gap.dl).quotient(kl[i]) + T::from(gap.dr).quotient(kr[i])) * frame.h;
            -(pr[i] - pl[i]).quotient(resistance) + a[i]
        });
        let flux = SVector::<T, M>::from_fn(|i, _| {
            if frame.algebraic[i] {
                physical[i]
            } else {
                physical[i] - v * value[i]
            }
        });
        Ok(Face {
            flux,
            grad,
            value,
            physical,
        })
    }

    /// `(near, far, s1, s2, ξ_b, sign)`: the two cells next to `side`, their centres' distances
    /// from it, the end's `ξ` and the sign of `∂/∂ξ` against `∂/∂s`.
    fn end_cells(&self, side: Side) -> (usize, usize, f64, f64, f64, f64) {
        let n = self.grid.cells();
        let c = self.grid.centres();
        match side {
            Side::Left => (0, 1, c[0], c[1], 0.0, 1.0),
            Side::Right => (n - 1, n - 2, 1.0 - c[n - 1], 1.0 - c[n - 2], 1.0, -1.0),
        }
    }

    /// The face at the end `side` (not periodic).
    pub(crate) fn boundary_face<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        frame: &Frame<'_, T, S, M>,
        u: &[T],
        side: Side,
    ) -> Result<Face<T, M>, StateRefused> {
        let (near, far, s1, s2, xi, sign) = self.end_cells(side);
        let cell = |i: usize| SVector::<T, M>::from_fn(|a, _| u[i * M + a]);
        let (u0, u1) = (cell(near), cell(far));
        let conditions: [Condition; M] = std::array::from_fn(|a| frame.sys.condition(side, a));
        let data: [T; M] =
            std::array::from_fn(|a| frame.sys.boundary_data(side, a, frame.t, frame.z));
        let v = frame.domain.map_velocity(xi);
        // Linear extrapolation of the two nearest centres, for fields whose value the end
        // condition does not give.
        let extrapolated =
            SVector::<T, M>::from_fn(|a, _| u0[a] + (u0[a] - u1[a]) * (s1 / (s2 - s1)));
        let own = |a: usize| matches!(conditions[a], Condition::Flux | Condition::Symmetry);
        if (0..M).all(own) {
            let flux = SVector::<T, M>::from_fn(|a, _| match conditions[a] {
                Condition::Flux => data[a],
                _ => T::zero(),
            });
            let grad = SVector::<T, M>::from_fn(|a, _| (u1[a] - u0[a]) * (sign / (s2 - s1)));
            let physical = SVector::<T, M>::from_fn(|a, _| {
                if frame.algebraic[a] {
                    flux[a]
                } else {
                    flux[a] + v * extrapolated[a]
                }
            });
            return Ok(Face {
                flux,
                grad,
                value: extrapolated,
                physical,
            });
        }
        // Derivative at s = 0 of the quadratic through (0, u_b), (s1, ū_near), (s2, ū_far).
        let a1 = s2 / (s1 * (s2 - s1));
        let a2 = -s1 / (s2 * (s2 - s1));
        let ab = -(a1 + a2);
        let mut value = SVector::<T, M>::from_fn(|a, _| match conditions[a] {
            Condition::Dirichlet => data[a],
            _ => extrapolated[a],
        });
        if conditions
            .iter()
            .any(|c| matches!(c, Condition::Robin { .. }))
        {
            value = self.robin_value(frame, side, &conditions, &u0, &u1, value, near * M)?;
        }
        let quadratic = Quadratic { ab, a1, a2, sign };
        let grad = quadratic.gradient(&value, &u0, &u1);
        let x = frame.domain.x(xi);
        let p = frame.point(x, value);
        let d = frame.sys.diffusion(&p).map_err(|e| at(e, near * M))?;
        let a = frame.sys.advection(&p).map_err(|e| at(e, near * M))?;
        let (physical, computed) = frame.fluxes(&d, &grad, &a, v, &value);
        let flux = SVector::<T, M>::from_fn(|a, _| match conditions[a] {
            Condition::Flux => data[a],
            Condition::Symmetry => T::zero(),
            _ => computed[a],
        });
        Ok(Face {
            flux,
            grad,
            value,
            physical,
        })
    }

    /// The boundary values of the Robin fields at `side`, the others fixed at `start`; see the
    /// module documentation.
    #[allow(clippy::too_many_arguments)]
    fn robin_value<T: Scalar, S: PdeSystem<M>, const M: usize>(
        &self,
        frame: &Frame<'_, T, S, M>,
        side: Side,
        conditions: &[Condition; M],
        u0: &SVector<T, M>,
        u1: &SVector<T, M>,
        start: SVector<T, M>,
        index: usize,
    ) -> Result<SVector<T, M>, StateRefused> {
        let (_, _, s1, s2, xi, sign) = self.end_cells(side);
        let a1 = s2 / (s1 * (s2 - s1));
        let a2 = -s1 / (s2 * (s2 - s1));
        let quadratic = Quadratic {
            ab: -(a1 + a2),
            a1,
            a2,
            sign,
        };
        let robin = RobinEnd {
            side,
            xi,
            conditions,
            quadratic,
        };
        // Newton on the real parts.
        let z_re: Vec<f64> = frame.z.iter().map(|v| v.re()).collect();
        let real = Frame::<f64, S, M>::new(frame.sys, frame.t, &z_re)?;
        let z_dual: Vec<Dual64> = z_re.iter().map(|&v| Dual64::from(v)).collect();
        let dual = Frame::<Dual64, S, M>::new(frame.sys, frame.t, &z_dual)?;
        let re = |v: &SVector<T, M>| v.map(|x| x.re());
        let (u0r, u1r) = (re(u0), re(u1));
        let mut y = re(&start);
        let mut jac = SMatrix::<f64, M, M>::identity();
        let mut converged = false;
        let mut size = f64::INFINITY;
        for _ in 0..ROBIN_ITERATIONS {
            let r = robin.residual(&real, &y, &u0r, &u1r)?;
            for c in (0..M).filter(|&c| robin.is_robin(c)) {
                let yd = SVector::<Dual64, M>::from_fn(|a, _| seeded(y[a], f64::from(a == c)));
                let lift = |v: &SVector<f64, M>| v.map(Dual64::from);
                let rd = robin.residual(&dual, &yd, &lift(&u0r), &lift(&u1r))?;
                for a in (0..M).filter(|&a| robin.is_robin(a)) {
                    jac[(a, c)] = rd[a].eps;
                }
            }
            let step = solve_small(&jac, &r).ok_or(StateRefused {
                index,
                value: r.amax(),
                reason: "Robin boundary value: singular Jacobian of α u + β F",
            })?;
            y -= step;
            size = step.amax();
            if size <= 1e-14 * (1.0 + y.amax()) {
                converged = true;
                break;
            }
        }
        if !converged {
            return Err(StateRefused {
                index,
                value: size,
                reason: "Robin boundary value: Newton's method did not converge",
            });
        }
        // One Newton step in T from the converged value carries the exact derivative.
        let yt = y.map(T::from);
        let r = robin.residual(frame, &yt, u0, u1)?;
        let mut inverse = SMatrix::<f64, M, M>::zeros();
        for c in 0..M {
            let unit = SVector::<f64, M>::from_fn(|a, _| f64::from(a == c));
            let column = solve_small(&jac, &unit).ok_or(StateRefused {
                index,
                value: 0.0,
                reason: "Robin boundary value: singular Jacobian of α u + β F",
            })?;
            inverse.set_column(c, &column);
        }
        Ok(SVector::from_fn(|a, _| {
            let mut v = yt[a];
            for b in 0..M {
                v -= r[b] * inverse[(a, b)];
            }
            v
        }))
    }
}

/// `u_ξ` at an end from the quadratic through `(0, u_b)` and the two nearest centres.
#[derive(Debug, Clone, Copy)]
struct Quadratic {
    ab: f64,
    a1: f64,
    a2: f64,
    sign: f64,
}

impl Quadratic {
    fn gradient<T: Scalar, const M: usize>(
        &self,
        ub: &SVector<T, M>,
        u0: &SVector<T, M>,
        u1: &SVector<T, M>,
    ) -> SVector<T, M> {
        SVector::from_fn(|a, _| (ub[a] * self.ab + u0[a] * self.a1 + u1[a] * self.a2) * self.sign)
    }
}

/// The Robin conditions of one end.
struct RobinEnd<'a, const M: usize> {
    side: Side,
    xi: f64,
    conditions: &'a [Condition; M],
    quadratic: Quadratic,
}

impl<const M: usize> RobinEnd<'_, M> {
    fn is_robin(&self, a: usize) -> bool {
        matches!(self.conditions[a], Condition::Robin { .. })
    }

    /// `R_a(y) = α y_a + β F_a(y) − g_a` for the Robin fields, zero for the others.
    fn residual<U: Scalar, S: PdeSystem<M>>(
        &self,
        frame: &Frame<'_, U, S, M>,
        y: &SVector<U, M>,
        u0: &SVector<U, M>,
        u1: &SVector<U, M>,
    ) -> Result<SVector<U, M>, StateRefused> {
        let grad = self.quadratic.gradient(y, u0, u1);
        let p = frame.point(frame.domain.x(self.xi), *y);
        let d = frame.sys.diffusion(&p)?;
        let a = frame.sys.advection(&p)?;
        let v = frame.domain.map_velocity(self.xi);
        let (f, _) = frame.fluxes(&d, &grad, &a, v, y);
        Ok(SVector::from_fn(|i, _| match self.conditions[i] {
            Condition::Robin { alpha, beta } => {
                y[i] * alpha + f[i] * beta - frame.sys.boundary_data(self.side, i, frame.t, frame.z)
            }
            _ => U::zero(),
        }))
    }
}

/// Solves the small system `a x = b` by Gaussian elimination with partial pivoting (Golub &
/// Van Loan, *Matrix Computations*, 4th ed., §3.4); `None` if it is singular.
fn solve_small<const M: usize>(
    a: &SMatrix<f64, M, M>,
    b: &SVector<f64, M>,
) -> Option<SVector<f64, M>> {
    let (mut a, mut x) = (*a, *b);
    for k in 0..M {
        let p = (k..M).max_by(|&i, &j| a[(i, k)].abs().total_cmp(&a[(j, k)].abs()))?;
        if !(a[(p, k)].abs() > 0.0) || !a[(p, k)].is_finite() {
            return None;
        }
        a.swap_rows(k, p);
        x.swap_rows(k, p);
        for i in k + 1..M {
            let l = a[(i, k)] / a[(k, k)];
            for j in k..M {
                a[(i, j)] -= l * a[(k, j)];
            }
            x[i] -= l * x[k];
        }
    }
    for k in (0..M).rev() {
        let s = (k + 1..M).fold(x[k], |s, j| s - a[(k, j)] * x[j]);
        x[k] = s / a[(k, k)];
    }
    Some(x)
}
