//! Accuracy of the Chebyshev pieces: differentiation (spectral convergence and round-off
//! growth), Clenshaw–Curtis quadrature and barycentric interpolation, on `ξ ∈ [0, 1]`.

use mol_space::Chebyshev;
use std::f64::consts::PI;

const EPS: f64 = f64::EPSILON;

/// f(ξ) = exp(sin(πξ)) and its first two derivatives.
fn f(x: f64) -> (f64, f64, f64) {
    let (s, c) = (PI * x).sin_cos();
    let e = s.exp();
    (e, PI * c * e, PI * PI * (c * c - s) * e)
}

/// Max-norm errors of D f and D² f at degree n.
fn derivative_errors(n: usize) -> (f64, f64) {
    let cheb = Chebyshev::new(n).unwrap();
    let values: Vec<f64> = cheb.points().iter().map(|&x| f(x).0).collect();
    let mut d = vec![0.0; n + 1];
    let mut dd = vec![0.0; n + 1];
    cheb.differentiate(&values, &mut d);
    cheb.differentiate2(&values, &mut dd);
    let mut e1 = 0.0f64;
    let mut e2 = 0.0f64;
    for (k, &x) in cheb.points().iter().enumerate() {
        let (_, f1, f2) = f(x);
        e1 = e1.max((d[k] - f1).abs());
        e2 = e2.max((dd[k] - f2).abs());
    }
    (e1, e2)
}

#[test]
fn derivative_of_exp_sin_is_accurate_at_degree_32() {
    // Brief: error ≤ 1e-10 at N = 32. |f'| ≤ π e ≈ 8.5, |f''| ≤ π² e ≈ 27.
    let (e1, e2) = derivative_errors(32);
    println!("N = 32: |Df − f'| = {e1:.2e}, |D²f − f''| = {e2:.2e}");
    assert!(e1 <= 1e-10, "{e1}");
    assert!(e2 <= 1e-8, "{e2}");
}

#[test]
fn derivative_error_decays_exponentially_in_n() {
    // f is entire, so the error falls faster than any power of N: over N = 4, 8, …, 24 each
    // step of 4 must gain at least a factor 10 (the measured factors are 30–300), until
    // round-off (~1e-13) is reached.
    let errors: Vec<(usize, f64)> = (1..=6)
        .map(|k| (4 * k, derivative_errors(4 * k).0))
        .collect();
    println!("{errors:?}");
    for w in errors.windows(2) {
        let (n0, e0) = w[0];
        let (_, e1) = w[1];
        if e0 > 1e-11 {
            assert!(e1 <= 0.1 * e0, "N = {n0}: {e0:.2e} -> {e1:.2e}");
        }
    }
    // Geometric rate: log(e) against N is close to a line with negative slope; the fitted
    // decay per unit of N exceeds a factor 2.
    let (n_a, e_a) = errors[1];
    let (n_b, e_b) = errors[4];
    let rate = (e_a / e_b).ln() / (n_b - n_a) as f64;
    assert!(rate > 2f64.ln(), "rate {rate}");
}

#[test]
fn round_off_grows_like_n_squared_at_n_300_and_1000() {
    // With the Weideman–Reddy construction the first derivative's round-off is O(N² ε ‖f‖)
    // and the second's O(N⁴ ε ‖f‖) (Baltensperger & Trummer 2003); ‖f‖∞ = e. The largest error
    // sits at ξ = 0, where row 0 of D on [0, 1] has Σ_j |D_0j| ≈ (4/3) N² and the rounding of
    // that sum costs a few units: measured c1 = e1/(N² ε ‖f‖) = 0.8 (N = 300), 2.5 (N = 1000),
    // 2.0 (N = 2000), bounded, not growing like N. Bound: c1 < 10. For D², c2 ≈ 0.35–0.5;
    // bound c2 < 2.
    for n in [300usize, 1000] {
        let (e1, e2) = derivative_errors(n);
        let nf = n as f64;
        let norm = 1f64.exp();
        let c1 = e1 / (nf * nf * EPS * norm);
        let c2 = e2 / (nf.powi(4) * EPS * norm);
        println!("N = {n}: e1 = {e1:.2e} (c1 = {c1:.3}), e2 = {e2:.2e} (c2 = {c2:.4})");
        assert!(c1 < 10.0 && c2 < 2.0, "n = {n}: c1 = {c1}, c2 = {c2}");
    }
}

#[test]
fn rows_of_the_differentiation_matrices_sum_to_zero() {
    // The negative-sum trick makes D·1 = 0 and D²·1 = 0 up to the rounding of one sum of N
    // terms of size up to ~N² (resp. N⁴): relative to the largest entry, ≤ N ε.
    for n in [16usize, 300] {
        let c = Chebyshev::new(n).unwrap();
        for (m, name) in [(c.d1(), "D"), (c.d2(), "D²")] {
            let big = (0..=n).map(|i| m[(i, i)].abs()).fold(0.0, f64::max);
            for i in 0..=n {
                let s: f64 = (0..=n).map(|j| m[(i, j)]).sum();
                assert!(s.abs() <= n as f64 * EPS * big, "{name} row {i}: {s}");
            }
        }
    }
}

