//! Errors raised when a discretisation or a semi-discrete system is built.
//!
//! Evaluation-time failures (a state outside the model's domain) are not here: they are
//! [`mol_core::StateRefused`], which the integrators handle by shrinking the step.

use thiserror::Error;

/// A discretisation or semi-discrete system that cannot be built as asked.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpaceError {
    /// Too few points or cells for the method.
    #[error("{what}: {found} given, at least {minimum} needed")]
    TooFew {
        /// What was counted, e.g. `"Chebyshev degree"` or `"cells"`.
        what: &'static str,
        found: usize,
        minimum: usize,
    },
    /// A parameter outside its allowed range.
    #[error("invalid {name} = {value}: must be {allowed}")]
    InvalidParameter {
        name: &'static str,
        value: f64,
        allowed: &'static str,
    },
    /// Grid faces that are not strictly increasing from 0 to 1.
    #[error("grid face {index} = {value}: faces must increase strictly from 0 to 1")]
    InvalidGrid { index: usize, value: f64 },
    /// A vector of the wrong length.
    #[error("length mismatch: expected {expected}, found {found}")]
    DimensionMismatch { expected: usize, found: usize },
    /// The law refused the initial state, or the algebraic boundary rows could not be made
    /// consistent with it.
    #[error("initial state: {0}")]
    InitialState(#[from] mol_core::StateRefused),
    /// A boundary condition that the system or the discretisation cannot take.
    #[error("condition on field {field} at the {side:?} end: {reason}")]
    InvalidCondition {
        side: crate::Side,
        field: usize,
        reason: &'static str,
    },
    /// Newton's method for consistent algebraic boundary values did not converge.
    #[error(
        "consistent boundary values not found: residual {residual} after {iterations} iterations"
    )]
    Inconsistent { residual: f64, iterations: usize },
}
