//! Figure 16 of the paper (`tolerances`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `tolerances`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("tolerances"))
}