#[test]
fn clenshaw_curtis_is_exact_for_polynomials_of_degree_n() {
    // Monomials ξ^k, k ≤ N, for small N (values in [0, 1], no cancellation), and Chebyshev
    // polynomials T_k(2ξ − 1) up to k = N = 300, whose values at the points are exactly
    // cos(kjπ/N) and whose integral over [0, 1] is 1/(1 − k²) for even k and 0 for odd k.
    // Tolerance: a sum of N + 1 terms of size ≤ 1, so a few N ε.
    for n in [2usize, 7, 8, 32] {
        let c = Chebyshev::new(n).unwrap();
        for k in 0..=n {
            let q: f64 = c
                .quadrature_weights()
                .iter()
                .zip(c.points())
                .map(|(w, x)| w * x.powi(k as i32))
                .sum();
            let exact = 1.0 / (k + 1) as f64;
            assert!(
                (q - exact).abs() <= 4.0 * n as f64 * EPS,
                "n = {n}, k = {k}"
            );
        }
    }
    let n = 300;
    let c = Chebyshev::new(n).unwrap();
    let w = c.quadrature_weights();
    for k in 0..=n {
        // Point j of [0, 1] is x_j = cos(jπ/N) with ξ_j = (1 − x_j)/2, so T_k(2ξ_j − 1) =
        // T_k(−x_j) = (−1)^k cos(kjπ/N).
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        let q: f64 = (0..=n)
            .map(|j| w[j] * sign * (PI * ((k * j) % (2 * n)) as f64 / n as f64).cos())
            .sum();
        let exact = if k % 2 == 0 {
            1.0 / (1.0 - (k * k) as f64)
        } else {
            0.0
        };
        assert!(
            (q - exact).abs() <= 4.0 * n as f64 * EPS,
            "k = {k}: {q} vs {exact}"
        );
    }
}

#[test]
fn barycentric_interpolation_is_spectrally_accurate() {
    // Off-grid values of exp(sin πξ) at N = 32: interpolation error below the derivative
    // error bound (1e-10) by the usual factor N, so 1e-11; a degree-N polynomial is reproduced
    // to round-off (Higham 2004: forward error ≤ Lebesgue constant (~ (2/π) log N) · N ε).
    let n = 32;
    let c = Chebyshev::new(n).unwrap();
    let values: Vec<f64> = c.points().iter().map(|&x| f(x).0).collect();
    let p = |x: f64| {
        (0..=n)
            .map(|k| (x - 0.3).powi(k as i32) * 0.9f64.powi(k as i32))
            .sum::<f64>()
    };
    let poly: Vec<f64> = c.points().iter().map(|&x| p(x)).collect();
    let mut worst = 0.0f64;
    let mut worst_poly = 0.0f64;
    for i in 0..=200 {
        let x = i as f64 / 200.0 + 1e-3 * ((i * 7919) % 13) as f64 / 13.0;
        let x = x.min(1.0);
        worst = worst.max((c.interpolate_at(&values, x) - f(x).0).abs());
        worst_poly = worst_poly.max((c.interpolate_at(&poly, x) - p(x)).abs());
    }
    println!("interpolation errors: {worst:.2e}, polynomial {worst_poly:.2e}");
    assert!(worst <= 1e-11, "{worst}");
    assert!(worst_poly <= 100.0 * n as f64 * EPS * 3.0, "{worst_poly}");
    assert_eq!(c.interpolate_at(&values, c.points()[5]), values[5]);
}

/// The textbook construction (Trefethen 2000, `cheb.m` before its negative-sum fix; Canuto et
/// al. 1988 eq. 2.4.34): direct differences `x_i − x_j` and the explicit diagonal
/// `D_jj = −x_j / (2(1 − x_j²))`, on `[0, 1]`. Used only to show what the stable construction
/// buys.
fn naive_d1(n: usize) -> (Vec<f64>, Vec<Vec<f64>>) {
    let x: Vec<f64> = (0..=n).map(|k| (PI * k as f64 / n as f64).cos()).collect();
    let c = |k: usize| {
        let s = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
        if k == 0 || k == n {
            2.0 * s
        } else {
            s
        }
    };
    let nf = n as f64;
    let mut d = vec![vec![0.0; n + 1]; n + 1];
    for i in 0..=n {
        for j in 0..=n {
            d[i][j] = if i != j {
                c(i) / c(j) / (x[i] - x[j])
            } else if i == 0 {
                (2.0 * nf * nf + 1.0) / 6.0
            } else if i == n {
                -(2.0 * nf * nf + 1.0) / 6.0
            } else {
                -x[i] / (2.0 * (1.0 - x[i] * x[i]))
            };
            d[i][j] *= -2.0;
        }
    }
    (x.iter().map(|v| (1.0 - v) / 2.0).collect(), d)
}

#[test]
fn the_stable_construction_beats_the_textbook_one() {
    // At N = 1000 the textbook matrix differentiates exp(sin πξ) with an error 5000 times
    // larger than the Weideman–Reddy one (measured 7.9e-6 against 1.5e-9): the explicit
    // diagonal and the cancelling differences lose the O(N² ε) round-off behaviour. We
    // require a factor of at least 100.
    let n = 1000;
    let (xi, d) = naive_d1(n);
    let v: Vec<f64> = xi.iter().map(|&x| f(x).0).collect();
    let naive = (0..=n)
        .map(|i| {
            let di: f64 = (0..=n).map(|j| d[i][j] * v[j]).sum();
            (di - f(xi[i]).1).abs()
        })
        .fold(0.0, f64::max);
    let (stable, _) = derivative_errors(n);
    println!("N = {n}: textbook {naive:.2e}, Weideman–Reddy {stable:.2e}");
    assert!(naive >= 100.0 * stable, "{naive} vs {stable}");
}
