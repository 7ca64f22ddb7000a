//! Figure 8 of the paper (`different-a`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `different-a`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("different-a"))
}
