//! Assembly and LU factorisation of `E = c·M − J`.

use crate::{LinalgError, LuScalar};
use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::Mat;
use mol_core::{JacobianStructure, MassMatrix, Matrix};

/// The factorised iteration matrix `E = c·M − J` over the scalar `T`.
pub struct IterationMatrix<T: LuScalar> {
    n: usize,
    dense: Mat<T>,
    lu: Option<PartialPivLu<T>>,
}

impl<T: LuScalar> IterationMatrix<T> {
    /// Workspace for systems of dimension `n` whose Jacobian has `structure`.
    pub fn new(n: usize, _structure: &JacobianStructure) -> Self {
        Self {
            n,
            dense: Mat::zeros(n, n),
            lu: None,
        }
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Assembles `E = c·M − J` and factorises it.
    pub fn factor(&mut self, c: T, mass: &MassMatrix, jac: &Matrix) -> Result<(), LinalgError> {
        self.lu = None;
        let n = self.n;
        for j in 0..n {
            for i in 0..n {
                let m = mass.get(i, j);
                let e = T::from_f64(m) * c - T::from_f64(jac.get(i, j));
                self.dense[(i, j)] = e;
            }
        }
        let lu = self.dense.partial_piv_lu();
        let u = lu.U();
        for k in 0..n {
            let p = u[(k, k)];
            if !p.finite() || p.modulus() == 0.0 {
                return Err(LinalgError::Singular {
                    column: k,
                    pivot: p.modulus(),
                });
            }
        }
        self.lu = Some(lu);
        Ok(())
    }

    /// Solves `E x = b` in place.
    pub fn solve_in_place(&self, b: &mut [T]) -> Result<(), LinalgError> {
        let lu = self.lu.as_ref().ok_or(LinalgError::NotFactorised)?;
        let mut col = faer::MatMut::from_column_major_slice_mut(b, self.n, 1);
        lu.solve_in_place(col.as_mut());
        Ok(())
    }
}
