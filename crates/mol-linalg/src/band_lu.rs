//! Compact banded LU with partial pivoting, real or complex (LAPACK `dgbtf2`/`dgbtrs` style).
//!
//! # Storage
//!
//! An `n × n` matrix `A` with `kl` sub- and `ku` super-diagonals is held column by column with
//! leading dimension `ld = 2·kl + ku + 1`: entry `(i, j)` sits in row `kv + i − j` of column `j`,
//! `kv = kl + ku`, i.e. at `ab[j·ld + kv + i − j]`. Rows `0..kl` of each column start out zero:
//! they receive the fill-in of the factorisation.
//!
//! # Fill-in
//!
//! Gaussian elimination with partial pivoting, `P A = L U`, may swap row `j` with any row
//! `j + p`, `p ≤ kl`, whose entries reach column `j + p + ku`. Hence `U` has bandwidth
//! `kl + ku` — the `kl` extra super-diagonals above — while `L` keeps `kl` sub-diagonals
//! (Golub & Van Loan, *Matrix Computations*, 4th ed., §4.3, band Gaussian elimination with
//! partial pivoting; LAPACK `dgbtrf`).
//! The multipliers of `L` overwrite the sub-diagonal part of column `j`; `ipiv[j]` records
//! the row interchanged with row `j` at step `j`, as in LAPACK.
//!
//! Step `j` costs `O(kl·(kl + ku))`, so the factorisation is `O(n·kl·(kl + ku))` and a solve
//! `O(n·(2·kl + ku))`. The loop is unblocked (`dgbtf2`), which suits narrow bands (blocking
//! pays off only when `kl` is large); the reciprocal pivots are stored so that a solve only
//! multiplies.

use crate::{LinalgError, LuScalar};
use mol_core::StructureError;

/// Banded LU factors (or, before [`factor`](BandLu::factor), the assembled matrix).
#[derive(Debug, Clone)]
pub(crate) struct BandLu<T: LuScalar> {
    n: usize,
    kl: usize,
    ku: usize,
    ld: usize,
    ab: Vec<T>,
    ipiv: Vec<usize>,
    inv_pivots: Vec<T>,
    /// `u_last[j]`: last column in which row `j` of `U` may be nonzero (`≤ j + kl + ku`).
    u_last: Vec<usize>,
}

impl<T: LuScalar> BandLu<T> {
    /// Zero `n × n` band matrix with `kl` sub- and `ku` super-diagonals.
    pub(crate) fn new(n: usize, kl: usize, ku: usize) -> Self {
        let ld = 2 * kl + ku + 1;
        Self {
            n,
            kl,
            ku,
            ld,
            ab: vec![T::from_f64(0.0); n * ld],
            ipiv: vec![0; n],
            inv_pivots: vec![T::from_f64(0.0); n],
            u_last: vec![0; n],
        }
    }

    /// Number of sub-diagonals.
    pub(crate) fn lower(&self) -> usize {
        self.kl
    }

    /// Number of super-diagonals (before fill-in).
    pub(crate) fn upper(&self) -> usize {
        self.ku
    }

    /// Sets every stored entry, fill-in rows included, to zero.
    pub(crate) fn clear(&mut self) {
        self.ab.fill(T::from_f64(0.0));
    }

    /// Whether `(i, j)` lies inside the (original) band.
    pub(crate) fn in_band(&self, i: usize, j: usize) -> bool {
        i < self.n && j < self.n && i + self.ku >= j && i <= j + self.kl
    }

    /// Storage index of `(i, j)`, which must lie inside the band.
    #[inline]
    fn index(&self, i: usize, j: usize) -> usize {
        j * self.ld + self.kl + self.ku + i - j
    }

    /// Adds `v` to entry `(i, j)`, which must lie inside the band.
    pub(crate) fn add(&mut self, i: usize, j: usize, v: T) -> Result<(), StructureError> {
        if !self.in_band(i, j) {
            return Err(StructureError::OutsideStructure { row: i, col: j });
        }
        let k = self.index(i, j);
        self.ab[k] += v;
        Ok(())
    }

