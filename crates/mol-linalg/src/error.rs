//! Errors of the linear algebra layer.

use thiserror::Error;

/// Failure to factorise or solve with the iteration matrix.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LinalgError {
    /// A zero or non-finite pivot: `c·M − J` is (numerically) singular. `column` is the column
    /// of `c·M − J` being eliminated (in the original numbering) and `pivot` the modulus of the
    /// offending pivot (zero for a structurally singular sparse matrix).
    #[error("iteration matrix is singular: pivot {pivot} at column {column}")]
    Singular {
        /// Column being eliminated, in the original numbering.
        column: usize,
        /// Modulus of the offending pivot.
        pivot: f64,
    },
    /// `solve` called before a successful `factor`.
    #[error("solve called before the iteration matrix was factorised")]
    NotFactorised,
    /// Inconsistent dimensions or structure.
    #[error(transparent)]
    Structure(#[from] mol_core::StructureError),
    /// faer's sparse LU could not allocate its workspace (or its indices overflowed).
    #[error("sparse LU failed: {0}")]
    Sparse(faer::sparse::FaerError),
}
