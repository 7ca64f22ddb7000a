//! The Brusselator with diffusion (Hairer & Wanner, *Solving Ordinary Differential Equations
//! II*, 2nd ed., §IV.1, eq. (1.6)):
//!
//! ```text
//!     u_t = 1 + u²v − 4u + α u_xx,      v_t = 3u − u²v + α v_xx,      0 ≤ x ≤ 1,
//!     u = 1, v = 3 at both ends,        u(x, 0) = 1 + sin 2πx,  v(x, 0) = 3,   α = 1/50.
//! ```

use crate::{Condition, PdeSystem, Point, Scalar, Side};
use mol_core::StateRefused;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;

/// The Brusselator; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Brusselator {
    /// The diffusion coefficient `α`.
    pub alpha: f64,
}

impl Default for Brusselator {
    /// `α = 1/50`, the book's value.
    fn default() -> Self {
        Self { alpha: 1.0 / 50.0 }
    }
}

impl Brusselator {
    /// `u(0.25), u(0.5), v(0.25), v(0.5)` at `t = 10`: Chebyshev collocation of degree 64,
    /// Radau5 at rtol = atol = 1e-10. Degree 48 agrees to 5e-14 and degree 32 to 3e-10
    /// (spectral convergence, a factor 2.1 per degree); the same run at tolerance 1e-12 differs
    /// by 1e-12, the accuracy of these values. Finite volumes converge to them at second order,
    /// the deviation falling from 6.2e-5 (100 cells) by a factor 4.0 per doubling to 2.3e-7
    /// (1600 cells), `0.6/N²` (`docs/discretisations.md`).
    pub const REFERENCE: [f64; 4] = [
        0.527_389_213_675_221_5,
        0.429_855_026_157_892_3,
        3.584_439_863_641_427,
        3.688_136_812_852_271,
    ];

    /// A bound on the deviation from [`REFERENCE`](Self::REFERENCE) at t = 10 of
    /// `discretisation` (`"chebyshev"` of `n − 1` degrees or `"finite-volume"` of `n` cells)
    /// integrated at rtol = atol = `tol`: the measured spatial error (finite volumes `0.62/N²`,
    /// Chebyshev `1.24e-7 · 2.11^{24 − N}` from degree 24), times 1.5, plus `100·tol` for the
    /// integrator (Radau5 measures `4·tol^{1.3}`), plus the references' own 1e-12.
    pub fn expected_error(discretisation: &str, n: usize, tol: f64) -> f64 {
        let nf = n as f64;
        let space = if discretisation == "chebyshev" {
            1.24e-7 * 2.11f64.powf(24.0 - (nf - 1.0))
        } else {
            0.62 / (nf * nf)
        };
        1.5 * space + 100.0 * tol + 1e-12
    }

    /// The initial fields `(1 + sin 2πx, 3)`.
    pub fn initial(x: f64) -> [f64; 2] {
        [1.0 + (2.0 * PI * x).sin(), 3.0]
    }
}

impl PdeSystem<2> for Brusselator {
    fn diffusion<T: Scalar>(&self, _p: &Point<'_, T, 2>) -> Result<SMatrix<T, 2, 2>, StateRefused> {
        Ok(SMatrix::from_diagonal_element(T::from(self.alpha)))
    }

    fn source<T: Scalar>(
        &self,
        p: &Point<'_, T, 2>,
        _ux: &SVector<T, 2>,
    ) -> Result<SVector<T, 2>, StateRefused> {
        let (u, v) = (p.u[0], p.u[1]);
        let uuv = u * u * v;
        Ok(SVector::from([uuv - u * 4.0 + 1.0, u * 3.0 - uuv]))
    }

    fn condition(&self, _side: Side, _field: usize) -> Condition {
        Condition::Dirichlet
    }

    fn boundary_data<T: Scalar>(&self, _side: Side, field: usize, _t: f64, _z: &[T]) -> T {
        T::from(if field == 0 { 1.0 } else { 3.0 })
    }
}
