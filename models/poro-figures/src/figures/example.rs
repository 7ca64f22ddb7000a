//! Figure 2 of the paper (`example`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `example`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("example"))
}
