//! Figure 11 of the paper (`different-phi0`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `different-phi0`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("different-phi0"))
}
