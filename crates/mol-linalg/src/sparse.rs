//! Sparse storage: `E = c·M − J` on the Jacobian's pattern plus the diagonal, factorised by
//! faer's left-looking sparse LU with partial pivoting (Gilbert & Peierls, *SIAM J. Sci. Stat.
//! Comput.* 9 (1988) 862–874) after a fill-reducing COLAMD column ordering (Davis, Gilbert,
//! Larimore & Ng, *ACM TOMS* 30 (2004) 353–376).
//!
//! The factorisation is `P E Q = L U` with `Q` the column ordering and `P` the row pivoting.
//! The ordering (faer's symbolic analysis) depends only on the pattern and is computed once, at
//! the first [`factor`](SparseLu::factor); every later call only refactorises the values.
//! A solve is `x = Q U⁻¹ L⁻¹ P b`; both permutations are kept as interchanges so that the solve
//! needs no scratch memory.
//!
//! The simplicial (column by column) variant is used, which suits the narrow, banded-like
//! patterns of method-of-lines Jacobians and exposes the pivots of `U` so that a zero or
//! non-finite pivot is reported as [`LinalgError::Singular`].

use crate::assemble::{check_dims, for_each_nonzero};
use crate::swaps::Swaps;
use crate::{LinalgError, LuScalar};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::lu::simplicial::{
    factorize_simplicial_numeric_lu, factorize_simplicial_numeric_lu_scratch, SimplicialLu,
};
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuSymbolicParams, SymbolicLu};
use faer::sparse::linalg::triangular_solve::{
    solve_unit_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::sparse::linalg::{LuError, SupernodalThreshold};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par};
use mol_core::{MassMatrix, Matrix, SparsityPattern, StructureError};

/// Sparse LU of `E = c·M − J` with its workspace.
pub(crate) struct SparseLu<T: LuScalar> {
    n: usize,
    /// The Jacobian's declared pattern.
    structure: SparsityPattern,
    /// Pattern of `E`: the Jacobian's plus the diagonal.
    pattern: SparsityPattern,
    /// Position in `pattern` of each position of `structure`.
    structure_to_pattern: Vec<usize>,
    /// Position in `pattern` of each diagonal entry.
    diagonal: Vec<usize>,
    values: Vec<T>,
    ordering: Option<Ordering>,
    lu: SimplicialLu<usize, T>,
    row_perm: Vec<usize>,
    row_perm_inv: Vec<usize>,
    row_swaps: Swaps,
    /// `Q`, applied after the triangular solves, as interchanges.
    col_swaps: Swaps,
}

/// The pattern-only part: the column ordering `Q` and the numeric factorisation's scratch.
struct Ordering {
    symbolic: SymbolicLu<usize>,
    scratch: MemBuffer,
}

impl Ordering {
    /// faer's symbolic analysis of the pattern of `a` (COLAMD ordering, simplicial variant);
    /// stores `Q` in `col_swaps`.
    fn analyse<T: LuScalar>(
        a: SparseColMatRef<'_, usize, T>,
        col_swaps: &mut Swaps,
    ) -> Result<Self, LinalgError> {
        let params = LuSymbolicParams {
            supernodal_flop_ratio_threshold: SupernodalThreshold::FORCE_SIMPLICIAL,
            ..Default::default()
        };
        let symbolic = factorize_symbolic_lu(a.symbolic(), params).map_err(LinalgError::Sparse)?;
        col_swaps.set_from_forward(symbolic.col_perm().arrays().1);
        let n = a.nrows();
        let req = factorize_simplicial_numeric_lu_scratch::<usize, T>(n, n);
        let scratch = MemBuffer::try_new(req)
            .map_err(|_| LinalgError::Sparse(faer::sparse::FaerError::OutOfMemory))?;
        Ok(Self { symbolic, scratch })
    }
}

impl<T: LuScalar> SparseLu<T> {
    pub(crate) fn new(n: usize, structure: &SparsityPattern) -> Self {
        let pattern = structure.with_diagonal();
        let structure_to_pattern = structure
            .iter()
            .map(|(i, j)| pattern.position(i, j).unwrap_or(0))
            .collect();
        let diagonal = (0..pattern.dim())
            .map(|i| pattern.position(i, i).unwrap_or(0))
            .collect();
        Self {
            n,
            structure: structure.clone(),
            values: vec![T::from_f64(0.0); pattern.nnz()],
            pattern,
            structure_to_pattern,
            diagonal,
            ordering: None,
            lu: SimplicialLu::new(),
            row_perm: vec![0; n],
            row_perm_inv: vec![0; n],
            row_swaps: Swaps::identity(n),
            col_swaps: Swaps::identity(n),
        }
    }

