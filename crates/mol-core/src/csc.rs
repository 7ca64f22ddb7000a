//! Square sparse matrix in compressed sparse column form over a fixed [`SparsityPattern`].

use crate::{SparsityPattern, StructureError};

/// Values over a fixed pattern; entries outside the pattern are zero and cannot be written.
#[derive(Debug, Clone, PartialEq)]
pub struct CscMatrix {
    pattern: SparsityPattern,
    values: Vec<f64>,
}

impl CscMatrix {
    /// The zero matrix over `pattern`.
    pub fn zeros(pattern: SparsityPattern) -> Self {
        let values = vec![0.0; pattern.nnz()];
        Self { pattern, values }
    }

    /// The pattern.
    pub fn pattern(&self) -> &SparsityPattern {
        &self.pattern
    }

    /// Dimension.
    pub fn dim(&self) -> usize {
        self.pattern.dim()
    }

    /// Values in pattern order (column by column).
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Mutable values in pattern order.
    pub fn values_mut(&mut self) -> &mut [f64] {
        &mut self.values
    }

    /// Entry `(row, col)`; zero outside the pattern.
    pub fn get(&self, row: usize, col: usize) -> f64 {
        self.pattern
            .position(row, col)
            .map_or(0.0, |k| self.values[k])
    }

    /// Sets entry `(row, col)`, which must be in the pattern.
    pub fn set(&mut self, row: usize, col: usize, value: f64) -> Result<(), StructureError> {
        let k = self
            .pattern
            .position(row, col)
            .ok_or(StructureError::OutsideStructure { row, col })?;
        self.values[k] = value;
        Ok(())
    }

    /// Adds `value` to entry `(row, col)`, which must be in the pattern.
    pub fn add(&mut self, row: usize, col: usize, value: f64) -> Result<(), StructureError> {
        let k = self
            .pattern
            .position(row, col)
            .ok_or(StructureError::OutsideStructure { row, col })?;
        self.values[k] += value;
        Ok(())
    }

    /// `out = A x`.
    pub fn mul_vec(&self, x: &[f64], out: &mut [f64]) {
        out.iter_mut().for_each(|o| *o = 0.0);
        let ptr = self.pattern.col_ptr();
        let rows = self.pattern.row_indices();
        for (j, &xj) in x.iter().enumerate().take(self.dim()) {
            for k in ptr[j]..ptr[j + 1] {
                out[rows[k]] += self.values[k] * xj;
            }
        }
    }
}
