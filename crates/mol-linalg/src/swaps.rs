//! A row permutation stored as a sequence of interchanges, so that it can be applied to a
//! right-hand side in place without scratch memory.
//!
//! faer reports a permutation `P` by its forward array `fwd`: `(P b)[i] = b[fwd[i]]`. Any
//! permutation is a product of at most `n − 1` transpositions (Golub & Van Loan, *Matrix
//! Computations*, 4th ed., §3.4, the "interchange permutation" representation LAPACK's `ipiv`
//! uses): with `t[i] ≥ i`, swapping `b[i] ↔ b[t[i]]` for `i = 0, 1, …, n − 1` yields `P b`.
//! [`Swaps::set_from_forward`] finds these `t[i]` in `O(n)` by tracking where each original entry
//! currently sits.

/// Interchanges `t[0], …, t[n−1]` representing a permutation, plus the scratch used to build them.
#[derive(Debug, Clone)]
pub(crate) struct Swaps {
    targets: Vec<usize>,
    /// `at[k]`: the original index of the entry now at position `k`.
    at: Vec<usize>,
    /// `position[o]`: where the original entry `o` now sits.
    position: Vec<usize>,
}

impl Swaps {
    /// Identity of dimension `n`.
    pub(crate) fn identity(n: usize) -> Self {
        Self {
            targets: (0..n).collect(),
            at: vec![0; n],
            position: vec![0; n],
        }
    }

    /// Sets the interchanges so that [`apply`](Self::apply) maps `b` to `(b[fwd[i]])_i`.
    /// `fwd` must be a permutation of `0..n`.
    pub(crate) fn set_from_forward(&mut self, fwd: &[usize]) {
        let n = self.targets.len();
        for k in 0..n {
            self.at[k] = k;
            self.position[k] = k;
        }
        for i in 0..n {
            let p = self.position[fwd[i]];
            self.targets[i] = p;
            if p != i {
                let displaced = self.at[i];
                self.at.swap(i, p);
                self.position[displaced] = p;
                self.position[fwd[i]] = i;
            }
        }
    }

    /// Applies the permutation to `b` in place.
    pub(crate) fn apply<T: Copy>(&self, b: &mut [T]) {
        // Unconditional swaps (no-ops when p = i): cheaper than a mispredicted branch.
        for (i, &p) in self.targets.iter().enumerate() {
            b.swap(i, p);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interchanges_reproduce_the_forward_permutation() {
        // Every permutation of 4 elements (24 of them), and a longer cycle structure.
        let mut perms: Vec<Vec<usize>> = Vec::new();
        for a in 0..4 {
            for b in 0..4 {
                for c in 0..4 {
                    for d in 0..4 {
                        let p = vec![a, b, c, d];
                        let mut s = p.clone();
                        s.sort_unstable();
                        if s == [0, 1, 2, 3] {
                            perms.push(p);
                        }
                    }
                }
            }
        }
        assert_eq!(perms.len(), 24);
        perms.push(vec![3, 7, 0, 5, 1, 6, 2, 4]);
        for fwd in perms {
            let n = fwd.len();
            let mut swaps = Swaps::identity(n);
            swaps.set_from_forward(&fwd);
            let b: Vec<f64> = (0..n).map(|i| 10.0 + i as f64).collect();
            let mut x = b.clone();
            swaps.apply(&mut x);
            let expected: Vec<f64> = fwd.iter().map(|&k| b[k]).collect();
            assert_eq!(x, expected, "fwd = {fwd:?}");
        }
    }
}
