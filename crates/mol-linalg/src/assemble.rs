//! Shared pieces of the assembly of `E = c·M − J`: dimension checks and a walk over the stored
//! nonzeros of a [`Matrix`] in any storage.
//!
//! Each factorisation assembles `E` in its own storage. When the Jacobian (or a general mass
//! matrix) already has that storage, the factorisation copies it directly; otherwise it walks the
//! nonzeros with [`for_each_nonzero`] and places each one, reporting a nonzero that its storage
//! cannot hold as [`StructureError::OutsideStructure`]. Zeros outside the storage are harmless
//! and skipped.

use crate::LinalgError;
use mol_core::{MassMatrix, Matrix, StructureError};

/// Checks that the mass and the Jacobian both have dimension `n`.
pub(crate) fn check_dims(n: usize, mass: &MassMatrix, jac: &Matrix) -> Result<(), LinalgError> {
    mass.validate(n)?;
    if jac.dim() != n {
        return Err(StructureError::DimensionMismatch {
            expected: n,
            found: jac.dim(),
        }
        .into());
    }
    Ok(())
}

/// Calls `place(row, col, value)` for every stored entry of `m` that is not zero.
pub(crate) fn for_each_nonzero(
    m: &Matrix,
    mut place: impl FnMut(usize, usize, f64) -> Result<(), StructureError>,
) -> Result<(), StructureError> {
    match m {
        Matrix::Dense(d) => {
            for j in 0..d.ncols() {
                for (i, &v) in d.col_as_slice(j).iter().enumerate() {
                    if v != 0.0 {
                        place(i, j, v)?;
                    }
                }
            }
        }
        Matrix::Banded(b) => {
            for j in 0..b.dim() {
                for i in b.column_rows(j) {
                    let v = b.get(i, j);
                    if v != 0.0 {
                        place(i, j, v)?;
                    }
                }
            }
        }
        Matrix::Sparse(s) => {
            let p = s.pattern();
            for (k, (i, j)) in p.iter().enumerate() {
                let v = s.values()[k];
                if v != 0.0 {
                    place(i, j, v)?;
                }
            }
        }
    }
    Ok(())
}
