//! Figure 12 of the paper (`constitutive`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `constitutive`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("constitutive"))
}
