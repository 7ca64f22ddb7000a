//! Heat equations with exact solutions for the geometries and the boundary conditions:
//!
//! * [`RadialHeat`]: `u_t = x^{−k}(x^k u_x)_x` on `[0, 1]`, symmetry at the axis, `u(1) = 0`:
//!   `u = J₀(j₀₁ x) e^{−j₀₁² t}` in a cylinder (`k = 1`), `u = sin(πx)/(πx) e^{−π² t}` in a
//!   sphere (`k = 2`) (Carslaw & Jaeger, *Conduction of Heat in Solids*, 2nd ed., §7.4, §9.3);
//! * [`RobinHeat`]: `u_t = u_xx` on `[0, 1]`, `u(0) = 0`, `u_x(1) + H u(1) = 0` (a Robin end
//!   `α u + β F = 0` with `α = H`, `β = −1`, since `F = −u_x`): the eigenfunctions
//!   `sin(μ_n x)`, `μ_n cos μ_n + H sin μ_n = 0` (Carslaw & Jaeger §3.9); the data are the first
//!   two, `u = sin(μ₁x) e^{−μ₁²t} + ½ sin(μ₂x) e^{−μ₂²t}`;
//! * [`PeriodicAdvection`]: `u_t + c u_x = ν u_xx` on the periodic unit interval:
//!   `u = e^{−4π²νt} sin 2π(x − ct) + 0.3 e^{−16π²νt} cos 4π(x − ct)`.

use super::special::{bessel_j0, J0_FIRST_ZERO};
use crate::{Condition, Geometry, PdeSystem, Point, Scalar, Side};
use mol_core::StateRefused;
use nalgebra::{SMatrix, SVector};
use std::f64::consts::PI;

/// Unit diffusion.
fn unit<T: Scalar>() -> SMatrix<T, 1, 1> {
    SMatrix::from_element(T::one())
}

/// Radial heat conduction in a cylinder or a sphere; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RadialHeat {
    /// [`Geometry::Cylindrical`] or [`Geometry::Spherical`].
    pub geometry: Geometry,
}

impl RadialHeat {
    /// The exact solution.
    pub fn exact(&self, x: f64, t: f64) -> f64 {
        match self.geometry {
            Geometry::Spherical => {
                let s = if x == 0.0 {
                    1.0
                } else {
                    (PI * x).sin() / (PI * x)
                };
                s * (-PI * PI * t).exp()
            }
            _ => bessel_j0(J0_FIRST_ZERO * x) * (-J0_FIRST_ZERO * J0_FIRST_ZERO * t).exp(),
        }
    }
}

impl PdeSystem<1> for RadialHeat {
    fn diffusion<T: Scalar>(&self, _p: &Point<'_, T, 1>) -> Result<SMatrix<T, 1, 1>, StateRefused> {
        Ok(unit())
    }
    fn condition(&self, side: Side, _field: usize) -> Condition {
        match side {
            Side::Left => Condition::Symmetry,
            Side::Right => Condition::Dirichlet,
        }
    }
    fn geometry(&self) -> Geometry {
        self.geometry
    }
}

/// The heat equation with a Robin end; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobinHeat {
    /// The transfer coefficient `H > 0`.
    pub h: f64,
}

impl RobinHeat {
    /// `μ_n`, the root of `μ cos μ + H sin μ = 0` in `((n − ½)π, nπ)`, by bisection.
    pub fn eigenvalue(&self, n: usize) -> f64 {
        let g = |m: f64| m * m.cos() + self.h * m.sin();
        let (mut lo, mut hi) = ((n as f64 - 0.5) * PI, n as f64 * PI);
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if g(mid).signum() == g(lo).signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// The exact solution.
    pub fn exact(&self, x: f64, t: f64) -> f64 {
        let (m1, m2) = (self.eigenvalue(1), self.eigenvalue(2));
        (m1 * x).sin() * (-m1 * m1 * t).exp() + 0.5 * (m2 * x).sin() * (-m2 * m2 * t).exp()
    }
}

impl PdeSystem<1> for RobinHeat {
    fn diffusion<T: Scalar>(&self, _p: &Point<'_, T, 1>) -> Result<SMatrix<T, 1, 1>, StateRefused> {
        Ok(unit())
    }
    fn condition(&self, side: Side, _field: usize) -> Condition {
        match side {
            Side::Left => Condition::Dirichlet,
            Side::Right => Condition::Robin {
                alpha: self.h,
                beta: -1.0,
            },
        }
    }
}

/// Advection–diffusion on a periodic domain; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeriodicAdvection {
    /// The speed `c`.
    pub speed: f64,
    /// The diffusivity `ν`.
    pub nu: f64,
}

impl PeriodicAdvection {
    /// The exact solution.
    pub fn exact(&self, x: f64, t: f64) -> f64 {
        let k = 2.0 * PI;
        let s = x - self.speed * t;
        (-self.nu * k * k * t).exp() * (k * s).sin()
            + 0.3 * (-self.nu * 4.0 * k * k * t).exp() * (2.0 * k * s).cos()
    }
}

impl PdeSystem<1> for PeriodicAdvection {
    fn diffusion<T: Scalar>(&self, _p: &Point<'_, T, 1>) -> Result<SMatrix<T, 1, 1>, StateRefused> {
        Ok(SMatrix::from_element(T::from(self.nu)))
    }
    fn advection<T: Scalar>(&self, p: &Point<'_, T, 1>) -> Result<SVector<T, 1>, StateRefused> {
        Ok(p.u * T::from(self.speed))
    }
    fn condition(&self, _side: Side, _field: usize) -> Condition {
        Condition::Periodic
    }
}
