//! Recognising a *bordered band* in a sparsity pattern: a narrow band plus a few dense trailing
//! rows and columns.
//!
//! Method-of-lines systems with global unknowns (a moving front, a load-controlled piston) or
//! with periodic ends have Jacobians of the form
//!
//! ```text
//!     E = ⎡ A  B ⎤      A: (n − b) × (n − b) with bandwidths (kl, ku),
//!         ⎣ C  D ⎦      B, C, D: dense border of width b,
//! ```
//!
//! once the global unknowns (and, for periodic ends, the last cell) are numbered last. The
//! shape is read off the pattern in `O(nnz + n)`: with `k = max(i, j)` of each stored
//! `(i, j)`, the band of the leading block of size `n1` is the running maximum of `i − j`
//! (resp. `j − i`) over the positions with `k < n1`. Each border width `b ≤ n/3` is priced by
//! the flop count of the block elimination of [`BorderedLu`](crate::bordered::BorderedLu),
//!
//! ```text
//!     cost(b) = n1 (kl + 1)(kl + ku + 1) + b n1 (2 kl + ku + 1) + b² n1 + b³,
//! ```
//!
//! (band LU, `b` band solves for `A⁻¹B`, the Schur complement `D − C A⁻¹B`, its LU) and the
//! cheapest is taken, provided it has a border (`b ≥ 1`: a pattern that is a plain band keeps
//! the sparse LU it asked for) and a narrow band (`2 kl + ku + 1 ≤ n1/4`); otherwise the
//! pattern is left to the sparse LU.

use mol_core::SparsityPattern;

/// Shape of a bordered band: `border` trailing rows and columns, the leading block banded.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct BorderedShape {
    /// Width `b` of the dense border.
    pub(crate) border: usize,
    /// Sub-diagonals of the leading block.
    pub(crate) lower: usize,
    /// Super-diagonals of the leading block.
    pub(crate) upper: usize,
}

/// The bordered-band shape of `pattern`, if one pays off; see the module documentation.
pub(crate) fn detect(pattern: &SparsityPattern) -> Option<BorderedShape> {
    let n = pattern.dim();
    if n < 8 {
        return None;
    }
    // lo[k], up[k]: widest sub-/super-diagonal offset among positions with max(i, j) = k.
    let mut lo = vec![0usize; n];
    let mut up = vec![0usize; n];
    for (i, j) in pattern.iter() {
        let k = i.max(j);
        if i >= j {
            lo[k] = lo[k].max(i - j);
        } else {
            up[k] = up[k].max(j - i);
        }
    }
    // Prefix maxima: lo[k] becomes the lower bandwidth of the leading block of size k + 1.
    for k in 1..n {
        lo[k] = lo[k].max(lo[k - 1]);
        up[k] = up[k].max(up[k - 1]);
    }
    let cost = |b: usize| {
        let n1 = (n - b) as f64;
        let (kl, ku) = (lo[n - b - 1] as f64, up[n - b - 1] as f64);
        let bf = b as f64;
        n1 * (kl + 1.0) * (kl + ku + 1.0)
            + bf * n1 * (2.0 * kl + ku + 1.0)
            + bf * bf * n1
            + bf.powi(3)
    };
    let best = (0..=n / 3).min_by(|&a, &b| cost(a).total_cmp(&cost(b)))?;
    let n1 = n - best;
    let (lower, upper) = (lo[n1 - 1], up[n1 - 1]);
    (best >= 1 && 4 * (2 * lower + upper + 1) <= n1).then_some(BorderedShape {
        border: best,
        lower,
        upper,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Tridiagonal `n − g` block plus `g` dense trailing rows and columns.
    fn bordered(n: usize, g: usize) -> SparsityPattern {
        let mut e = Vec::new();
        for i in 0..n - g {
            for j in i.saturating_sub(1)..(i + 2).min(n - g) {
                e.push((i, j));
            }
        }
        for k in n - g..n {
            for j in 0..n {
                e.push((k, j));
                e.push((j, k));
            }
        }
        SparsityPattern::from_entries(n, &e).unwrap()
    }

    #[test]
    fn border_of_global_unknowns_is_found() {
        for g in [1, 2, 5] {
            let s = detect(&bordered(200, g)).unwrap();
            assert_eq!((s.border, s.lower, s.upper), (g, 1, 1));
        }
    }

    #[test]
    fn periodic_corners_become_a_border() {
        // Cyclic tridiagonal: the corners (0, n−1) and (n−1, 0) are taken as a border of 1.
        let n = 100;
        let mut e = Vec::new();
        for i in 0..n {
            for d in [n - 1, 0, 1] {
                e.push((i, (i + d) % n));
            }
        }
        let s = detect(&SparsityPattern::from_entries(n, &e).unwrap()).unwrap();
        assert_eq!((s.border, s.lower, s.upper), (1, 1, 1));
    }

    #[test]
    fn plain_bands_and_wide_patterns_are_left_to_the_sparse_lu() {
        // A plain band: no border, so the caller's sparse request stands.
        assert_eq!(detect(&bordered(200, 0)), None);
        // Dense: no narrow band.
        let n = 40;
        let all: Vec<(usize, usize)> = (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).collect();
        assert_eq!(
            detect(&SparsityPattern::from_entries(n, &all).unwrap()),
            None
        );
    }
}
