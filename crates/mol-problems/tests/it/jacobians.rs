//! Every analytic Jacobian of the problem library agrees with central differences of its
//! right-hand side.

use approx::assert_abs_diff_eq;
use mol_core::{JacobianStructure, Matrix, OdeSystem};
use mol_problems::{
    Hires, LinearDecay, ProtheroRobinson, ReferenceProblem, Robertson, RobertsonDae, VanDerPol,
};

/// Max relative deviation of the analytic Jacobian from central differences at `y`.
fn jacobian_deviation<P: OdeSystem>(p: &P, t: f64, y: &[f64]) -> f64 {
    let n = p.dim();
    let mut jac = Matrix::zeros(n, &JacobianStructure::Dense);
    p.jacobian(t, y, &mut jac).unwrap().unwrap();
    let mut worst: f64 = 0.0;
    for j in 0..n {
        // Central differences: error O(δ²·|f'''|) + O(ε|f|/δ); δ = 1e-6·max(1,|y_j|) keeps both
        // near 1e-10 relative for these polynomial right-hand sides.
        let d = 1e-6 * y[j].abs().max(1.0);
        let (mut yp, mut ym) = (y.to_vec(), y.to_vec());
        yp[j] += d;
        ym[j] -= d;
        let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
        p.rhs(t, &yp, &mut fp).unwrap();
        p.rhs(t, &ym, &mut fm).unwrap();
        let scale = (0..n).map(|i| jac.get(i, j).abs()).fold(1.0, f64::max);
        for i in 0..n {
            let fd = (fp[i] - fm[i]) / (2.0 * d);
            worst = worst.max((fd - jac.get(i, j)).abs() / scale);
        }
    }
    worst
}

#[test]
fn analytic_jacobians_match_central_differences() {
    let y3 = [0.7, 1e-3, 0.3];
    assert!(jacobian_deviation(&Robertson, 0.0, &y3) < 1e-6);
    assert!(jacobian_deviation(&RobertsonDae::default(), 0.0, &y3) < 1e-6);
    let y8: Vec<f64> = (0..8).map(|i| 0.1 + 0.05 * i as f64).collect();
    assert!(jacobian_deviation(&Hires, 0.0, &y8) < 1e-6);
    assert!(jacobian_deviation(&VanDerPol::new(1e-3), 0.0, &[1.5, -0.3]) < 1e-6);
    assert!(jacobian_deviation(&LinearDecay, 0.0, &[0.3, 0.4]) < 1e-6);
    assert!(jacobian_deviation(&ProtheroRobinson::new(-1e6), 0.5, &[0.2]) < 1e-6);
}

#[test]
fn exact_solutions_satisfy_their_equations() {
    // y' from central differences of the exact solution equals f(t, y(t)).
    for t in [0.1, 0.5, 0.9] {
        let d = 1e-5;
        let p = LinearDecay;
        let (yp, ym, y) = (
            p.exact(t + d).unwrap(),
            p.exact(t - d).unwrap(),
            p.exact(t).unwrap(),
        );
        let mut f = vec![0.0; 2];
        p.rhs(t, &y, &mut f).unwrap();
        for i in 0..2 {
            // Truncation d²/6·|y'''| ≈ 1e-11.
            assert_abs_diff_eq!((yp[i] - ym[i]) / (2.0 * d), f[i], epsilon = 1e-9);
        }
        let pr = ProtheroRobinson::new(-1e6);
        let mut f = [0.0];
        pr.rhs(t, &pr.exact(t).unwrap(), &mut f).unwrap();
        assert_abs_diff_eq!(f[0], t.cos(), epsilon = 1e-9);
    }
    // The Robertson reference conserves mass, y1 + y2 + y3 = 1: the printed values sum to
    // 1 − 1.0e-14, i.e. the reference's y3 is good to about 14 digits; no solver test can ask
    // for more than that in y3.
    let r = Robertson.reference();
    assert_abs_diff_eq!(r.iter().sum::<f64>(), 1.0, epsilon = 2e-14);
}
