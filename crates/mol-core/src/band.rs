//! General band matrix in LAPACK's `GB` storage.
//!
//! An `n × n` matrix with `lower` sub- and `upper` super-diagonals stores entry `(i, j)`,
//! `j − upper ≤ i ≤ j + lower`, at `data[j·ld + upper + i − j]` with leading dimension
//! `ld = lower + upper + 1` (column-major diagonals). Entries outside the band are zero and
//! cannot be written.

use crate::StructureError;

/// Square band matrix; see the module documentation for the layout.
#[derive(Debug, Clone, PartialEq)]
pub struct BandMatrix {
    n: usize,
    lower: usize,
    upper: usize,
    data: Vec<f64>,
}

impl BandMatrix {
    /// The zero `n × n` band matrix with the given band widths.
    pub fn zeros(n: usize, lower: usize, upper: usize) -> Self {
        Self {
            n,
            lower,
            upper,
            data: vec![0.0; n * (lower + upper + 1)],
        }
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Number of sub-diagonals.
    pub fn lower(&self) -> usize {
        self.lower
    }

    /// Number of super-diagonals.
    pub fn upper(&self) -> usize {
        self.upper
    }

    /// Leading dimension `lower + upper + 1` of the storage.
    pub fn leading_dim(&self) -> usize {
        self.lower + self.upper + 1
    }

    /// Raw band storage (see the module documentation).
    pub fn data(&self) -> &[f64] {
        &self.data
    }

    /// Mutable raw band storage.
    pub fn data_mut(&mut self) -> &mut [f64] {
        &mut self.data
    }

    /// Whether `(row, col)` lies inside the band.
    pub fn in_band(&self, row: usize, col: usize) -> bool {
        row < self.n && col < self.n && row + self.upper >= col && row <= col + self.lower
    }

    fn index(&self, row: usize, col: usize) -> usize {
        col * self.leading_dim() + self.upper + row - col
    }

    /// Entry `(row, col)`; zero outside the band.
    pub fn get(&self, row: usize, col: usize) -> f64 {
        if self.in_band(row, col) {
            self.data[self.index(row, col)]
        } else {
            0.0
        }
    }

    /// Sets entry `(row, col)`, which must lie inside the band.
    pub fn set(&mut self, row: usize, col: usize, value: f64) -> Result<(), StructureError> {
        if !self.in_band(row, col) {
            return Err(StructureError::OutsideStructure { row, col });
        }
        let k = self.index(row, col);
        self.data[k] = value;
        Ok(())
    }

    /// Adds `value` to entry `(row, col)`, which must lie inside the band.
    pub fn add(&mut self, row: usize, col: usize, value: f64) -> Result<(), StructureError> {
        if !self.in_band(row, col) {
            return Err(StructureError::OutsideStructure { row, col });
        }
        let k = self.index(row, col);
        self.data[k] += value;
        Ok(())
    }

    /// Rows of column `col` that lie inside the band.
    pub fn column_rows(&self, col: usize) -> std::ops::Range<usize> {
        col.saturating_sub(self.upper)..(col + self.lower + 1).min(self.n)
    }

    /// `out = A x`.
    pub fn mul_vec(&self, x: &[f64], out: &mut [f64]) {
        out.iter_mut().for_each(|o| *o = 0.0);
        for (j, &xj) in x.iter().enumerate().take(self.n) {
            if xj == 0.0 {
                continue;
            }
            for i in self.column_rows(j) {
                out[i] += self.data[self.index(i, j)] * xj;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn band_layout_and_product() {
        // Tridiagonal [2 -1 0; -1 2 -1; 0 -1 2].
        let mut a = BandMatrix::zeros(3, 1, 1);
        for i in 0..3 {
            a.set(i, i, 2.0).unwrap();
            if i > 0 {
                a.set(i, i - 1, -1.0).unwrap();
                a.set(i - 1, i, -1.0).unwrap();
            }
        }
        assert!(a.set(0, 2, 1.0).is_err());
        assert_eq!(a.get(2, 0), 0.0);
        let mut y = [0.0; 3];
        a.mul_vec(&[1.0, 2.0, 3.0], &mut y);
        assert_eq!(y, [0.0, 0.0, 4.0]);
    }
}
