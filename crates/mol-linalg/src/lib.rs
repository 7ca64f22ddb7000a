//! # mol-linalg: factorising the iteration matrix `c·M − J`
//!
//! Every implicit integrator of the time layer solves linear systems with a matrix
//!
//! ```text
//!     E = c·M − J,      c = 1/(h γ)  (BDF, SDIRK: real),   c = (α ± iβ)/h  (Radau IIA: complex),
//! ```
//!
//! where `M` is the constant mass matrix and `J = ∂f/∂y`. [`IterationMatrix`] assembles `E` in the
//! storage of the Jacobian's structure and factorises it once per change of `c` or `J`; the
//! factorisation is then reused for every Newton iteration.
//!
//! The scalar is `f64` or `faer::c64` ([`LuScalar`]).

mod error;
mod iteration;
mod scalar;

pub use error::LinalgError;
pub use iteration::IterationMatrix;
pub use scalar::LuScalar;
