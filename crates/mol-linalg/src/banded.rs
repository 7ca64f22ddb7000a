//! Band storage: `E = c·M − J` assembled directly into the compact band LU of [`BandLu`].
//!
//! For a Jacobian with `kl` sub- and `ku` super-diagonals, `E` has the same band provided the
//! mass matrix does: `M = I` and diagonal `M` always do; a general `M` must have its nonzeros
//! inside the band (a nonzero outside is reported as `StructureError::OutsideStructure`). A
//! Jacobian in [`BandMatrix`] storage whose band fits is copied column by column; any other
//! storage is walked entry by entry.

use crate::assemble::{check_dims, for_each_nonzero};
use crate::band_lu::BandLu;
use crate::{LinalgError, LuScalar};
use mol_core::{BandMatrix, MassMatrix, Matrix};

/// Banded LU of `E = c·M − J`.
pub(crate) struct BandedLu<T: LuScalar> {
    n: usize,
    lu: BandLu<T>,
}

impl<T: LuScalar> BandedLu<T> {
    pub(crate) fn new(n: usize, lower: usize, upper: usize) -> Self {
        // A band wider than the matrix is the full matrix: clamp so that storage stays O(n²).
        let top = n.saturating_sub(1);
        Self {
            n,
            lu: BandLu::new(n, lower.min(top), upper.min(top)),
        }
    }

    /// Assembles `E = c·M − J` and factorises it.
    pub(crate) fn factor(
        &mut self,
        c: T,
        mass: &MassMatrix,
        jac: &Matrix,
    ) -> Result<(), LinalgError> {
        check_dims(self.n, mass, jac)?;
        self.lu.clear();
        match jac {
            Matrix::Banded(b) if self.fits(b) => self.add_band(b, T::from_f64(-1.0)),
            _ => for_each_nonzero(jac, |i, j, v| self.lu.add(i, j, T::from_f64(-v)))?,
        }
        match mass {
            MassMatrix::Identity => {
                for i in 0..self.n {
                    self.lu.add(i, i, c)?;
                }
            }
            MassMatrix::Diagonal(d) => {
                for (i, &di) in d.iter().enumerate() {
                    self.lu.add(i, i, c * di)?;
                }
            }
            MassMatrix::General(Matrix::Banded(b)) if self.fits(b) => self.add_band(b, c),
            MassMatrix::General(m) => for_each_nonzero(m, |i, j, v| self.lu.add(i, j, c * v))?,
        }
        self.lu.factor()
    }

    /// Whether the band of `b` lies inside the band of `E`.
    fn fits(&self, b: &BandMatrix) -> bool {
        b.dim() == self.n && b.lower() <= self.lu.lower() && b.upper() <= self.lu.upper()
    }

    /// Adds `scale · b` to the stored matrix; `b` must [`fit`](Self::fits).
    fn add_band(&mut self, b: &BandMatrix, scale: T) {
        let ld = b.leading_dim();
        let data = b.data();
        for j in 0..self.n {
            let rows = b.column_rows(j);
            let first = rows.start;
            let src_start = j * ld + b.upper() + first - j;
            let src = &data[src_start..src_start + rows.len()];
            let dst = self.lu.column_from(first, j, rows.len());
            for (d, &s) in dst.iter_mut().zip(src) {
                *d += scale * s;
            }
        }
    }

    /// Solves `E x = b` in place with the factors of the last successful factorisation.
    pub(crate) fn solve_in_place(&self, b: &mut [T]) {
        self.lu.solve_in_place(b);
    }
}
