//! Figure 14 of the paper (`transition`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `transition`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("transition"))
}
