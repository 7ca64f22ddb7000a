//! Errors of the linear algebra layer.

use thiserror::Error;

/// Failure to factorise or solve with the iteration matrix.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LinalgError {
    /// A zero or non-finite pivot: `c·M − J` is (numerically) singular.
    #[error("iteration matrix is singular: pivot {pivot} at column {column}")]
    Singular { column: usize, pivot: f64 },
    /// `solve` called before a successful `factor`.
    #[error("solve called before the iteration matrix was factorised")]
    NotFactorised,
    /// Inconsistent dimensions or structure.
    #[error(transparent)]
    Structure(#[from] mol_core::StructureError),
}
