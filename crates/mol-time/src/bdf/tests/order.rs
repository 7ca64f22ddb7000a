//! Fixed-step convergence orders of BDF1–5 and NDF1–5, started from exact values
//! ([`Bdf::with_history`]), at the end point and at the midpoints of the steps (dense output).

use super::bdf_options;
use crate::bdf::{Bdf, BdfOptions};
use crate::{Options, Stepper};
use approx::{abs_diff_eq, assert_abs_diff_eq};
use mol_problems::{LinearDecay, ProtheroRobinson, ReferenceProblem};

/// Largest max-norm errors at the step points and at the step midpoints (dense output) of
/// BDF-`k` with `n` steps on `[0, t_end]`. (On Prothero–Robinson the error is local, so its
/// value at one point depends on where `y^{(k+1)}` happens to be small; the maximum over the
/// steps does not.)
fn errors<P: ReferenceProblem>(p: &P, k: usize, n: usize, t_end: f64, ndf: bool) -> (f64, f64) {
    let h = t_end / n as f64;
    let exact = |t: f64| p.exact(t).expect("closed-form solution");
    let history: Vec<Vec<f64>> = (0..=k).map(|j| exact(-(j as f64) * h)).collect();
    let bdf = BdfOptions {
        fixed_order: Some(k),
        ..bdf_options(ndf)
    };
    let mut s = Bdf::with_history(p, 0.0, h, &history, &Options::fixed(h), bdf).unwrap();
    assert_eq!(s.order(), k);
    let max_diff = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let (mut step_error, mut mid_error): (f64, f64) = (0.0, 0.0);
    let mut out = vec![0.0; p.dim()];
    while s.t() < t_end {
        s.step(p, t_end).unwrap();
        let mid = 0.5 * (s.t_previous() + s.t());
        s.interpolate(mid, &mut out).unwrap();
        mid_error = mid_error.max(max_diff(&out, &exact(mid)));
        step_error = step_error.max(max_diff(s.y(), &exact(s.t())));
    }
    assert_abs_diff_eq!(s.t(), t_end, epsilon = 1e-14);
    // No error test in fixed-step mode: every step is accepted.
    assert_eq!(s.stats().accepted_steps, n);
    assert_eq!(s.stats().rejected_steps, 0);
    (step_error, mid_error)
}

/// log2 of successive error ratios for step counts doubling.
fn slopes(e: &[f64]) -> Vec<f64> {
    e.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

/// Checks the end-point slopes against `k` and the midpoint slopes against `k + dense_extra`.
fn check_orders<P: ReferenceProblem>(
    p: &P,
    steps: &[usize],
    t_end: f64,
    ndf: bool,
    dense_extra: usize,
) {
    for k in 1..=5 {
        let (end, mid): (Vec<f64>, Vec<f64>) =
            steps.iter().map(|&n| errors(p, k, n, t_end, ndf)).unzip();
        // Global error C h^k: successive halvings of h give log2 ratios → k; 0.3 covers the
        // O(h) pre-asymptotic drift seen at the coarsest step (measured within 0.2).
        println!(
            "ndf {ndf} k {k}: step slopes {:?}, midpoint slopes {:?}",
            slopes(&end),
            slopes(&mid)
        );
        for (name, e, order) in [("steps", &end, k), ("midpoint", &mid, k + dense_extra)] {
            for s in slopes(e) {
                assert!(
                    abs_diff_eq!(s, order as f64, epsilon = 0.3),
                    "ndf {ndf} k {k} {name}: errors {e:?}, slopes {:?}",
                    slopes(e)
                );
            }
        }
    }
}

#[test]
fn fixed_step_orders_on_the_linear_system() {
    // The midpoint error is the global error O(h^k) plus the interpolation error O(h^{k+1}):
    // order k.
    for ndf in [false, true] {
        check_orders(&LinearDecay, &[10, 20, 40, 80], 1.0, ndf, 0);
    }
}

#[test]
fn fixed_step_orders_on_prothero_robinson_without_order_reduction() {
    // With h|λ| ≥ 5e4 the error is local, ≈ C h^k y^{(k+1)}/λ: h from 0.4 to 0.05 keeps the
    // BDF5 errors (≈ 1e-9 … 4e-14) above round-off (1e-16). At the midpoints the
    // interpolation error of the degree-k polynomial through the steps, O(h^{k+1}), dominates
    // that tiny global error: order k + 1.
    for ndf in [false, true] {
        check_orders(&ProtheroRobinson::new(-1e6), &[5, 10, 20, 40], 2.0, ndf, 1);
    }
}
