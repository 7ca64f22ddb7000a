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
//! Every storage uses Gaussian elimination with partial pivoting, `P E = L U` (Golub & Van Loan,
//! *Matrix Computations*, 4th ed., §3.4): dense (faer's blocked LU, LAPACK `dgetrf`), banded
//! (a compact band LU in LAPACK `dgbtrf` storage, whose `U` gains `kl` extra super-diagonals of
//! fill-in, Golub & Van Loan §4.3) and sparse (faer's sparse LU after a fill-reducing column
//! ordering; a sparse pattern that is a narrow band plus a dense border of a few rows and
//! columns, as global unknowns or periodic ends make it, is factorised as a *bordered band* by
//! block elimination instead). A zero or non-finite pivot is reported as [`LinalgError::Singular`]. A diagonal
//! mass matrix with zeros (algebraic rows of an index-1 DAE) needs nothing special: those rows
//! of `E` are the rows of `−J`.
//!
//! The scalar is `f64` or `faer::c64` ([`LuScalar`]).

mod assemble;
mod band_lu;
mod banded;
mod border;
mod bordered;
mod dense;
mod error;
mod iteration;
mod scalar;
mod sparse;
mod swaps;

pub use error::LinalgError;
pub use iteration::IterationMatrix;
pub use scalar::LuScalar;
