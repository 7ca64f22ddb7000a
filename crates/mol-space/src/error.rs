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
        /// How many were given.
        found: usize,
        /// The fewest the method accepts.
        minimum: usize,
    },
    /// A parameter outside its allowed range.
    #[error("invalid {name} = {value}: must be {allowed}")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The allowed range, in words.
        allowed: &'static str,
    },
    /// Grid faces that are not strictly increasing from 0 to 1.
    #[error("grid face {index} = {value}: faces must increase strictly from 0 to 1")]
    InvalidGrid {
        /// Index of the first face out of order.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A vector of the wrong length.
    #[error("length mismatch: expected {expected}, found {found}")]
    DimensionMismatch {
        /// The length the system needs.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// The law refused the initial state, or the algebraic boundary rows could not be made
    /// consistent with it.
    #[error("initial state: {0}")]
    InitialState(#[from] mol_core::StateRefused),
    /// A boundary condition that the system or the discretisation cannot take.
    #[error("condition on field {field} at the {side:?} end: {reason}")]
    InvalidCondition {
        /// The end of the interval.
        side: crate::Side,
        /// The field, counted from 0.
        field: usize,
        /// Why the condition cannot be taken.
        reason: &'static str,
    },
    /// Newton's method for consistent algebraic boundary values did not converge.
    #[error(
        "consistent boundary values not found: residual {residual} after {iterations} iterations"
    )]
    Inconsistent {
        /// Largest absolute residual of the algebraic rows at the last iterate.
        residual: f64,
        /// Newton iterations taken.
        iterations: usize,
    },
}
