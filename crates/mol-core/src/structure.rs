//! Declared structure of a Jacobian `J = ∂f/∂y`: dense, banded or sparse.
//!
//! The structure drives three things in the time layer: which entries a finite-difference
//! Jacobian has to perturb (column colouring: columns whose nonzero rows do not overlap are
//! perturbed together, so a band of total width `w = lower + upper + 1` costs `w` right-hand side
//! calls, not `n`), which storage the Jacobian lives in, and which LU factorisation is used.

use crate::StructureError;

/// Structure of the Jacobian of an [`OdeSystem`](crate::OdeSystem).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum JacobianStructure {
    /// Every entry may be nonzero.
    Dense,
    /// `J[i][j] = 0` unless `j - upper ≤ i ≤ j + lower`.
    Banded {
        /// Sub-diagonals below the main diagonal.
        lower: usize,
        /// Super-diagonals above the main diagonal.
        upper: usize,
    },
    /// Nonzeros only at the pattern's positions (compressed sparse column).
    Sparse(SparsityPattern),
}

impl JacobianStructure {
    /// Checks the structure against the system dimension `n`.
    pub fn validate(&self, n: usize) -> Result<(), StructureError> {
        match self {
            JacobianStructure::Dense => Ok(()),
            JacobianStructure::Banded { lower, upper } => {
                if n > 0 && (*lower >= n || *upper >= n) {
                    Err(StructureError::BandTooWide {
                        n,
                        lower: *lower,
                        upper: *upper,
                    })
                } else {
                    Ok(())
                }
            }
            JacobianStructure::Sparse(p) => {
                if p.dim() != n {
                    Err(StructureError::DimensionMismatch {
                        expected: n,
                        found: p.dim(),
                    })
                } else {
                    Ok(())
                }
            }
        }
    }

    /// Whether entry `(row, col)` may be nonzero.
    pub fn contains(&self, row: usize, col: usize) -> bool {
        match self {
            JacobianStructure::Dense => true,
            JacobianStructure::Banded { lower, upper } => row + upper >= col && row <= col + lower,
            JacobianStructure::Sparse(p) => p.position(row, col).is_some(),
        }
    }
}

/// Square sparsity pattern in compressed sparse column form: the row indices of column `j` are
/// `row_indices[col_ptr[j]..col_ptr[j + 1]]`, strictly increasing. The diagonal need not be
/// present; factorisations of `c·M − J` add it where needed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SparsityPattern {
    n: usize,
    col_ptr: Vec<usize>,
    row_indices: Vec<usize>,
}

impl SparsityPattern {
    /// Builds a pattern from CSC arrays, checking that they are well formed.
    pub fn new(
        n: usize,
        col_ptr: Vec<usize>,
        row_indices: Vec<usize>,
    ) -> Result<Self, StructureError> {
        let bad = |reason| StructureError::MalformedPattern { n, reason };
        if col_ptr.len() != n + 1 {
            return Err(bad("col_ptr must have n + 1 entries"));
        }
        if col_ptr[0] != 0 || col_ptr[n] != row_indices.len() {
            return Err(bad(
                "col_ptr must start at 0 and end at the number of entries",
            ));
        }
        for j in 0..n {
            if col_ptr[j] > col_ptr[j + 1] {
                return Err(bad("col_ptr must be non-decreasing"));
            }
            let rows = &row_indices[col_ptr[j]..col_ptr[j + 1]];
            if rows.iter().any(|&r| r >= n) {
                return Err(bad("row index out of range"));
            }
            if rows.windows(2).any(|w| w[0] >= w[1]) {
                return Err(bad("row indices of a column must be strictly increasing"));
            }
        }
        Ok(Self {
            n,
            col_ptr,
            row_indices,
        })
    }

    /// Builds a pattern from a list of `(row, col)` positions (duplicates allowed).
    pub fn from_entries(n: usize, entries: &[(usize, usize)]) -> Result<Self, StructureError> {
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &(r, c) in entries {
            if r >= n || c >= n {
                return Err(StructureError::OutsideStructure { row: r, col: c });
            }
            cols[c].push(r);
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_indices = Vec::with_capacity(entries.len());
        col_ptr.push(0);
        for mut rows in cols {
            rows.sort_unstable();
            rows.dedup();
            row_indices.extend_from_slice(&rows);
            col_ptr.push(row_indices.len());
        }
        Self::new(n, col_ptr, row_indices)
    }

    /// The same pattern with every diagonal position present.
    pub fn with_diagonal(&self) -> Self {
        let mut entries: Vec<(usize, usize)> = self.iter().collect();
        entries.extend((0..self.n).map(|i| (i, i)));
        // Positions are in range by construction, so this cannot fail.
        Self::from_entries(self.n, &entries).unwrap_or_else(|_| self.clone())
    }

    /// Dimension `n` of the (square) pattern.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Number of stored positions.
    pub fn nnz(&self) -> usize {
        self.row_indices.len()
    }

    /// Column pointers (`n + 1` entries).
    pub fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }

    /// Row indices, column by column.
    pub fn row_indices(&self) -> &[usize] {
        &self.row_indices
    }

    /// Row indices of column `col`.
    pub fn column(&self, col: usize) -> &[usize] {
        &self.row_indices[self.col_ptr[col]..self.col_ptr[col + 1]]
    }

    /// Storage position of entry `(row, col)`, if the pattern holds it.
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        let start = self.col_ptr[col];
        self.column(col).binary_search(&row).ok().map(|k| start + k)
    }

    /// All positions `(row, col)`, column by column.
    pub fn iter(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.n).flat_map(move |c| self.column(c).iter().map(move |&r| (r, c)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pattern_from_entries_sorts_and_dedups() {
        let p = SparsityPattern::from_entries(3, &[(2, 0), (0, 0), (2, 0), (1, 2)]).unwrap();
        assert_eq!(p.col_ptr(), &[0, 2, 2, 3]);
        assert_eq!(p.row_indices(), &[0, 2, 1]);
        assert_eq!(p.position(2, 0), Some(1));
        assert_eq!(p.position(1, 0), None);
        assert_eq!(p.with_diagonal().nnz(), 5);
    }

    #[test]
    fn malformed_patterns_are_rejected() {
        assert!(SparsityPattern::new(2, vec![0, 1], vec![0]).is_err());
        assert!(SparsityPattern::new(2, vec![0, 2, 2], vec![1, 0]).is_err());
        assert!(SparsityPattern::new(2, vec![0, 1, 2], vec![0, 5]).is_err());
        assert!(SparsityPattern::from_entries(2, &[(0, 2)]).is_err());
    }

    #[test]
    fn band_structure_contains_only_its_diagonals() {
        let s = JacobianStructure::Banded { lower: 1, upper: 2 };
        assert!(s.contains(3, 2) && s.contains(0, 2) && !s.contains(4, 2) && !s.contains(0, 3));
        assert!(s.validate(3).is_ok());
        assert!(s.validate(2).is_err());
    }
}
