//! Matrix-free GMRES (Saad & Schultz 1986) for `A x = b`, started from `x = 0`, without restarts.
//!
//! The Arnoldi basis `V_k` of the Krylov space `K_k(A, b)` is built by modified Gram–Schmidt,
//! repeated once ("twice is enough", Giraud et al. 2005) so that it stays orthogonal when `A` has
//! eigenvalues spread over many decades; the Hessenberg least-squares problem
//! `min ‖β e₁ − H_k y‖` is kept triangular by Givens rotations, whose last component is the
//! residual norm `‖b − A x_k‖` at no extra cost. The iteration stops when that residual is
//! `≤ tolerance · ‖b‖`, when the space is exhausted (happy breakdown), or after
//! `max_iterations` products.

/// What [`gmres`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct GmresOutcome {
    /// The approximate solution.
    pub x: Vec<f64>,
    /// Products with `A` spent (Krylov iterations).
    pub iterations: usize,
    /// `‖b − A x‖ / ‖b‖` (0 when `b = 0`).
    pub relative_residual: f64,
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

/// Solves `A x = b` with `apply(v, out)` computing `out = A v`; see the module documentation.
/// Errors of `apply` are passed through.
pub fn gmres<E>(
    b: &[f64],
    mut apply: impl FnMut(&[f64], &mut [f64]) -> Result<(), E>,
    tolerance: f64,
    max_iterations: usize,
) -> Result<GmresOutcome, E> {
    let n = b.len();
    let beta = norm(b);
    if beta == 0.0 || max_iterations == 0 {
        return Ok(GmresOutcome {
            x: vec![0.0; n],
            iterations: 0,
            relative_residual: if beta == 0.0 { 0.0 } else { 1.0 },
        });
    }
    let mut basis: Vec<Vec<f64>> = vec![b.iter().map(|v| v / beta).collect()];
    // Columns of the rotated Hessenberg matrix (upper triangular after the rotations).
    let mut r_columns: Vec<Vec<f64>> = Vec::new();
    let mut rotations: Vec<(f64, f64)> = Vec::new();
    let mut g = vec![beta];
    let mut w = vec![0.0; n];
    let mut residual = beta;
    let mut iterations = 0;
    while iterations < max_iterations {
        apply(&basis[iterations], &mut w)?;
        iterations += 1;
        let mut h = vec![0.0; iterations + 1];
        for _ in 0..2 {
            for (j, v) in basis.iter().enumerate() {
                let c = dot(&w, v);
                h[j] += c;
                w.iter_mut().zip(v).for_each(|(wi, vi)| *wi -= c * vi);
            }
        }
        let h_next = norm(&w);
        h[iterations] = h_next;
        for (j, &(c, s)) in rotations.iter().enumerate() {
            let (a, b) = (h[j], h[j + 1]);
            h[j] = c * a + s * b;
            h[j + 1] = -s * a + c * b;
        }
        let (a, b) = (h[iterations - 1], h[iterations]);
        let r = a.hypot(b);
        let (c, s) = if r == 0.0 { (1.0, 0.0) } else { (a / r, b / r) };
        h[iterations - 1] = r;
        h[iterations] = 0.0;
        rotations.push((c, s));
        let gk = g[iterations - 1];
        g[iterations - 1] = c * gk;
        g.push(-s * gk);
        residual = g[iterations].abs();
        r_columns.push(h);
        // Happy breakdown: the Krylov space is invariant and the solution exact.
        let breakdown = h_next <= 1e-14 * beta;
        if residual <= tolerance * beta || breakdown {
            break;
        }
        basis.push(w.iter().map(|v| v / h_next).collect());
    }
    // Back substitution R y = g, then x = V y.
    let k = r_columns.len();
    let mut y = vec![0.0; k];
    for i in (0..k).rev() {
        let s: f64 = (i + 1..k).map(|j| r_columns[j][i] * y[j]).sum();
        y[i] = (g[i] - s) / r_columns[i][i];
    }
    let mut x = vec![0.0; n];
    for (yj, v) in y.iter().zip(&basis) {
        x.iter_mut().zip(v).for_each(|(xi, vi)| *xi += yj * vi);
    }
    Ok(GmresOutcome {
        x,
        iterations,
        relative_residual: residual / beta,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    fn apply_matrix(a: &[Vec<f64>]) -> impl FnMut(&[f64], &mut [f64]) -> Result<(), ()> + '_ {
        move |v, out| {
            for (o, row) in out.iter_mut().zip(a) {
                *o = dot(row, v);
            }
            Ok(())
        }
    }

    /// A nonsymmetric 6×6 system with a known solution: GMRES in exact arithmetic finds it in at
    /// most 6 iterations; the residual it reports is the true one.
    #[test]
    fn solves_a_nonsymmetric_system_within_its_dimension() {
        let n = 6;
        let a: Vec<Vec<f64>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        if i == j {
                            2.0 + i as f64
                        } else {
                            1.0 / (1.0 + i as f64 + 2.0 * j as f64)
                        }
                    })
                    .collect()
            })
            .collect();
        let exact: Vec<f64> = (0..n).map(|i| (i as f64 + 1.0).sin()).collect();
        let b: Vec<f64> = a.iter().map(|row| dot(row, &exact)).collect();
        let out = gmres(&b, apply_matrix(&a), 1e-13, 50).unwrap();
        assert!(out.iterations <= n, "{} iterations", out.iterations);
        let err = out
            .x
            .iter()
            .zip(&exact)
            .map(|(x, e)| (x - e).abs())
            .fold(0.0, f64::max);
        // Residual 1e-13‖b‖ with cond(A) ≈ 4: error ≲ 1e-12.
        assert!(err < 1e-11, "error {err:e}");
        let mut ax = vec![0.0; n];
        apply_matrix(&a)(&out.x, &mut ax).unwrap();
        let true_res = norm(&ax.iter().zip(&b).map(|(p, q)| p - q).collect::<Vec<_>>()) / norm(&b);
        assert_abs_diff_eq!(true_res, out.relative_residual, epsilon = 1e-12);
    }

    /// `A = I − diag(μ)` with two distinct eigenvalues: the minimal polynomial has degree 2, so
    /// GMRES converges in 2 iterations whatever the dimension (the clustering that makes shooting
    /// cheap: fast modes give eigenvalues ≈ 1).
    #[test]
    fn two_eigenvalue_clusters_take_two_iterations() {
        let n = 40;
        let diag: Vec<f64> = (0..n).map(|i| if i < 3 { 0.01 } else { 1.0 }).collect();
        let b: Vec<f64> = (0..n).map(|i| 1.0 + i as f64).collect();
        let out = gmres(
            &b,
            |v: &[f64], o: &mut [f64]| -> Result<(), ()> {
                for i in 0..n {
                    o[i] = diag[i] * v[i];
                }
                Ok(())
            },
            1e-12,
            40,
        )
        .unwrap();
        assert_eq!(out.iterations, 2);
        for i in 0..n {
            assert_abs_diff_eq!(out.x[i], b[i] / diag[i], epsilon = 1e-9 * b[i] / diag[i]);
        }
    }

    #[test]
    fn zero_right_hand_side_gives_zero() {
        let out = gmres(
            &[0.0; 3],
            |_: &[f64], _: &mut [f64]| Ok::<(), ()>(()),
            1e-8,
            5,
        )
        .unwrap();
        assert_eq!(out.x, vec![0.0; 3]);
        assert_eq!(out.iterations, 0);
    }
}
