//! The difference array represents the interpolating polynomial exactly.

use crate::bdf::differences::{DenseOutput, Differences};
use approx::{abs_diff_eq, assert_abs_diff_eq};

/// A cubic, reproduced exactly by differences of order ≥ 3.
fn cubic(t: f64) -> Vec<f64> {
    vec![1.0 - 2.0 * t + 0.5 * t * t * t, 3.0 * t * t]
}

fn history(t0: f64, h: f64, k: usize) -> Vec<Vec<f64>> {
    (0..=k).map(|j| cubic(t0 - j as f64 * h)).collect()
}

#[test]
fn rescaling_reproduces_the_differences_on_the_new_grid() {
    let (t0, h, k) = (0.7, 0.1, 4);
    for factor in [0.3, 0.5, 1.7, 2.0] {
        let mut d = Differences::new(2);
        d.load_history(&history(t0, h, k));
        d.rescale(k, factor);
        let mut expected = Differences::new(2);
        expected.load_history(&history(t0, factor * h, k));
        for j in 0..=k {
            for c in 0..2 {
                // Exact algebra on O(1) numbers: only round-off, a few ulps of the entries.
                assert!(
                    abs_diff_eq!(d.row(j)[c], expected.row(j)[c], epsilon = 1e-13),
                    "factor {factor}, row {j}"
                );
            }
        }
    }
}

#[test]
fn dense_output_interpolates_the_polynomial_and_accept_shifts_the_grid() {
    let (t0, h, k) = (0.2, 0.05, 3);
    let mut d = Differences::new(2);
    d.load_history(&history(t0, h, k));
    let mut dense = DenseOutput::constant(t0, &cubic(t0));
    dense.store(t0, h, k, &d);
    let mut out = [0.0; 2];
    for s in [-3.0, -2.5, -1.0, -0.3, 0.0, 0.4] {
        let t = t0 + s * h;
        dense.evaluate(t, &mut out);
        let exact = cubic(t);
        // A cubic is reproduced exactly by its degree-3 interpolant: round-off only.
        assert_abs_diff_eq!(out[..], exact[..], epsilon = 1e-14);
    }
    // Accepting the exact next value with order 3 gives the differences at t0 + h.
    let coeffs = crate::bdf::coefficients::Coefficients::new(false);
    let (mut pred, mut psi) = ([0.0; 2], [0.0; 2]);
    d.predict(k, &coeffs, &mut pred, &mut psi);
    let next = cubic(t0 + h);
    let corr = [next[0] - pred[0], next[1] - pred[1]];
    // The cubic's predictor (extrapolation by its own interpolant) is exact: d = ∇⁴ y = 0.
    assert_abs_diff_eq!(corr[0], 0.0, epsilon = 1e-14);
    assert_abs_diff_eq!(corr[1], 0.0, epsilon = 1e-14);
    d.accept(k, &corr);
    let mut expected = Differences::new(2);
    expected.load_history(&history(t0 + h, h, k));
    for j in 0..=k {
        assert_abs_diff_eq!(d.row(j)[0], expected.row(j)[0], epsilon = 1e-14);
    }
}
