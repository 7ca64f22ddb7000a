//! Figure 4 of the paper (`logar-qs`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `logar-qs`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("logar-qs"))
}
