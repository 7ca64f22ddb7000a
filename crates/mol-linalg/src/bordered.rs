//! Bordered band storage: `E = c·M − J` split as `[A B; C D]` with `A` banded and a dense border
//! of width `b` (the shape [`border::detect`](crate::border::detect) finds), factorised by block
//! elimination through the Schur complement of `A` (block LU, Golub & Van Loan, *Matrix
//! Computations*, 4th ed., §3.2; the "bordering algorithm" of H. B. Keller, in *Applications of
//! Bifurcation Theory*, Academic Press 1977, 359–384):
//!
//! ```text
//!     A = P L U (band LU with partial pivoting),   W = A⁻¹ B,   S = D − C W = P_S L_S U_S,
//!     solve:  x₁' = A⁻¹ r₁,   x₂ = S⁻¹ (r₂ − C x₁'),   x₁ = x₁' − W x₂.
//! ```
//!
//! Cost: the band LU `O(n₁ kl (kl + ku))`, `b` band solves, `O(b² n₁)` for `S` and `O(b³)` for
//! its LU; a solve is one band solve plus `O(b n₁)`. Block elimination needs `A` itself to be
//! invertible, which the leading block of a method-of-lines iteration matrix is (its diagonal
//! carries `c`, or a boundary row's own unknown); should its band LU meet a zero pivot all the
//! same, that factorisation falls back to the sparse LU of the whole pattern, so a
//! non-singular `E` is always factorised.

use crate::assemble::{check_dims, for_each_nonzero};
use crate::band_lu::BandLu;
use crate::border::BorderedShape;
use crate::sparse::SparseLu;
use crate::{LinalgError, LuScalar};
use mol_core::{MassMatrix, Matrix, SparsityPattern, StructureError};

/// Block-eliminated LU of a bordered band `E`; see the module documentation.
pub(crate) struct BorderedLu<T: LuScalar> {
    n1: usize,
    b: usize,
    band: BandLu<T>,
    /// `B`, then `W = A⁻¹ B`: column-major `n1 × b`.
    right: Vec<T>,
    /// `C`: row-major `b × n1`.
    bottom: Vec<T>,
    /// `D`, then `S = D − C W`, then its LU factors: column-major `b × b`.
    schur: Vec<T>,
    schur_pivots: Vec<usize>,
    /// The whole pattern, for the sparse fallback.
    pattern: SparsityPattern,
    fallback: Option<Box<SparseLu<T>>>,
    /// Whether the last factorisation is the fallback's.
    fell_back: bool,
}

impl<T: LuScalar> BorderedLu<T> {
    pub(crate) fn new(pattern: &SparsityPattern, shape: BorderedShape) -> Self {
        let n = pattern.dim();
        let b = shape.border;
        let n1 = n - b;
        let zero = T::from_f64(0.0);
        Self {
            n1,
            b,
            band: BandLu::new(n1, shape.lower, shape.upper),
            right: vec![zero; n1 * b],
            bottom: vec![zero; b * n1],
            schur: vec![zero; b * b],
            schur_pivots: vec![0; b],
            pattern: pattern.clone(),
            fallback: None,
            fell_back: false,
        }
    }

    /// Assembles `E = c·M − J` and factorises it.
    pub(crate) fn factor(
        &mut self,
        c: T,
        mass: &MassMatrix,
        jac: &Matrix,
    ) -> Result<(), LinalgError> {
        check_dims(self.n1 + self.b, mass, jac)?;
        self.fell_back = false;
        self.assemble(c, mass, jac)?;
        match self.band.factor() {
            Ok(()) => {}
            Err(LinalgError::Singular { .. }) => {
                let n = self.n1 + self.b;
                let pattern = &self.pattern;
                let lu = self
                    .fallback
                    .get_or_insert_with(|| Box::new(SparseLu::new(n, pattern)));
                lu.factor(c, mass, jac)?;
                self.fell_back = true;
                return Ok(());
            }
            Err(e) => return Err(e),
        }
        let (n1, b) = (self.n1, self.b);
        for col in self.right.chunks_exact_mut(n1) {
            self.band.solve_in_place(col);
        }
        for col in 0..b {
            for row in 0..b {
                let cw: T = (0..n1).fold(T::from_f64(0.0), |s, k| {
                    s + self.bottom[row * n1 + k] * self.right[col * n1 + k]
                });
                self.schur[col * b + row] -= cw;
            }
        }
        factor_dense(&mut self.schur, &mut self.schur_pivots, b).map_err(|column| {
            LinalgError::Singular {
                column: n1 + column,
                pivot: 0.0,
            }
        })
    }

