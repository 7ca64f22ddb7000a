//! Figure 17 of the paper (`mechanics-constitutive`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `mechanics-constitutive`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("mechanics-constitutive"))
}
