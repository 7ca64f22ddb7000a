//! Reconstruction of point data from cell averages, for output.
//!
//! * Boundary value and gradient: the quadratic `p` whose averages over the three cells next to
//!   the boundary equal the data (exact for quadratics); `p(ξ_b)` is third-order and `p'(ξ_b)`
//!   second-order accurate on smooth grids.
//! * Interior values: linear interpolation between cell centres (second order), extended
//!   linearly over the two end half-cells.
//! * The value at a flux end ([`flux_end_value`]): the cubic through the cell values at the
//!   four centres nearest the end, evaluated at the end. Near an end with a prescribed flux the
//!   scheme's cell values are point values at the centres whose leading error vanishes at the
//!   end (modified-equation analysis of the two-point flux for `u_t = (D u_x)_x` with the flux
//!   given at `ξ = 0`: the values are `v(c_i)` with `v = u + h² w`, `w_t = w_ξξ + u_ξξξξ/12`,
//!   `w_ξ(0) = −u_ξξξ(0)/24`, solved by `w = −ξ u_ξξξ/24` up to what the far end drives, so
//!   `w(0) ≈ 0`), whereas read as cell averages they are off by `h² u_ξξ/24` there. The
//!   extrapolation weights are Fornberg's (*Math. Comp.* 51 (1988) 699).

use super::Grid;
use crate::Side;

/// `(p(ξ_b), p'(ξ_b))` for the quadratic matching the averages of the three cells at `side`.
pub fn boundary_value_and_gradient(grid: &Grid, values: &[f64], side: Side) -> (f64, f64) {
    let n = grid.cells();
    let f = grid.faces();
    // Local coordinate s = distance from the boundary; cells [s_k, s_{k+1}], s_0 = 0.
    let (s, avg, sign) = match side {
        Side::Left => (
            [f[0], f[1], f[2], f[3]],
            [values[0], values[1], values[2]],
            1.0,
        ),
        Side::Right => (
            [1.0 - f[n], 1.0 - f[n - 1], 1.0 - f[n - 2], 1.0 - f[n - 3]],
            [values[n - 1], values[n - 2], values[n - 3]],
            -1.0,
        ),
    };
    // Row k: average over [s_k, s_{k+1}] of (1, s, s²).
    let mut a = [[0.0; 3]; 3];
    for k in 0..3 {
        let (lo, hi) = (s[k], s[k + 1]);
        a[k] = [1.0, 0.5 * (lo + hi), (lo * lo + lo * hi + hi * hi) / 3.0];
    }
    let c = solve3(a, avg);
    (c[0], sign * c[1])
}

/// The reconstruction of [`boundary_value_and_gradient`] as weights: `p(ξ_b) = Σ_k v_k ū_{c_k}`,
/// `p'(ξ_b) = Σ_k g_k ū_{c_k}` over the cells `c` next to `side` (nearest first).
pub fn boundary_weights(grid: &Grid, side: Side) -> ([usize; 3], [f64; 3], [f64; 3]) {
    let n = grid.cells();
    let cells = match side {
        Side::Left => [0, 1, 2],
        Side::Right => [n - 1, n - 2, n - 3],
    };
    let mut value = [0.0; 3];
    let mut gradient = [0.0; 3];
    let mut unit = vec![0.0; n];
    for k in 0..3 {
        unit[cells[k]] = 1.0;
        (value[k], gradient[k]) = boundary_value_and_gradient(grid, &unit, side);
        unit[cells[k]] = 0.0;
    }
    (cells, value, gradient)
}

/// The value at the end `side` of the cubic through the values at the four centres nearest it
/// (fewer on a grid of fewer cells): exact for cubics given at the centres, fourth order; see
/// the module documentation for why the scheme's values are read as point values there.
pub fn flux_end_value(grid: &Grid, values: &[f64], side: Side) -> f64 {
    let n = grid.cells();
    let c = grid.centres();
    let k = FLUX_END_POINTS.min(n);
    let (nodes, cells): (Vec<f64>, Vec<usize>) = match side {
        Side::Left => (0..k).map(|j| (c[j] - grid.faces()[0], j)).unzip(),
        Side::Right => (0..k)
            .map(|j| (grid.faces()[n] - c[n - 1 - j], n - 1 - j))
            .unzip(),
    };
    let weights = value_weights(&nodes);
    weights.iter().zip(cells).map(|(w, i)| w * values[i]).sum()
}

