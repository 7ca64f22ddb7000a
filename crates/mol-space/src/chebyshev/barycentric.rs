//! Barycentric interpolation in the Chebyshev points of the second kind.
//!
//! The second (true) barycentric formula (Berrut & Trefethen, SIAM Review 46 (2004) 501–517,
//! eq. 4.2 and §5):
//!
//! ```text
//!     p(x) = Σ_k β_k f_k / (x − x_k)  /  Σ_k β_k / (x − x_k),      β_k = (−1)^k δ_k,
//! ```
//!
//! `δ_0 = δ_N = 1/2`, otherwise 1. The weights are invariant (up to a common factor, which
//! cancels) under the affine map to `[0, 1]`, and the formula is backward stable for these
//! points (Higham, IMA J. Numer. Anal. 24 (2004) 547–556). At a node the data value is returned.

/// Barycentric weights `β_k = (−1)^k δ_k` for `N + 1` Chebyshev–Lobatto points.
pub fn weights(n: usize) -> Vec<f64> {
    (0..=n)
        .map(|k| {
            let s = if k % 2 == 0 { 1.0 } else { -1.0 };
            if k == 0 || k == n {
                0.5 * s
            } else {
                s
            }
        })
        .collect()
}

/// Value at `x` of the polynomial interpolating `values` at `nodes` with barycentric `weights`.
pub fn interpolate(nodes: &[f64], weights: &[f64], values: &[f64], x: f64) -> f64 {
    let mut num = 0.0;
    let mut den = 0.0;
    for ((&xk, &bk), &fk) in nodes.iter().zip(weights).zip(values) {
        let d = x - xk;
        if d == 0.0 {
            return fk;
        }
        let c = bk / d;
        num += c * fk;
        den += c;
    }
    num / den
}
