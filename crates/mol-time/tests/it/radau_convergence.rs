//! Convergence orders of Radau IIA (3 stages) in fixed-step mode, against exact solutions.

use approx::{abs_diff_eq, relative_eq};
use mol_core::metrics::{max_absolute, pairwise_log_log_slopes};
use mol_problems::{LinearDecay, ProtheroRobinson, ReferenceProblem};
use mol_time::radau::{Radau5, RadauOptions};
use mol_time::{Options, Stepper};

/// Runs fixed steps of size `h` to `t_end`; returns the final state and the largest error of the
/// dense output at the points `t_n + θ h`, θ ∈ {0.1, …, 0.9}, of every step.
fn fixed_run<P: ReferenceProblem>(problem: &P, h: f64) -> (Vec<f64>, f64) {
    let t_end = problem.t_end();
    let mut radau = Radau5::new(
        problem,
        problem.t0(),
        &problem.initial_state(),
        &Options::fixed(h),
        RadauOptions::default(),
    )
    .unwrap();
    let mut dense_error: f64 = 0.0;
    let mut out = vec![0.0; problem.dim()];
    while radau.t() < t_end {
        radau.step(problem, t_end).unwrap();
        let (a, b) = (radau.t_previous(), radau.t());
        for k in 1..10 {
            let t = a + (b - a) * k as f64 / 10.0;
            radau.interpolate(t, &mut out).unwrap();
            let exact = problem.exact(t).unwrap();
            for (o, e) in out.iter().zip(&exact) {
                dense_error = dense_error.max((o - e).abs());
            }
        }
    }
    (radau.y().to_vec(), dense_error)
}

#[test]
fn fixed_step_order_five_on_a_linear_system() {
    let problem = LinearDecay;
    let steps = [0.25, 0.125, 0.0625, 0.03125];
    let mut end_errors = Vec::new();
    let mut dense_errors = Vec::new();
    for &h in &steps {
        let (y, dense) = fixed_run(&problem, h);
        end_errors.push(max_absolute(&y, &problem.reference()).unwrap());
        dense_errors.push(dense);
    }
    // Observed orders log2(e_i/e_{i+1}) for step sizes halving each time.
    let end = pairwise_log_log_slopes(&steps, &end_errors).unwrap();
    let dense = pairwise_log_log_slopes(&steps, &dense_errors).unwrap();
    println!("end errors {end_errors:?} slopes {end:?}");
    println!("dense errors {dense_errors:?} slopes {dense:?}");
    // Radau IIA with s = 3 has classical order 2s − 1 = 5 (superconvergence at the step ends):
    // the measured slope must be within 0.3 of 5.
    for s in &end {
        assert!(
            abs_diff_eq!(*s, 5.0, epsilon = 0.3),
            "end-point slopes {end:?}"
        );
    }
    // Between the step ends the collocation polynomial is only accurate to O(h^{s+1}) = O(h⁴)
    // (Hairer, Nørsett & Wanner, Solving ODEs I, Thm. II.7.10), which dominates the O(h⁵) error
    // at the nodes: the dense output converges with order 4.
    for s in &dense {
        assert!(
            abs_diff_eq!(*s, 4.0, epsilon = 0.3),
            "dense slopes {dense:?}"
        );
    }
}

#[test]
fn prothero_robinson_stiff_limit_matches_the_theory() {
    // y' = λ(y − sin t) + cos t with λ = −1e6 and h|λ| ≥ 2.5e4 (the stiff regime). With the
    // stage defects Δ_i = g(t_n + c_i h) − g(t_n) − h Σ_j a_ij g'(t_n + c_j h) = O(h^{q+1}),
    // stage order q = 3, and z = hλ, the error recursion of a stiffly accurate method is
    // e_{n+1} = R(z) e_n + e₃ᵀ(I − zA)⁻¹(−Δ) (Hairer & Wanner, Solving ODEs II, §IV.15).
    // For |z| → ∞, (I − zA)⁻¹ = −A⁻¹/z + O(z⁻²) and R(z) = O(1/z): nothing accumulates, and
    //     e_{n+1} ≈ e₃ᵀA⁻¹Δ / z = (−0.3 h⁴ g⁽⁴⁾(t_n)/24 − 0.84 h⁵ g⁽⁵⁾(t_n)/120 + O(h⁶)) / z,
    // where −0.3 and −0.84 are e₃ᵀA⁻¹(c^k − kAc^{k−1}) for k = 4, 5 (from the closed-form A).
    // So the global error is O(h^{q+1}/(hλ)) = O(h³)/|λ|: order 3 in h — the reduction from 5
    // to the stage order — with the tiny constant 0.0125/|λ|. Both the order and the constant
    // are asserted.
    let lambda = -1e6;
    let problem = ProtheroRobinson::new(lambda);
    let t_end = problem.t_end();
    let steps = [0.1, 0.05, 0.025];
    let mut errors = Vec::new();
    for &h in &steps {
        let (y, _) = fixed_run(&problem, h);
        let error = y[0] - t_end.sin();
        let t_n = t_end - h;
        let predicted = (-0.3 * h.powi(4) * t_n.sin() / 24.0
            - 0.84 * h.powi(5) * t_n.cos() / 120.0)
            / (h * lambda);
        println!("h = {h}: error {error:e}, predicted {predicted:e}");
        // Neglected: the O(h⁶) term (−1.542 h⁶/720 relative to 0.3 h⁴/24: ≤ 0.2 % at h = 0.1),
        // the O(1/z²) terms and R(z) e_n (≤ 3/|z| ≤ 1.2e-4 relative), round-off in y (≈ 1e-16
        // against errors ≥ 1.5e-13, ≤ 0.1 %) and the Newton residual (κ·w ≈ 4e-15 at most, in
        // practice far smaller for this linear problem with exact Jacobian): 2 % covers them.
        assert!(
            relative_eq!(error, predicted, epsilon = 0.0, max_relative = 0.02),
            "h = {h}: error {error:e} vs predicted {predicted:e}"
        );
        errors.push(error.abs());
    }
    // Order 3 (not 5) in h; the O(h⁵/z) term shifts the slope by < 0.05 for these h.
    let slopes = pairwise_log_log_slopes(&steps, &errors).unwrap();
    for s in &slopes {
        assert!(abs_diff_eq!(*s, 3.0, epsilon = 0.3), "slopes {slopes:?}");
    }
}