    /// Assembles `E = c·M − J` and factorises it.
    pub(crate) fn factor(
        &mut self,
        c: T,
        mass: &MassMatrix,
        jac: &Matrix,
    ) -> Result<(), LinalgError> {
        if self.pattern.dim() != self.n {
            return Err(StructureError::DimensionMismatch {
                expected: self.n,
                found: self.pattern.dim(),
            }
            .into());
        }
        check_dims(self.n, mass, jac)?;
        self.assemble(c, mass, jac)?;
        let a = SparseColMatRef::new(
            SymbolicSparseColMatRef::new_checked(
                self.n,
                self.n,
                self.pattern.col_ptr(),
                None,
                self.pattern.row_indices(),
            ),
            &self.values,
        );
        let ordering = match &mut self.ordering {
            Some(ordering) => ordering,
            none => none.insert(Ordering::analyse(a, &mut self.col_swaps)?),
        };
        let col_perm = ordering.symbolic.col_perm();
        let col_fwd = col_perm.arrays().0;
        factorize_simplicial_numeric_lu(
            &mut self.row_perm,
            &mut self.row_perm_inv,
            &mut self.lu,
            a,
            col_perm,
            MemStack::new(&mut ordering.scratch),
        )
        .map_err(|e| match e {
            LuError::SymbolicSingular { index } => LinalgError::Singular {
                column: col_fwd[index],
                pivot: 0.0,
            },
            LuError::Generic(g) => LinalgError::Sparse(g),
        })?;
        // The pivot of step k is the last stored entry of column k of U.
        let u = self.lu.u_factor_unsorted();
        for k in 0..self.n {
            let pivot = u.val_of_col(k).last().copied().unwrap_or(T::from_f64(0.0));
            if !pivot.finite() || pivot.modulus() == 0.0 {
                return Err(LinalgError::Singular {
                    column: col_fwd[k],
                    pivot: pivot.modulus(),
                });
            }
        }
        self.row_swaps.set_from_forward(&self.row_perm);
        Ok(())
    }

    fn assemble(&mut self, c: T, mass: &MassMatrix, jac: &Matrix) -> Result<(), LinalgError> {
        let values = &mut self.values;
        values.fill(T::from_f64(0.0));
        match jac {
            Matrix::Sparse(s) if s.pattern() == &self.structure => {
                for (&k, &v) in self.structure_to_pattern.iter().zip(s.values()) {
                    values[k] = T::from_f64(-v);
                }
            }
            _ => {
                let pattern = &self.pattern;
                for_each_nonzero(jac, |i, j, v| {
                    let k = pattern
                        .position(i, j)
                        .ok_or(StructureError::OutsideStructure { row: i, col: j })?;
                    values[k] -= T::from_f64(v);
                    Ok(())
                })?;
            }
        }
        match mass {
            MassMatrix::Identity => {
                for &k in &self.diagonal {
                    values[k] += c;
                }
            }
            MassMatrix::Diagonal(d) => {
                for (&k, &di) in self.diagonal.iter().zip(d) {
                    values[k] += c * di;
                }
            }
            MassMatrix::General(m) => {
                let pattern = &self.pattern;
                for_each_nonzero(m, |i, j, v| {
                    let k = pattern
                        .position(i, j)
                        .ok_or(StructureError::OutsideStructure { row: i, col: j })?;
                    values[k] += c * v;
                    Ok(())
                })?;
            }
        }
        Ok(())
    }

    /// Solves `E x = b` in place with the factors of the last successful factorisation.
    pub(crate) fn solve_in_place(&self, b: &mut [T]) {
        self.row_swaps.apply(b);
        let n = self.n;
        let mut x: MatMut<'_, T> = MatMut::from_column_major_slice_mut(b, n, 1);
        solve_unit_lower_triangular_in_place(
            self.lu.l_factor_unsorted(),
            Conj::No,
            x.as_mut(),
            Par::Seq,
        );
        solve_upper_triangular_in_place(
            self.lu.u_factor_unsorted(),
            Conj::No,
            x.as_mut(),
            Par::Seq,
        );
        self.col_swaps.apply(b);
    }
}
