//! Table 1 of the paper (`table-tpe`).

use crate::model::{Figure, Quality};
use crate::FigureError;

/// Computes `table-tpe`.
pub fn figure(_quality: Quality) -> Result<Figure, FigureError> {
    Err(FigureError::NotBuilt("table-tpe"))
}
