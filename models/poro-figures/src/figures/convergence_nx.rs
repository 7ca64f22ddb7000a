//! Figure 15 of the paper (`convergence-nx`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `convergence-nx`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("convergence-nx"))
}
