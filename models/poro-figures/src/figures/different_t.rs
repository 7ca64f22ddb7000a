//! Figure 5 of the paper (`different-t`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `different-t`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("different-t"))
}
