//! The scalars a [`PdeSystem`](crate::PdeSystem) is evaluated over, and the hook for
//! hand-written derivatives.
//!
//! A system's functions are written once, generic over `T: Scalar`, and the spatial layer
//! evaluates them with `T = f64` for the right-hand side and with the forward-mode dual number
//! `T = Dual64` of the `num-dual` crate (Rall, *Automatic Differentiation*, LNCS 120, 1981;
//! `a + b ε`, `ε² = 0`) for the Jacobian: seeding one input with `ε` makes every result carry
//! its exact derivative with respect to that input. `Scalar` is [`num_dual::DualNum<f64>`]
//! (the arithmetic, `exp`, `ln`, `powf`, `sin`, …, and `T::from(c)` for a constant) plus
//! `Copy`; it is implemented for exactly these two types.
//!
//! A derivative known in closed form is supplied through [`lift`]: `lift(u, f(u₀), f'(u₀))` is
//! `f(u₀)` carrying `f'(u₀)` times the derivative of `u`, which is the chain rule, exact to first
//! order; the framework then never differentiates through `f`.

use crate::scratch::with_scratch;
use num_dual::{Dual64, DualNum};
use std::cell::RefCell;

mod sealed {
    pub trait Sealed {}
    impl Sealed for f64 {}
    impl Sealed for num_dual::Dual64 {}
}

/// Reusable per-thread vectors of one scalar type (see [`crate::scratch`] for the policy).
#[doc(hidden)]
#[derive(Debug)]
pub struct Pool<T> {
    /// The vectors; their contents are unspecified between uses.
    pub vectors: [Vec<T>; 4],
}

impl<T> Default for Pool<T> {
    fn default() -> Self {
        Self {
            vectors: [Vec::new(), Vec::new(), Vec::new(), Vec::new()],
        }
    }
}

/// A scalar a system's functions are evaluated over: `f64` or `Dual64`; see the module
/// documentation.
pub trait Scalar: DualNum<f64> + Copy + sealed::Sealed {
    /// `self / divisor` with the derivative `(ε_a − (a/b) ε_b)/b`, which is exactly `ε_a / b`
    /// when the divisor carries no derivative (the `/` of `num-dual` multiplies by `1/b²`, one
    /// rounding more); the framework divides by `h`, `x` and the metric this way, so that its
    /// Jacobian entries are the quotients a hand-written derivative would compute.
    fn quotient(self, divisor: Self) -> Self;
    /// Runs `f` on this thread's state-level pool (used by `MethodOfLines`).
    #[doc(hidden)]
    fn with_state_pool<R>(f: impl FnOnce(&mut Pool<Self>) -> R) -> R;
    /// Runs `f` on this thread's discretisation-level pool.
    #[doc(hidden)]
    fn with_work_pool<R>(f: impl FnOnce(&mut Pool<Self>) -> R) -> R;
}

macro_rules! scalar {
    ($t:ty, $state:ident, $work:ident, |$a:ident, $b:ident| $quotient:expr) => {
        thread_local! {
            static $state: RefCell<Pool<$t>> = RefCell::new(Pool::default());
            static $work: RefCell<Pool<$t>> = RefCell::new(Pool::default());
        }
        impl Scalar for $t {
            fn quotient(self, divisor: Self) -> Self {
                let ($a, $b) = (self, divisor);
                $quotient
            }
            fn with_state_pool<R>(f: impl FnOnce(&mut Pool<Self>) -> R) -> R {
                with_scratch(&$state, f)
            }
            fn with_work_pool<R>(f: impl FnOnce(&mut Pool<Self>) -> R) -> R {
                with_scratch(&$work, f)
            }
        }
    };
}

scalar!(f64, STATE_F64, WORK_F64, |a, b| a / b);
scalar!(Dual64, STATE_DUAL, WORK_DUAL, |a, b| {
    let q = a.re / b.re;
    Dual64::new(q, (a.eps - q * b.eps) / b.re)
});

/// `f(x)` from its value `value = f(x₀)` and derivative `derivative = f'(x₀)` at `x₀ = x.re()`:
/// the hand-derivative hook (see the module documentation). For `T = f64` it is `value`.
pub fn lift<T: Scalar>(x: T, value: f64, derivative: f64) -> T {
    if T::NDERIV == 0 {
        T::from(value)
    } else {
        T::from(value) + (x - T::from(x.re())) * derivative
    }
}

/// `x` seeded with derivative `d`: `x + d ε`.
pub(crate) fn seeded(x: f64, d: f64) -> Dual64 {
    Dual64::new(x, d)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lift_is_the_chain_rule() {
        // f(u) = u³ at u = 2 + ε·5: value 8, derivative 12·5 = 60.
        let u = seeded(2.0, 5.0);
        let f = lift(u, 8.0, 12.0);
        assert_eq!((f.re, f.eps), (8.0, 60.0));
        assert_eq!(lift(2.0f64, 8.0, f64::NAN), 8.0);
    }

    #[test]
    fn quotient_is_the_quotient_rule() {
        // (6 + ε)/3 = 2 + ε/3 exactly; (6 + ε)/(3 + 2ε) = 2 + (1 − 2·2)/3 ε = 2 − ε.
        let a = seeded(6.0, 1.0);
        let q = a.quotient(Dual64::from(3.0));
        assert_eq!((q.re, q.eps), (2.0, 1.0 / 3.0));
        let q = a.quotient(seeded(3.0, 2.0));
        assert_eq!((q.re, q.eps), (2.0, -1.0));
    }
}
