//! Dense storage: `E = c·M − J` assembled into a reused `n × n` column-major matrix and
//! factorised in place by faer's blocked LU with partial pivoting, `P E = L U`
//! (Golub & Van Loan, *Matrix Computations*, 4th ed., §3.4; LAPACK `dgetrf`).
//!
//! No memory is allocated after construction: the factors overwrite the assembled matrix, the
//! row permutation is kept as interchanges ([`Swaps`]), and a solve is `b ← P b`, then the unit
//! lower and the upper triangular solves, all in place.

use crate::assemble::{check_dims, for_each_nonzero};
use crate::swaps::Swaps;
use crate::{LinalgError, LuScalar};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::factor::{lu_in_place, lu_in_place_scratch};
use faer::linalg::triangular_solve::{
    solve_unit_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, MatMut, Par};
use mol_core::{MassMatrix, Matrix};

/// Dense LU of `E = c·M − J` with its workspace.
pub(crate) struct DenseLu<T: LuScalar> {
    lu: Mat<T>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    swaps: Swaps,
    scratch: MemBuffer,
}

impl<T: LuScalar> DenseLu<T> {
    pub(crate) fn new(n: usize) -> Self {
        let req = lu_in_place_scratch::<usize, T>(n, n, Par::Seq, Default::default());
        Self {
            lu: Mat::zeros(n, n),
            perm: vec![0; n],
            perm_inv: vec![0; n],
            swaps: Swaps::identity(n),
            scratch: MemBuffer::new(req),
        }
    }

    /// Assembles `E = c·M − J` and factorises it.
    pub(crate) fn factor(
        &mut self,
        c: T,
        mass: &MassMatrix,
        jac: &Matrix,
    ) -> Result<(), LinalgError> {
        let n = self.lu.nrows();
        check_dims(n, mass, jac)?;
        self.assemble(c, mass, jac)?;
        lu_in_place(
            self.lu.as_mut(),
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
            MemStack::new(&mut self.scratch),
            Default::default(),
        );
        for k in 0..n {
            let p = self.lu[(k, k)];
            if !p.finite() || p.modulus() == 0.0 {
                return Err(LinalgError::Singular {
                    column: k,
                    pivot: p.modulus(),
                });
            }
        }
        self.swaps.set_from_forward(&self.perm);
        Ok(())
    }

    fn assemble(&mut self, c: T, mass: &MassMatrix, jac: &Matrix) -> Result<(), LinalgError> {
        let n = self.lu.nrows();
        let e = &mut self.lu;
        match jac {
            Matrix::Dense(j) => {
                for col in 0..n {
                    let src = j.col_as_slice(col);
                    for (row, dst) in e.col_as_slice_mut(col).iter_mut().enumerate() {
                        *dst = T::from_f64(-src[row]);
                    }
                }
            }
            _ => {
                e.fill(T::from_f64(0.0));
                for_each_nonzero(jac, |i, j, v| {
                    e[(i, j)] = T::from_f64(-v);
                    Ok(())
                })?;
            }
        }
        match mass {
            MassMatrix::Identity => {
                for i in 0..n {
                    e[(i, i)] += c;
                }
            }
            MassMatrix::Diagonal(d) => {
                for i in 0..n {
                    e[(i, i)] += c * d[i];
                }
            }
            MassMatrix::General(m) => for_each_nonzero(m, |i, j, v| {
                e[(i, j)] += c * v;
                Ok(())
            })?,
        }
        Ok(())
    }

    /// Solves `E x = b` in place with the factors of the last successful [`factor`](Self::factor).
    pub(crate) fn solve_in_place(&self, b: &mut [T]) {
        self.swaps.apply(b);
        let n = self.lu.nrows();
        let mut x: MatMut<'_, T> = MatMut::from_column_major_slice_mut(b, n, 1);
        solve_unit_lower_triangular_in_place(self.lu.as_ref(), x.as_mut(), Par::Seq);
        solve_upper_triangular_in_place(self.lu.as_ref(), x.as_mut(), Par::Seq);
    }
}
