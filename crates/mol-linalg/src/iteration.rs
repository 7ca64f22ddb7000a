//! Assembly and LU factorisation of `E = c·M − J`, in the storage the Jacobian's structure
//! calls for.
//!
//! | structure | storage and factorisation | cost of one factorisation |
//! |---|---|---|
//! | `Dense` | `n × n` matrix, faer's blocked LU with partial pivoting, in place | `2n³/3` flops |
//! | `Banded { lower, upper }` | compact band LU with partial pivoting, `lower` extra rows for the fill-in of `U` (LAPACK `dgbtrf` storage) | `O(n·lower·(lower + upper))` |
//! | `Sparse(pattern)` | pattern ∪ diagonal, faer's simplicial sparse LU after a COLAMD column ordering computed once per pattern | depends on the fill |
//! | `Sparse(pattern)` of a band plus a dense border of width `b` (found by [`crate::border`]) | band LU of the leading block, dense LU of its Schur complement ([`crate::bordered`]) | `O(n·kl·(kl + ku) + b²·n + b³)` |
//!
//! On a band the compact band LU factorises and solves faster than faer's sparse LU on the
//! band's pattern and far faster than the dense LU (`benches/band_vs_sparse.rs`; the figures
//! are in `docs/benchmarks.md`), so `Banded` always selects it.

use crate::banded::BandedLu;
use crate::bordered::BorderedLu;
use crate::dense::DenseLu;
use crate::sparse::SparseLu;
use crate::{LinalgError, LuScalar};
use mol_core::{JacobianStructure, MassMatrix, Matrix, StructureError};

/// The factorised iteration matrix `E = c·M − J` over the scalar `T`.
pub struct IterationMatrix<T: LuScalar> {
    n: usize,
    backend: Backend<T>,
    factorised: bool,
}

enum Backend<T: LuScalar> {
    Dense(DenseLu<T>),
    Banded(BandedLu<T>),
    Sparse(Box<SparseLu<T>>),
    Bordered(Box<BorderedLu<T>>),
}

impl<T: LuScalar> IterationMatrix<T> {
    /// Workspace for systems of dimension `n` whose Jacobian has `structure`. All storage is
    /// allocated here (for a sparse structure, the ordering and the factors' storage are
    /// allocated at the first [`factor`](Self::factor)); a structure inconsistent with `n` is
    /// reported by `factor`.
    pub fn new(n: usize, structure: &JacobianStructure) -> Self {
        let backend = match structure {
            JacobianStructure::Dense => Backend::Dense(DenseLu::new(n)),
            JacobianStructure::Banded { lower, upper } => {
                Backend::Banded(BandedLu::new(n, *lower, *upper))
            }
            JacobianStructure::Sparse(p) => match crate::border::detect(p) {
                Some(shape) if p.dim() == n => {
                    Backend::Bordered(Box::new(BorderedLu::new(p, shape)))
                }
                _ => Backend::Sparse(Box::new(SparseLu::new(n, p))),
            },
        };
        Self {
            n,
            backend,
            factorised: false,
        }
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Which storage `E` is factorised in: `"dense"`, `"banded"`, `"sparse"` or
    /// `"bordered-band"`.
    pub fn storage_name(&self) -> &'static str {
        match self.backend {
            Backend::Dense(_) => "dense",
            Backend::Banded(_) => "banded",
            Backend::Sparse(_) => "sparse",
            Backend::Bordered(_) => "bordered-band",
        }
    }

    /// Assembles `E = c·M − J` and factorises it. `jac` is normally in the storage of the
    /// structure given to [`new`](Self::new); another storage is accepted provided its nonzeros
    /// (and those of a general `mass`) lie inside that structure. On error the previous
    /// factorisation is discarded.
    pub fn factor(&mut self, c: T, mass: &MassMatrix, jac: &Matrix) -> Result<(), LinalgError> {
        self.factorised = false;
        match &mut self.backend {
            Backend::Dense(lu) => lu.factor(c, mass, jac)?,
            Backend::Banded(lu) => lu.factor(c, mass, jac)?,
            Backend::Sparse(lu) => lu.factor(c, mass, jac)?,
            Backend::Bordered(lu) => lu.factor(c, mass, jac)?,
        }
        self.factorised = true;
        Ok(())
    }

    /// Solves `E x = b` in place.
    pub fn solve_in_place(&self, b: &mut [T]) -> Result<(), LinalgError> {
        if !self.factorised {
            return Err(LinalgError::NotFactorised);
        }
        if b.len() != self.n {
            return Err(StructureError::DimensionMismatch {
                expected: self.n,
                found: b.len(),
            }
            .into());
        }
        match &self.backend {
            Backend::Dense(lu) => lu.solve_in_place(b),
            Backend::Banded(lu) => lu.solve_in_place(b),
            Backend::Sparse(lu) => lu.solve_in_place(b),
            Backend::Bordered(lu) => lu.solve_in_place(b),
        }
        Ok(())
    }
}