    /// The stored rows `first..first + len` of column `j`, starting at entry `(first, j)`, which
    /// must lie inside the band; the caller keeps `first + len` inside the band too.
    pub(crate) fn column_from(&mut self, first: usize, j: usize, len: usize) -> &mut [T] {
        let k = self.index(first, j);
        &mut self.ab[k..k + len]
    }

    /// Factorises the stored matrix in place, `P A = L U`.
    pub(crate) fn factor(&mut self) -> Result<(), LinalgError> {
        let (n, kl, ld) = (self.n, self.kl, self.ld);
        let kv = self.kl + self.ku;
        // Last column touched by the interchanges and updates so far.
        let mut ju = 0;
        for j in 0..n {
            let km = kl.min(n - 1 - j);
            let col = j * ld;
            let jp = pivot_offset(&self.ab[col + kv..=col + kv + km]);
            self.ipiv[j] = j + jp;
            let pivot = self.ab[col + kv + jp];
            if !pivot.finite() || pivot.modulus_sq() == 0.0 {
                return Err(LinalgError::Singular {
                    column: j,
                    pivot: pivot.modulus(),
                });
            }
            ju = ju.max((j + self.ku + jp).min(n - 1));
            // Row j of U is the pivot row: its entries reach column j + jp + ku, or ju from
            // the updates of earlier steps.
            self.u_last[j] = ju;
            if jp != 0 {
                for c in j..=ju {
                    let top = c * ld + kv + j - c;
                    self.ab.swap(top, top + jp);
                }
            }
            let inv = T::from_f64(1.0) / pivot;
            self.inv_pivots[j] = inv;
            if km == 0 {
                continue;
            }
            let (left, right) = self.ab.split_at_mut(col + ld);
            let multipliers = &mut left[col + kv + 1..=col + kv + km];
            for l in multipliers.iter_mut() {
                *l *= inv;
            }
            for c in j + 1..=ju {
                // Column c of the trailing matrix, from row j (storage row kv + j − c).
                let start = (c - j - 1) * ld + kv + j - c;
                let (u_jc, below) = right[start..=start + km].split_at_mut(1);
                let u = u_jc[0];
                if u.modulus_sq() != 0.0 {
                    for (a, &l) in below.iter_mut().zip(multipliers.iter()) {
                        *a -= l * u;
                    }
                }
            }
        }
        Ok(())
    }

    /// Solves `A x = b` in place with the factors of a successful [`factor`](Self::factor).
    pub(crate) fn solve_in_place(&self, b: &mut [T]) {
        if self.kl == 1 && self.ku == 1 {
            return self.solve_tridiagonal(b);
        }
        let (n, kl, ld) = (self.n, self.kl, self.ld);
        let kv = self.kl + self.ku;
        // b ← L⁻¹ P b, interchanges and eliminations interleaved as in the factorisation.
        if kl > 0 {
            for j in 0..n.saturating_sub(1) {
                let km = kl.min(n - 1 - j);
                // Unconditional (a no-op when p = j): a branch would be mispredicted on every
                // irregular pivot sequence. `bj` stays in a register instead of being re-read.
                let current = b[j];
                let bj = core::mem::replace(&mut b[self.ipiv[j]], current);
                b[j] = bj;
                let col = j * ld + kv;
                let multipliers = &self.ab[col + 1..=col + km];
                for (x, &l) in b[j + 1..=j + km].iter_mut().zip(multipliers) {
                    *x -= l * bj;
                }
            }
        }
        // b ← U⁻¹ b, row-oriented back substitution, x_j = (b_j − Σ_{c>j} U(j, c) x_c) / U(j, j),
        // over the columns that the fill-in of row j actually reached (at most j + kl + ku).
        // The sum only reads finished components, so the dependency chain from x_{j+1} to x_j
        // is one multiply-add.
        for j in (0..n).rev() {
            let last = self.u_last[j];
            let mut sum = b[j];
            // U(j, c) sits in row kv + j − c of column c, i.e. at c·(ld − 1) + kv + j.
            for c in j + 1..=last {
                sum -= self.ab[c * (ld - 1) + kv + j] * b[c];
            }
            b[j] = sum * self.inv_pivots[j];
        }
    }
}

