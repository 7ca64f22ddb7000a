//! Constant mass matrix `M` of `M y' = f(t, y)`.
//!
//! A zero on the diagonal of a [`MassMatrix::Diagonal`] makes that row algebraic,
//! `0 = f_i(t, y)`: the system is then a semi-explicit index-1 DAE, which BDF and Radau IIA
//! integrate directly (as ode15s and RADAU5 do) provided the initial state is consistent.

use crate::{Matrix, StructureError};

/// Constant mass matrix.
#[derive(Debug, Clone, Default)]
pub enum MassMatrix {
    /// `M = I` (an ODE).
    #[default]
    Identity,
    /// `M = diag(d)`; zeros mark algebraic rows.
    Diagonal(Vec<f64>),
    /// A general constant matrix. Its nonzeros must lie inside the Jacobian's structure, so
    /// that `c·M − J` has the Jacobian's storage.
    General(Matrix),
}

impl MassMatrix {
    /// Checks the dimension against `n`.
    pub fn validate(&self, n: usize) -> Result<(), StructureError> {
        let found = match self {
            MassMatrix::Identity => return Ok(()),
            MassMatrix::Diagonal(d) => d.len(),
            MassMatrix::General(m) => m.dim(),
        };
        if found == n {
            Ok(())
        } else {
            Err(StructureError::DimensionMismatch { expected: n, found })
        }
    }

    /// Whether `M = I`.
    pub fn is_identity(&self) -> bool {
        matches!(self, MassMatrix::Identity)
    }

    /// `out = M x`.
    pub fn mul_vec(&self, x: &[f64], out: &mut [f64]) {
        match self {
            MassMatrix::Identity => out.copy_from_slice(x),
            MassMatrix::Diagonal(d) => {
                for ((o, &xi), &di) in out.iter_mut().zip(x).zip(d) {
                    *o = di * xi;
                }
            }
            MassMatrix::General(m) => m.mul_vec(x, out),
        }
    }

    /// Indices of the algebraic rows of a diagonal mass matrix (zero diagonal entries).
    /// Identity and general mass matrices report none.
    pub fn algebraic_rows(&self) -> Vec<usize> {
        match self {
            MassMatrix::Diagonal(d) => (0..d.len()).filter(|&i| d[i] == 0.0).collect(),
            _ => Vec::new(),
        }
    }

    /// Entry `(row, col)`.
    pub fn get(&self, row: usize, col: usize) -> f64 {
        match self {
            MassMatrix::Identity => f64::from(u8::from(row == col)),
            MassMatrix::Diagonal(d) => {
                if row == col {
                    d[row]
                } else {
                    0.0
                }
            }
            MassMatrix::General(m) => m.get(row, col),
        }
    }
}
