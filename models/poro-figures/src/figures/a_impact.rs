//! Figure 7 of the paper (`a-impact`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `a-impact`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("a-impact"))
}
