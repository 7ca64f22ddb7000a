//! Figure 6 of the paper (`localisation-t`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `localisation-t`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("localisation-t"))
}