impl<T: LuScalar> BandLu<T> {
    /// [`solve_in_place`](Self::solve_in_place) for `kl = ku = 1`: the same operations in the
    /// same order (so the same result, bit for bit), with the two unknowns each sweep carries
    /// kept in registers instead of being stored and re-read, which shortens the dependency
    /// chain of every row to one multiply-add. `L` has one multiplier per column, `U` at most
    /// two super-diagonals (the fill-in of one interchange).
    fn solve_tridiagonal(&self, b: &mut [T]) {
        let n = self.n;
        if n == 0 {
            return;
        }
        let (ld, kv) = (self.ld, self.kl + self.ku);
        // b ← L⁻¹ P b: at step j the interchange is with row j or j + 1.
        let mut current = b[0];
        for j in 0..n - 1 {
            let next = b[j + 1];
            let (top, below) = if self.ipiv[j] == j {
                (current, next)
            } else {
                (next, current)
            };
            b[j] = top;
            current = below - self.ab[j * ld + kv + 1] * top;
        }
        b[n - 1] = current;
        // b ← U⁻¹ b, with x_{j+1}, x_{j+2} carried.
        let zero = T::from_f64(0.0);
        let (mut x1, mut x2) = (zero, zero);
        for j in (0..n).rev() {
            let last = self.u_last[j];
            let mut sum = b[j];
            if last > j {
                sum -= self.ab[(j + 1) * (ld - 1) + kv + j] * x1;
                if last > j + 1 {
                    sum -= self.ab[(j + 2) * (ld - 1) + kv + j] * x2;
                }
            }
            let x = sum * self.inv_pivots[j];
            b[j] = x;
            x2 = x1;
            x1 = x;
        }
    }
}

/// Offset of the entry of largest modulus in `column` (the first on ties), or of the first
/// non-finite entry, which the caller then reports as a singular pivot.
fn pivot_offset<T: LuScalar>(column: &[T]) -> usize {
    let mut best = 0;
    let mut best_sq = -1.0;
    for (r, v) in column.iter().enumerate() {
        if !v.finite() {
            return r;
        }
        let m = v.modulus_sq();
        if m > best_sq {
            best = r;
            best_sq = m;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::c64;

    /// `A = s·tridiag(1, 0, 1)` (4 × 4) has a zero diagonal: every other step must interchange
    /// rows, which puts `U(0, 2) = s` into the fill-in row. All quantities are exact (entries
    /// `0, ±s` with `s ∈ {1, i}`), so the solution of `A x = A (1, 2, 3, 4)` is exact.
    fn zero_diagonal_needs_pivoting<T: LuScalar>(s: T) {
        let mut lu = BandLu::<T>::new(4, 1, 1);
        for i in 0..3 {
            lu.add(i + 1, i, s).unwrap();
            lu.add(i, i + 1, s).unwrap();
        }
        assert!(lu.add(0, 2, s).is_err());
        lu.factor().unwrap();
        assert_eq!(lu.ipiv, [1, 1, 3, 3]);
        assert!(lu.ab[lu.index(0, 2)] == s);
        let mut b: Vec<T> = [2.0, 4.0, 6.0, 3.0].iter().map(|&v| s * v).collect();
        lu.solve_in_place(&mut b);
        let x: Vec<T> = (1..=4).map(|v| T::from_f64(f64::from(v))).collect();
        assert!(b == x);
    }

    #[test]
    fn zero_diagonal_needs_pivoting_real() {
        zero_diagonal_needs_pivoting(1.0);
    }

    #[test]
    fn zero_diagonal_needs_pivoting_complex() {
        zero_diagonal_needs_pivoting(c64::new(0.0, 1.0));
    }
}
