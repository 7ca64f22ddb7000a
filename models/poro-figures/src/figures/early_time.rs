//! Figure 13 of the paper (`early-time`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `early-time`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("early-time"))
}