/// Centres through which [`flux_end_value`] extrapolates.
pub const FLUX_END_POINTS: usize = 4;

/// Weights `w_j` with `p(0) = Σ_j w_j p(s_j)` for the polynomial `p` interpolating data at the
/// distinct nodes `s_j`: Fornberg's recursion (*Math. Comp.* 51 (1988) 699, §3) for the
/// derivative of order zero at `x_0 = 0`.
fn value_weights(nodes: &[f64]) -> Vec<f64> {
    let n = nodes.len();
    let mut w = vec![0.0; n];
    let Some(first) = w.first_mut() else {
        return w;
    };
    *first = 1.0;
    let mut c1 = 1.0;
    for i in 1..n {
        let mut c2 = 1.0;
        for j in 0..i {
            let c3 = nodes[i] - nodes[j];
            c2 *= c3;
            if j == i - 1 {
                w[i] = -c1 * nodes[i - 1] * w[i - 1] / c2;
            }
            w[j] *= nodes[i] / c3;
        }
        c1 = c2;
    }
    w
}

/// Solves a 3×3 system by Cramer's rule (well conditioned here: the rows are averages over
/// adjacent cells, scaled by powers of the cell width).
fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> [f64; 3] {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    let mut x = [0.0; 3];
    for (col, xc) in x.iter_mut().enumerate() {
        let mut m = a;
        for row in 0..3 {
            m[row][col] = b[row];
        }
        *xc = det(m) / d;
    }
    x
}

/// Linear interpolation between cell centres at `xi` (linear extrapolation in the end
/// half-cells).
pub fn interpolate(grid: &Grid, values: &[f64], xi: f64) -> f64 {
    let c = grid.centres();
    let n = c.len();
    // Index of the first centre to the right of xi, clamped so that [k − 1, k] is a valid pair.
    let k = c.partition_point(|&ck| ck < xi).clamp(1, n - 1);
    let w = (xi - c[k - 1]) / (c[k] - c[k - 1]);
    (1.0 - w) * values[k - 1] + w * values[k]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratics_are_reconstructed_exactly() {
        // Exact cell averages of q(ξ) = 2 − 3ξ + 5ξ²; the reconstruction is exact for
        // quadratics, so only round-off (~1e-13 from the 3×3 solve with cells of width ~1e-2)
        // remains.
        let big_q = |x: f64| 2.0 * x - 1.5 * x * x + 5.0 / 3.0 * x * x * x;
        for grid in [
            Grid::uniform(50).unwrap(),
            Grid::clustered(50, Side::Left, 2.5).unwrap(),
        ] {
            let f = grid.faces();
            let avg: Vec<f64> = (0..grid.cells())
                .map(|i| (big_q(f[i + 1]) - big_q(f[i])) / (f[i + 1] - f[i]))
                .collect();
            let (v0, g0) = boundary_value_and_gradient(&grid, &avg, Side::Left);
            let (v1, g1) = boundary_value_and_gradient(&grid, &avg, Side::Right);
            assert!(
                (v0 - 2.0).abs() < 1e-11 && (g0 + 3.0).abs() < 1e-9,
                "{v0} {g0}"
            );
            assert!(
                (v1 - 4.0).abs() < 1e-11 && (g1 - 7.0).abs() < 1e-9,
                "{v1} {g1}"
            );
            // The end value from centre values of a cubic is exact (round-off of the weights,
            // which grow like (s_4/s_1)³ = 7³ at most).
            let cubic = |x: f64| 1.0 - 2.0 * x + 3.0 * x * x - 4.0 * x * x * x;
            let points: Vec<f64> = grid.centres().iter().map(|&x| cubic(x)).collect();
            let left = flux_end_value(&grid, &points, Side::Left);
            let right = flux_end_value(&grid, &points, Side::Right);
            assert!((left - 1.0).abs() < 1e-13, "{left}");
            assert!((right + 2.0).abs() < 1e-13, "{right}");
            // Linear interpolation of centre values of a linear function is exact.
            let lin: Vec<f64> = grid.centres().iter().map(|&x| 1.0 + 2.0 * x).collect();
            for x in [0.0, 0.013, 0.5, 0.97, 1.0] {
                assert!((interpolate(&grid, &lin, x) - (1.0 + 2.0 * x)).abs() < 1e-14);
            }
        }
    }
}
