//! A square matrix in the storage that its [`JacobianStructure`] calls for.

use crate::{BandMatrix, CscMatrix, JacobianStructure, StructureError};
use faer::Mat;

/// Square `f64` matrix: dense, band or sparse storage.
#[derive(Debug, Clone)]
pub enum Matrix {
    /// Column-major dense storage.
    Dense(Mat<f64>),
    /// LAPACK-style general band storage.
    Banded(BandMatrix),
    /// Compressed sparse column storage over a fixed pattern.
    Sparse(CscMatrix),
}

impl Matrix {
    /// The zero `n × n` matrix in the storage of `structure`.
    pub fn zeros(n: usize, structure: &JacobianStructure) -> Self {
        match structure {
            JacobianStructure::Dense => Matrix::Dense(Mat::zeros(n, n)),
            JacobianStructure::Banded { lower, upper } => {
                Matrix::Banded(BandMatrix::zeros(n, *lower, *upper))
            }
            JacobianStructure::Sparse(p) => Matrix::Sparse(CscMatrix::zeros(p.clone())),
        }
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        match self {
            Matrix::Dense(m) => m.nrows(),
            Matrix::Banded(b) => b.dim(),
            Matrix::Sparse(s) => s.dim(),
        }
    }

    /// The structure of this storage.
    pub fn structure(&self) -> JacobianStructure {
        match self {
            Matrix::Dense(_) => JacobianStructure::Dense,
            Matrix::Banded(b) => JacobianStructure::Banded {
                lower: b.lower(),
                upper: b.upper(),
            },
            Matrix::Sparse(s) => JacobianStructure::Sparse(s.pattern().clone()),
        }
    }

    /// Sets every stored entry to zero.
    pub fn set_zero(&mut self) {
        match self {
            Matrix::Dense(m) => m.fill(0.0),
            Matrix::Banded(b) => b.data_mut().fill(0.0),
            Matrix::Sparse(s) => s.values_mut().fill(0.0),
        }
    }

    /// Entry `(row, col)`; zero outside the structure.
    pub fn get(&self, row: usize, col: usize) -> f64 {
        match self {
            Matrix::Dense(m) => m[(row, col)],
            Matrix::Banded(b) => b.get(row, col),
            Matrix::Sparse(s) => s.get(row, col),
        }
    }

    /// Sets entry `(row, col)`, which must lie inside the structure.
    pub fn set(&mut self, row: usize, col: usize, value: f64) -> Result<(), StructureError> {
        match self {
            Matrix::Dense(m) => {
                check_dense(m, row, col)?;
                m[(row, col)] = value;
                Ok(())
            }
            Matrix::Banded(b) => b.set(row, col, value),
            Matrix::Sparse(s) => s.set(row, col, value),
        }
    }

    /// Adds `value` to entry `(row, col)`, which must lie inside the structure.
    pub fn add(&mut self, row: usize, col: usize, value: f64) -> Result<(), StructureError> {
        match self {
            Matrix::Dense(m) => {
                check_dense(m, row, col)?;
                m[(row, col)] += value;
                Ok(())
            }
            Matrix::Banded(b) => b.add(row, col, value),
            Matrix::Sparse(s) => s.add(row, col, value),
        }
    }

    /// `out = A x`.
    pub fn mul_vec(&self, x: &[f64], out: &mut [f64]) {
        match self {
            Matrix::Dense(m) => {
                out.iter_mut().for_each(|o| *o = 0.0);
                for (j, &xj) in x.iter().enumerate() {
                    if xj != 0.0 {
                        for (o, &a) in out.iter_mut().zip(m.col_as_slice(j)) {
                            *o += a * xj;
                        }
                    }
                }
            }
            Matrix::Banded(b) => b.mul_vec(x, out),
            Matrix::Sparse(s) => s.mul_vec(x, out),
        }
    }

    /// Dense copy (for tests and small problems).
    pub fn to_dense(&self) -> Mat<f64> {
        let n = self.dim();
        Mat::from_fn(n, n, |i, j| self.get(i, j))
    }
}

fn check_dense(m: &Mat<f64>, row: usize, col: usize) -> Result<(), StructureError> {
    if row < m.nrows() && col < m.ncols() {
        Ok(())
    } else {
        Err(StructureError::OutsideStructure { row, col })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::SparsityPattern;

    #[test]
    fn every_storage_gives_the_same_product() {
        let n = 4;
        let pattern =
            SparsityPattern::from_entries(n, &[(0, 0), (1, 0), (1, 1), (2, 2), (3, 2), (3, 3)])
                .unwrap();
        let structures = [
            JacobianStructure::Dense,
            JacobianStructure::Banded { lower: 1, upper: 0 },
            JacobianStructure::Sparse(pattern),
        ];
        let x = [1.0, -2.0, 0.5, 3.0];
        let mut results = Vec::new();
        for s in &structures {
            let mut a = Matrix::zeros(n, s);
            for (r, c, v) in [
                (0, 0, 1.0),
                (1, 0, 2.0),
                (1, 1, 3.0),
                (2, 2, 4.0),
                (3, 2, 5.0),
            ] {
                a.set(r, c, v).unwrap();
            }
            a.add(3, 3, 6.0).unwrap();
            let mut y = vec![0.0; n];
            a.mul_vec(&x, &mut y);
            results.push(y);
        }
        for y in &results {
            assert_eq!(y, &vec![1.0, -4.0, 2.0, 20.5]);
        }
    }
}
