//! A manufactured solution of a two-field system with a full, nonlinear diffusion matrix, a
//! nonlinear reaction and an algebraic second field:
//!
//! ```text
//!     u_t = −∂_x F₁ + m₁(x, t) − u w,      0 = −∂_x F₂ + m₂(x, t) + w − w*,
//!     F = −D u_x,   D = [[1 + u²/2, 0.3], [0.2, 1]],
//! ```
//!
//! with `m₁`, `m₂` chosen so that `u* = e^{−t} sin πx + x`, `w* = (1 + t) cos x` solve it (the
//! method of manufactured solutions, Roache, *J. Fluids Eng.* 124 (2002) 4–10). Ends: `u`
//! Dirichlet at both, `w` Dirichlet on the left and its exact flux `F₂*` on the right.

use crate::{Condition, PdeSystem, Point, Scalar, Side};
use mol_core::StateRefused;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;

/// The manufactured cross-diffusion system; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct CrossDiffusion;

/// `u*`, `u*_x`, `u*_xx`, `u*_t`, `w*`, `w*_x`, `w*_xx` at `(x, t)`.
fn parts<T: Scalar>(x: T, t: f64) -> [T; 7] {
    let e = (-t).exp();
    let (s, c) = ((x * PI).sin(), (x * PI).cos());
    let (sx, cx) = (x.sin(), x.cos());
    [
        s * e + x,
        c * (e * PI) + 1.0,
        s * (-e * PI * PI),
        s * (-e),
        cx * (1.0 + t),
        sx * (-(1.0 + t)),
        cx * (-(1.0 + t)),
    ]
}

impl CrossDiffusion {
    /// The exact fields `(u*, w*)`.
    pub fn exact(x: f64, t: f64) -> [f64; 2] {
        let p = parts(x, t);
        [p[0], p[4]]
    }

    /// The exact fluxes `(F₁*, F₂*)`.
    pub fn exact_flux(x: f64, t: f64) -> [f64; 2] {
        let [u, ux, _, _, _, wx, _] = parts(x, t);
        [-(1.0 + 0.5 * u * u) * ux - 0.3 * wx, -0.2 * ux - wx]
    }
}

impl PdeSystem<2> for CrossDiffusion {
    fn diffusion<T: Scalar>(&self, p: &Point<'_, T, 2>) -> Result<SMatrix<T, 2, 2>, StateRefused> {
        let u = p.u[0];
        Ok(SMatrix::from([
            [u * u * 0.5 + 1.0, T::from(0.2)],
            [T::from(0.3), T::one()],
        ]))
    }

    fn source<T: Scalar>(
        &self,
        p: &Point<'_, T, 2>,
        _ux: &SVector<T, 2>,
    ) -> Result<SVector<T, 2>, StateRefused> {
        let [u, ux, uxx, ut, w, _, wxx] = parts(p.x, p.t);
        // ∂_x F₁* and ∂_x F₂* of the exact fields.
        let df1 = -(u * ux * ux) - (u * u * 0.5 + 1.0) * uxx - wxx * 0.3;
        let df2 = -(uxx * 0.2) - wxx;
        let m1 = ut + df1 + u * w;
        Ok(SVector::from([m1 - p.u[0] * p.u[1], df2 + p.u[1] - w]))
    }

    fn condition(&self, side: Side, field: usize) -> Condition {
        match (side, field) {
            (Side::Right, 1) => Condition::Flux,
            _ => Condition::Dirichlet,
        }
    }

    fn boundary_data<T: Scalar>(&self, side: Side, field: usize, t: f64, _z: &[T]) -> T {
        let x = match side {
            Side::Left => 0.0,
            Side::Right => 1.0,
        };
        T::from(match (side, field) {
            (Side::Right, 1) => Self::exact_flux(x, t)[1],
            _ => Self::exact(x, t)[field],
        })
    }

    fn algebraic(&self, field: usize) -> bool {
        field == 1
    }
}
