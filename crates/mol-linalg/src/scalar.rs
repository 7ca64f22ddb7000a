//! The two scalars the iteration matrix is built over: `f64` and `faer::c64`.

use core::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};
use faer::c64;
use faer::traits::ComplexField;

/// A scalar `E = c·M − J` can be assembled and factorised over.
///
/// Besides faer's `ComplexField` (for the dense and sparse kernels of faer) it carries the plain
/// arithmetic the banded LU and the assembly loops are written in.
pub trait LuScalar:
    ComplexField
    + Copy
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Mul<f64, Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
{
    /// Embeds a real number.
    fn from_f64(x: f64) -> Self;
    /// Modulus.
    fn modulus(self) -> f64;
    /// Squared modulus (the pivot search compares these, avoiding a square root).
    fn modulus_sq(self) -> f64;
    /// Whether both parts are finite.
    fn finite(self) -> bool;
}

impl LuScalar for f64 {
    fn from_f64(x: f64) -> Self {
        x
    }
    fn modulus(self) -> f64 {
        self.abs()
    }
    fn modulus_sq(self) -> f64 {
        self * self
    }
    fn finite(self) -> bool {
        self.is_finite()
    }
}

impl LuScalar for c64 {
    fn from_f64(x: f64) -> Self {
        c64::new(x, 0.0)
    }
    fn modulus(self) -> f64 {
        self.norm()
    }
    fn modulus_sq(self) -> f64 {
        self.re * self.re + self.im * self.im
    }
    fn finite(self) -> bool {
        self.re.is_finite() && self.im.is_finite()
    }
}
