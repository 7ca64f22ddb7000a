//! Figure 9 of the paper (`localisation-a`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `localisation-a`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("localisation-a"))
}
