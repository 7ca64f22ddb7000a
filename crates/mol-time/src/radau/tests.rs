//! Unit tests of the assembled integrator: general mass matrices, Jacobian and LU reuse in
//! fixed-step mode, and restarts.

use super::{Radau5, RadauOptions};
use crate::{Options, Stepper};
use faer::Mat;
use mol_core::{MassMatrix, Matrix, OdeSystem, StateRefused};
use mol_problems::{scaled_error, LinearDecay, ReferenceProblem};

/// `M y' = M A y` with the general (non-diagonal, non-symmetric) constant mass
/// `M = [[2, 1], [0.5, 3]]` and LinearDecay's `A`: the same solution `e^{−t}(cos t, −sin t)`.
struct MassLinear {
    mass: MassMatrix,
}

const M: [[f64; 2]; 2] = [[2.0, 1.0], [0.5, 3.0]];
const A: [[f64; 2]; 2] = [[-1.0, 1.0], [-1.0, -1.0]];

fn ma(i: usize, j: usize) -> f64 {
    M[i][0] * A[0][j] + M[i][1] * A[1][j]
}

impl MassLinear {
    fn new() -> Self {
        Self {
            mass: MassMatrix::General(Matrix::Dense(Mat::from_fn(2, 2, |i, j| M[i][j]))),
        }
    }
}

impl OdeSystem for MassLinear {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        for (i, fi) in f.iter_mut().enumerate() {
            *fi = ma(i, 0) * y[0] + ma(i, 1) * y[1];
        }
        Ok(())
    }
    fn mass(&self) -> &MassMatrix {
        &self.mass
    }
}

fn run_to<S: OdeSystem>(radau: &mut Radau5, sys: &S, t_end: f64) {
    while radau.t() < t_end {
        radau.step(sys, t_end).unwrap();
    }
}

#[test]
fn general_mass_matrix_gives_the_identity_mass_solution() {
    let (rtol, atol) = (1e-8, 1e-10);
    let options = Options::with_tolerances(rtol, atol);
    let sys = MassLinear::new();
    let mut radau = Radau5::new(&sys, 0.0, &[1.0, 0.0], &options, RadauOptions::default()).unwrap();
    run_to(&mut radau, &sys, 1.0);
    let exact = LinearDecay.exact(1.0).unwrap();
    let err = scaled_error(radau.y(), &exact, rtol, atol);
    // Same criterion as the adaptive tests: within 10× the requested tolerance.
    assert!(err < 10.0, "scaled error {err}");
    // M is invertible, so the collocation equations (M Z = h(A_RK ⊗ MA)(y + Z)) and the error
    // estimate ((γ/h·M − MA)⁻¹ M[…] = (γ/h − A)⁻¹[…]) are those of y' = Ay in exact
    // arithmetic: the step sequence matches the identity-mass run up to round-off (here with a
    // finite-difference Jacobian against an analytic one).
    let mut plain = Radau5::new(
        &LinearDecay,
        0.0,
        &[1.0, 0.0],
        &options,
        RadauOptions::default(),
    )
    .unwrap();
    run_to(&mut plain, &LinearDecay, 1.0);
    let (a, b) = (radau.stats().accepted_steps, plain.stats().accepted_steps);
    assert!(a.abs_diff(b) <= 1, "{a} vs {b} steps");
}

#[test]
fn fixed_steps_reuse_the_jacobian_and_the_factorisations() {
    // A linear problem with exact Jacobian: Newton converges with θ ≈ 0 ≤ θ̄, so J is evaluated
    // once, and the constant step keeps both LU factorisations; only the last step, clipped
    // to the end time (its size differs from h by round-off), may refactorise.
    let h = 0.1;
    let mut radau = Radau5::new(
        &LinearDecay,
        0.0,
        &[1.0, 0.0],
        &Options::fixed(h),
        RadauOptions::default(),
    )
    .unwrap();
    run_to(&mut radau, &LinearDecay, 1.0);
    let stats = radau.stats();
    assert_eq!(stats.accepted_steps, 10);
    assert_eq!(stats.jacobian_evals, 1);
    assert!(stats.lu_factorisations <= 4, "{stats}");
    assert_eq!(stats.rejected_steps, 0);
}

#[test]
fn reset_restarts_like_a_fresh_integrator() {
    let options = Options::with_tolerances(1e-6, 1e-9);
    let mut radau = Radau5::new(
        &LinearDecay,
        0.0,
        &[1.0, 0.0],
        &options,
        RadauOptions::default(),
    )
    .unwrap();
    run_to(&mut radau, &LinearDecay, 0.5);
    let y_half = radau.y().to_vec();
    // Restart at t = 0.5 from the state reached and compare with a fresh integrator there.
    radau.reset(0.5, &y_half).unwrap();
    assert_eq!(radau.t_previous(), 0.5);
    run_to(&mut radau, &LinearDecay, 1.0);
    let mut fresh = Radau5::new(
        &LinearDecay,
        0.5,
        &y_half,
        &options,
        RadauOptions::default(),
    )
    .unwrap();
    run_to(&mut fresh, &LinearDecay, 1.0);
    // Same state and step sequence: bitwise-identical results.
    assert_eq!(radau.y(), fresh.y());
    assert_eq!(radau.name(), "radau5");
}
