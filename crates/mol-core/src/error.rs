//! Errors of the problem interface.

use thiserror::Error;

/// A right-hand side (or Jacobian) refusing a state it cannot evaluate, e.g. a porosity outside
/// (0, 1) or a negative concentration under a square root. The integrators treat a refusal as a
/// failed step: they shrink the step and retry, and report
/// a persistent refusal as a typed error carrying this value.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[error("state refused at component {index}: value {value} ({reason})")]
pub struct StateRefused {
    /// Component of `y` (or of a derived field) that is out of range.
    pub index: usize,
    /// The offending value.
    pub value: f64,
    /// What the allowed range is, e.g. `"porosity must lie in (0, 1)"`.
    pub reason: &'static str,
}

/// Inconsistent matrix structure: a pattern that is malformed or a value outside the pattern.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum StructureError {
    /// A sparsity pattern's column pointers or row indices are malformed.
    #[error("sparsity pattern of dimension {n}: {reason}")]
    MalformedPattern {
        /// Dimension of the pattern.
        n: usize,
        /// What is malformed.
        reason: &'static str,
    },
    /// An entry that the structure does not hold was written.
    #[error("entry ({row}, {col}) lies outside the declared structure")]
    OutsideStructure {
        /// Row of the entry.
        row: usize,
        /// Column of the entry.
        col: usize,
    },
    /// Two objects that must have the same dimension do not.
    #[error("dimension mismatch: expected {expected}, found {found}")]
    DimensionMismatch {
        /// The dimension required.
        expected: usize,
        /// The dimension given.
        found: usize,
    },
    /// A band width larger than the matrix allows.
    #[error("band widths lower = {lower}, upper = {upper} exceed dimension {n}")]
    BandTooWide {
        /// Dimension of the matrix.
        n: usize,
        /// Sub-diagonals declared.
        lower: usize,
        /// Super-diagonals declared.
        upper: usize,
    },
}
