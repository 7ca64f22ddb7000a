//! Figure 10 of the paper (`phi0-impact`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `phi0-impact`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("phi0-impact"))
}
