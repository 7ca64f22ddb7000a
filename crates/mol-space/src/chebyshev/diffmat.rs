//! Chebyshev differentiation matrices on the Gauss–Lobatto points of `[−1, 1]`, computed the
//! numerically stable way of Weideman & Reddy, "A MATLAB differentiation matrix suite",
//! ACM TOMS 26 (2000) 465–519, §4 (their `chebdif`):
//!
//! * points `x_k = cos(kπ/N) = sin(π(N − 2k)/(2N))`, `k = 0..N` (the sine form is symmetric);
//! * differences by the trigonometric identity
//!   `x_i − x_j = 2 sin(π(i + j)/(2N)) sin(π(j − i)/(2N))`, which avoids cancellation;
//! * *flipping*: only the upper half of the difference matrix is computed, the lower half is
//!   `−` its rotation by 180°, so entries near `x = −1` are as accurate as those near `x = 1`;
//! * off-diagonal entries by the recursion of Welfert (1997),
//!   `D⁽ˡ⁾_ij = l Z_ij (C_ij D⁽ˡ⁻¹⁾_ii − D⁽ˡ⁻¹⁾_ij)`, `Z_ij = 1/(x_i − x_j)`,
//!   `C_ij = (−1)^{i+j} c_i / c_j`, `c_0 = c_N = 2`, else 1;
//! * diagonal entries by the *negative-sum trick* `D_ii = −Σ_{j≠i} D_ij` (exact
//!   differentiation of constants), which removes the O(N⁴ ε) error of the explicit diagonal
//!   formulas (Baltensperger & Trummer, SIAM J. Sci. Comput. 24 (2003) 1465–1487).
//!
//! The result differentiates interpolants with round-off growing like `O(N² ε)` (first
//! derivative) and `O(N⁴ ε)` (second), the best a collocation matrix can do.

use faer::Mat;
use std::f64::consts::PI;

/// Chebyshev points of the second kind `x_k = cos(kπ/N)`, `k = 0..N` (decreasing from 1 to −1),
/// computed in the symmetric sine form.
pub fn lobatto_points(n: usize) -> Vec<f64> {
    let nf = n as f64;
    (0..=n)
        .map(|k| (PI * (nf - 2.0 * k as f64) / (2.0 * nf)).sin())
        .collect()
}

/// First and second differentiation matrices on the points of [`lobatto_points`]`(n)`, `n ≥ 1`.
pub fn differentiation_matrices(n: usize) -> (Mat<f64>, Mat<f64>) {
    let m = n + 1;
    let nf = n as f64;
    // Differences x_i − x_j by the trigonometric identity for the upper half of the rows
    // (and the middle row of an odd number of points); the lower half by flipping.
    let direct = |i: usize, j: usize| {
        2.0 * (PI * (i + j) as f64 / (2.0 * nf)).sin()
            * (PI * (j as f64 - i as f64) / (2.0 * nf)).sin()
    };
    let half = m / 2;
    let mut dx = Mat::<f64>::zeros(m, m);
    for i in 0..m {
        for j in 0..m {
            dx[(i, j)] = if n - i < half { 0.0 } else { direct(i, j) };
        }
    }
    for i in (0..m).filter(|&i| n - i < half) {
        for j in 0..m {
            dx[(i, j)] = -dx[(n - i, n - j)];
        }
    }
    let c = |k: usize| {
        let s = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
        if k == 0 || k == n {
            2.0 * s
        } else {
            s
        }
    };
    let z = |i: usize, j: usize| if i == j { 0.0 } else { 1.0 / dx[(i, j)] };
    let mut d1 = Mat::<f64>::zeros(m, m);
    for i in 0..m {
        let mut sum = 0.0;
        for j in 0..m {
            if i != j {
                let v = z(i, j) * c(i) / c(j);
                d1[(i, j)] = v;
                sum += v;
            }
        }
        d1[(i, i)] = -sum;
    }
    let mut d2 = Mat::<f64>::zeros(m, m);
    for i in 0..m {
        let mut sum = 0.0;
        for j in 0..m {
            if i != j {
                let v = 2.0 * z(i, j) * (c(i) / c(j) * d1[(i, i)] - d1[(i, j)]);
                d2[(i, j)] = v;
                sum += v;
            }
        }
        d2[(i, i)] = -sum;
    }
    (d1, d2)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_match_the_closed_forms() {
        // Trefethen, Spectral Methods in MATLAB (2000), Thm 7: D_00 = (2N² + 1)/6 = −D_NN,
        // D_0N = (−1)^N / 2, and D_ij = (c_i/c_j)(−1)^{i+j}/(x_i − x_j) off the diagonal.
        for n in [1usize, 2, 7, 16, 33] {
            let (d1, _) = differentiation_matrices(n);
            let x = lobatto_points(n);
            let nf = n as f64;
            let d00 = (2.0 * nf * nf + 1.0) / 6.0;
            // Round-off: a sum of N entries of size up to N², relative error ~ N ε.
            let tol = 1e-14 * nf * d00;
            assert!((d1[(0, 0)] - d00).abs() <= tol, "n = {n}");
            assert!((d1[(n, n)] + d00).abs() <= tol, "n = {n}");
            let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
            assert!((d1[(0, n)] - 0.5 * sign).abs() <= 1e-15);
            if n >= 3 {
                let (i, j) = (1, 2);
                let exact = -1.0 / (x[i] - x[j]);
                assert!((d1[(i, j)] - exact).abs() <= 1e-13 * exact.abs());
            }
        }
    }

    #[test]
    fn flipping_makes_the_matrix_centro_antisymmetric() {
        // D_{N−i, N−j} = −D_ij holds exactly for the points; flipping makes it hold in floating
        // point too (bit for bit off the diagonal, to a few ulps on it).
        for n in [8usize, 9, 64] {
            let (d1, d2) = differentiation_matrices(n);
            for i in 0..=n {
                for j in 0..=n {
                    let scale1 = d1[(i, j)].abs().max(1.0);
                    let scale2 = d2[(i, j)].abs().max(1.0);
                    assert!((d1[(n - i, n - j)] + d1[(i, j)]).abs() <= 1e-13 * scale1 * n as f64);
                    assert!((d2[(n - i, n - j)] - d2[(i, j)]).abs() <= 1e-13 * scale2 * n as f64);
                }
            }
        }
    }
}