    fn assemble(&mut self, c: T, mass: &MassMatrix, jac: &Matrix) -> Result<(), StructureError> {
        let zero = T::from_f64(0.0);
        self.band.clear();
        self.right.fill(zero);
        self.bottom.fill(zero);
        self.schur.fill(zero);
        for_each_nonzero(jac, |i, j, v| self.place(i, j, T::from_f64(-v)))?;
        match mass {
            MassMatrix::Identity => {
                for i in 0..self.n1 + self.b {
                    self.place(i, i, c)?;
                }
            }
            MassMatrix::Diagonal(d) => {
                for (i, &di) in d.iter().enumerate() {
                    self.place(i, i, c * di)?;
                }
            }
            MassMatrix::General(m) => for_each_nonzero(m, |i, j, v| self.place(i, j, c * v))?,
        }
        Ok(())
    }

    /// Adds `v` to entry `(i, j)` of `E`, in whichever block holds it.
    fn place(&mut self, i: usize, j: usize, v: T) -> Result<(), StructureError> {
        let (n1, b) = (self.n1, self.b);
        match (i < n1, j < n1) {
            (true, true) => self.band.add(i, j, v),
            (true, false) => {
                self.right[(j - n1) * n1 + i] += v;
                Ok(())
            }
            (false, true) => {
                self.bottom[(i - n1) * n1 + j] += v;
                Ok(())
            }
            (false, false) => {
                self.schur[(j - n1) * b + (i - n1)] += v;
                Ok(())
            }
        }
    }

    /// Solves `E x = r` in place with the factors of the last successful factorisation.
    pub(crate) fn solve_in_place(&self, r: &mut [T]) {
        if self.fell_back {
            if let Some(lu) = &self.fallback {
                lu.solve_in_place(r);
            }
            return;
        }
        let (n1, b) = (self.n1, self.b);
        let (x1, x2) = r.split_at_mut(n1);
        self.band.solve_in_place(x1);
        for (row, x) in x2.iter_mut().enumerate() {
            let cx: T = (0..n1).fold(T::from_f64(0.0), |s, k| {
                s + self.bottom[row * n1 + k] * x1[k]
            });
            *x -= cx;
        }
        solve_dense(&self.schur, &self.schur_pivots, b, x2);
        for (col, &xc) in x2.iter().enumerate() {
            for (x, &w) in x1.iter_mut().zip(&self.right[col * n1..(col + 1) * n1]) {
                *x -= w * xc;
            }
        }
    }
}

/// In-place LU with partial pivoting of the column-major `n × n` matrix `a` (right-looking,
/// unblocked: the border is small); `pivots[k]` is the row interchanged with row `k`. A zero or
/// non-finite pivot returns its column.
fn factor_dense<T: LuScalar>(a: &mut [T], pivots: &mut [usize], n: usize) -> Result<(), usize> {
    for k in 0..n {
        let p = (k..n)
            .max_by(|&x, &y| {
                a[k * n + x]
                    .modulus_sq()
                    .total_cmp(&a[k * n + y].modulus_sq())
            })
            .unwrap_or(k);
        pivots[k] = p;
        let pivot = a[k * n + p];
        if !pivot.finite() || pivot.modulus_sq() == 0.0 {
            return Err(k);
        }
        if p != k {
            for col in 0..n {
                a.swap(col * n + k, col * n + p);
            }
        }
        let inv = T::from_f64(1.0) / pivot;
        for row in k + 1..n {
            a[k * n + row] *= inv;
        }
        for col in k + 1..n {
            let u = a[col * n + k];
            for row in k + 1..n {
                let l = a[k * n + row];
                a[col * n + row] -= l * u;
            }
        }
    }
    Ok(())
}

/// Solves `A x = r` in place with the factors of [`factor_dense`].
fn solve_dense<T: LuScalar>(lu: &[T], pivots: &[usize], n: usize, r: &mut [T]) {
    for k in 0..n {
        r.swap(k, pivots[k]);
    }
    for col in 0..n {
        let x = r[col];
        for row in col + 1..n {
            r[row] -= lu[col * n + row] * x;
        }
    }
    for col in (0..n).rev() {
        let inverse = T::from_f64(1.0) / lu[col * n + col];
        r[col] *= inverse;
        let x = r[col];
        for row in 0..col {
            r[row] -= lu[col * n + row] * x;
        }
    }
}
