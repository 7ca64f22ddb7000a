//! The one-phase Stefan problem (melting of a slab held at the melting temperature):
//!
//! ```text
//!     u_t = u_xx on 0 < x < s(t),   u(0, t) = 1,   u(s, t) = 0,   ṡ = −β u_x(s, t),
//! ```
//!
//! with Neumann's similarity solution `u = 1 − erf(x/(2√t))/erf λ`, `s = 2λ√t`, where
//! `λ e^{λ²} erf λ = β/√π` (Crank, *Free and Moving Boundary Problems*, 1984, §1.3; Carslaw &
//! Jaeger, *Conduction of Heat in Solids*, 2nd ed., §11.2). As a [`PdeSystem`] the front is a
//! global unknown `z₀ = s` with `ṡ = z₁` and its velocity an algebraic global
//! `0 = z₁ + β u_x(s)`, so that the domain `[0, z₀]` moves with velocity `z₁`.

use super::special::erf;
use crate::{Condition, Domain, PdeSystem, Point, Probes, Scalar, Side};
use mol_core::StateRefused;
use nalgebra::SMatrix;
use std::f64::consts::PI;

/// The one-phase Stefan problem; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stefan {
    /// The Stefan number `β` (`0 < β ≤ 3`, so that `λ ≤ 1` and `erf` is summed accurately).
    pub beta: f64,
}

impl Stefan {
    /// `λ`, the root of `λ e^{λ²} erf λ = β/√π`, by Newton's method from `λ = √(β/2)` (the
    /// small-`β` limit); the function increases monotonically, so the root is unique.
    pub fn lambda(&self) -> f64 {
        let target = self.beta / PI.sqrt();
        let mut l = (0.5 * self.beta).sqrt().min(1.0);
        for _ in 0..50 {
            let e = (l * l).exp();
            let f = l * e * erf(l) - target;
            let df = e * erf(l) * (1.0 + 2.0 * l * l) + 2.0 * l / PI.sqrt();
            let step = f / df;
            l -= step;
            if step.abs() <= 1e-16 * l {
                break;
            }
        }
        l
    }

    /// The front `s(t) = 2λ√t`.
    pub fn front(&self, t: f64) -> f64 {
        2.0 * self.lambda() * t.sqrt()
    }

    /// The front's velocity `ṡ = λ/√t`.
    pub fn front_velocity(&self, t: f64) -> f64 {
        self.lambda() / t.sqrt()
    }

    /// `u(x, t)`.
    pub fn exact(&self, x: f64, t: f64) -> f64 {
        1.0 - erf(x / (2.0 * t.sqrt())) / erf(self.lambda())
    }
}

impl PdeSystem<1> for Stefan {
    fn diffusion<T: Scalar>(&self, _p: &Point<'_, T, 1>) -> Result<SMatrix<T, 1, 1>, StateRefused> {
        Ok(SMatrix::from_element(T::one()))
    }

    fn condition(&self, _side: Side, _field: usize) -> Condition {
        Condition::Dirichlet
    }

    fn boundary_data<T: Scalar>(&self, side: Side, _field: usize, _t: f64, _z: &[T]) -> T {
        match side {
            Side::Left => T::one(),
            Side::Right => T::zero(),
        }
    }

    fn interval<T: Scalar>(&self, _t: f64, z: &[T]) -> Domain<T> {
        Domain {
            left: T::zero(),
            left_velocity: T::zero(),
            right: z[0],
            right_velocity: z[1],
        }
    }

    fn globals(&self) -> usize {
        2
    }

    fn algebraic_global(&self, j: usize) -> bool {
        j == 1
    }

    fn global_equation<T: Scalar>(
        &self,
        j: usize,
        _t: f64,
        z: &[T],
        probes: &Probes<T, 1>,
    ) -> Result<T, StateRefused> {
        Ok(match j {
            0 => z[1],
            _ => z[1] + probes.gradient(Side::Right, 0) * self.beta,
        })
    }
}
