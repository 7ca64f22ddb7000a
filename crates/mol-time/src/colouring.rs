//! Column colouring for finite-difference Jacobians (Curtis, Powell & Reid 1974).
//!
//! Two columns may be perturbed in the same evaluation of `f` when no row has a nonzero in
//! both. For a band with `lower` and `upper` diagonals, column `j` gets colour
//! `j mod (lower + upper + 1)`, which is optimal. For a general sparse pattern a greedy
//! colouring in column order is used; for a dense Jacobian every column is its own colour.

use mol_core::JacobianStructure;

/// A partition of the columns into groups whose row sets are disjoint.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Colouring {
    /// `groups[c]` lists the columns of colour `c`.
    pub groups: Vec<Vec<usize>>,
}

impl Colouring {
    /// Colours the columns of an `n × n` matrix with the given structure.
    pub fn new(n: usize, structure: &JacobianStructure) -> Self {
        let groups = match structure {
            JacobianStructure::Dense => (0..n).map(|j| vec![j]).collect(),
            JacobianStructure::Banded { lower, upper } => {
                let w = (lower + upper + 1).min(n.max(1));
                (0..w).map(|c| (c..n).step_by(w).collect()).collect()
            }
            JacobianStructure::Sparse(p) => {
                // Greedy: a column takes the first colour none of whose columns shares a row.
                let mut rows_of_colour: Vec<Vec<bool>> = Vec::new();
                let mut groups: Vec<Vec<usize>> = Vec::new();
                for j in 0..n {
                    let rows = p.column(j);
                    let colour = rows_of_colour
                        .iter()
                        .position(|taken| rows.iter().all(|&r| !taken[r]));
                    let c = match colour {
                        Some(c) => c,
                        None => {
                            rows_of_colour.push(vec![false; n]);
                            groups.push(Vec::new());
                            groups.len() - 1
                        }
                    };
                    for &r in rows {
                        rows_of_colour[c][r] = true;
                    }
                    groups[c].push(j);
                }
                groups
            }
        };
        Self { groups }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mol_core::SparsityPattern;

    #[test]
    fn band_colouring_uses_band_width_colours() {
        let c = Colouring::new(300, &JacobianStructure::Banded { lower: 1, upper: 1 });
        assert_eq!(c.groups.len(), 3);
        assert_eq!(c.groups.iter().map(Vec::len).sum::<usize>(), 300);
    }

    #[test]
    fn sparse_colouring_separates_conflicting_columns() {
        // Arrow pattern: column 0 is full, the rest diagonal plus row 0.
        let n = 6;
        let mut e = vec![];
        for i in 0..n {
            e.push((i, 0));
            e.push((0, i));
            e.push((i, i));
        }
        let p = SparsityPattern::from_entries(n, &e).unwrap();
        let c = Colouring::new(n, &JacobianStructure::Sparse(p));
        // Every column shares row 0 with every other: n colours are needed.
        assert_eq!(c.groups.len(), n);
        let tri: Vec<_> = (0..n)
            .flat_map(|i| [(i, i), (i.saturating_sub(1), i), ((i + 1).min(n - 1), i)])
            .collect();
        let p = SparsityPattern::from_entries(n, &tri).unwrap();
        assert_eq!(
            Colouring::new(n, &JacobianStructure::Sparse(p))
                .groups
                .len(),
            3
        );
    }
}
