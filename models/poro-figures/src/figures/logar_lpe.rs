//! Figure 3 of the paper (`logar-lpe`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `logar-lpe`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("logar-lpe"))
}
