//! The two scalars the iteration matrix is built over: `f64` and `faer::c64`.

use faer::c64;
use faer::traits::ComplexField;

/// A scalar `E = c·M − J` can be assembled and factorised over.
pub trait LuScalar: ComplexField + Copy + Send + Sync + 'static {
    /// Embeds a real number.
    fn from_f64(x: f64) -> Self;
    /// Modulus.
    fn modulus(self) -> f64;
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
    fn finite(self) -> bool {
        self.re.is_finite() && self.im.is_finite()
    }
}
