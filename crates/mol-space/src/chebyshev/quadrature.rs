//! Clenshaw–Curtis quadrature on the Gauss–Lobatto points `x_k = cos(kπ/N)`.
//!
//! Integrating the degree-`N` interpolant term by term (Trefethen, *Spectral Methods in MATLAB*,
//! program `clencurt`; Waldvogel, BIT 46 (2006) 195–202) gives, with `θ_k = kπ/N`,
//!
//! ```text
//!     w_k = (c_k / N) [1 − Σ_{j=1}^{⌊N/2⌋} b_j cos(2 j θ_k) / (4 j² − 1)],
//! ```
//!
//! `c_0 = c_N = 1`, otherwise `c_k = 2`; `b_j = 1` for `j = N/2`, otherwise 2. The rule is exact
//! for polynomials of degree `N` (degree `N + 1` when `N` is even, by symmetry). The cosine's
//! argument is reduced modulo `2π` in integers so that it stays exact for large `N`.

use std::f64::consts::PI;

/// Clenshaw–Curtis weights on `[−1, 1]` for the points `cos(kπ/N)`, `k = 0..N`, `n ≥ 1`.
pub fn clenshaw_curtis(n: usize) -> Vec<f64> {
    let nf = n as f64;
    (0..=n)
        .map(|k| {
            let mut s = 0.0;
            for j in 1..=n / 2 {
                let b = if 2 * j == n { 1.0 } else { 2.0 };
                let arg = (2 * j * k) % (2 * n); // 2jθ_k = π·arg/N
                let jf = j as f64;
                s += b * (PI * arg as f64 / nf).cos() / (4.0 * jf * jf - 1.0);
            }
            let c = if k == 0 || k == n { 1.0 } else { 2.0 };
            c / nf * (1.0 - s)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_rules_are_the_classical_ones() {
        // N = 1: trapezoid (1, 1); N = 2: Simpson (1/3, 4/3, 1/3).
        assert_eq!(clenshaw_curtis(1), vec![1.0, 1.0]);
        let s = clenshaw_curtis(2);
        for (w, e) in s.iter().zip([1.0 / 3.0, 4.0 / 3.0, 1.0 / 3.0]) {
            assert!((w - e).abs() <= 1e-15);
        }
        // Endpoint weights 1/(N² − 1) for even N, 1/N² for odd N (Waldvogel 2006).
        for n in [10usize, 11, 300] {
            let w = clenshaw_curtis(n);
            let nf = n as f64;
            let e = if n % 2 == 0 {
                1.0 / (nf * nf - 1.0)
            } else {
                1.0 / (nf * nf)
            };
            assert!((w[0] - e).abs() <= 1e-14 * e * nf);
        }
    }
}
