//! Adaptive runs on the Test Set problems against their published references, Jacobian reuse,
//! dense output, a general mass matrix, finite-difference Jacobians and restarts.
//!
//! Tolerances. The scaled error is `sqrt(mean(((y − y_ref)/(atol + rtol|y_ref|))²))` at the
//! end time, the error in units of the requested tolerance; the requirement is ≤ 10 (a global
//! error within ten times what was asked per step). `atol` per problem:
//! * Robertson (ODE and DAE): `atol = 1e-6·rtol`, so that `y2` (at most 3.7e-5) is controlled
//!   relatively, floored at `1e-14` because the DAE's algebraic row `y1 + y2 + y3 − 1 = 0` is
//!   evaluated with an absolute round-off of a few `ε`, which a Newton stopping test `κ·atol`
//!   must exceed (with `atol = 1e-16` Newton cannot converge at `t ≈ 1e-7`, where `y3 ≈ 1e-9`).
//! * HIRES: `atol = 1e-4·rtol`; the components at the end time are 1e-4…1e-2 (down to 6e-5
//!   for `y3`), so the weights stay relative.
//! * Van der Pol: `atol = rtol` (the Test Set's choice); the components are O(1).

use super::{bdf_options, run_to};
use crate::bdf::{Bdf, BdfOptions};
use crate::{Options, Stats, Stepper};
use approx::assert_abs_diff_eq;
use mol_core::{MassMatrix, Matrix, OdeSystem, StateRefused};
use mol_problems::{
    scaled_error, Hires, LinearDecay, ReferenceProblem, Robertson, RobertsonDae, VanDerPol,
    WithoutJacobian,
};

const RTOLS: [f64; 4] = [1e-4, 1e-6, 1e-8, 1e-10];

/// Integrates `p` over its reference interval; returns the scaled end error and the stats.
fn run<P: ReferenceProblem>(p: &P, rtol: f64, atol: f64, bdf: BdfOptions) -> (f64, Stats) {
    let options = Options::with_tolerances(rtol, atol);
    let mut s = Bdf::new(p, p.t0(), &p.initial_state(), &options, bdf).unwrap();
    run_to(&mut s, p, p.t_end()).unwrap();
    let err = scaled_error(s.y(), &p.reference(), rtol, atol);
    (err, *s.stats())
}

fn check_problem<P: ReferenceProblem>(name: &str, p: &P, atol: impl Fn(f64) -> f64) {
    for rtol in RTOLS {
        let (err, stats) = run(p, rtol, atol(rtol), BdfOptions::default());
        println!("{name} rtol {rtol:e}: scaled error {err:.3}; {stats}");
        assert!(err < 10.0, "{name} rtol {rtol:e}: scaled error {err}");
    }
}

fn robertson_atol(rtol: f64) -> f64 {
    (1e-6 * rtol).max(1e-14)
}

#[test]
fn robertson_to_1e11_within_tolerance() {
    check_problem("Robertson", &Robertson, robertson_atol);
}

#[test]
fn robertson_dae_to_1e11_within_tolerance() {
    check_problem("RobertsonDae", &RobertsonDae::default(), robertson_atol);
    // Mass conservation is the algebraic row itself: it holds to the Newton tolerance.
    let p = RobertsonDae::default();
    let options = Options::with_tolerances(1e-8, 1e-14);
    let mut s = Bdf::new(&p, 0.0, &p.initial_state(), &options, BdfOptions::default()).unwrap();
    run_to(&mut s, &p, p.t_end()).unwrap();
    let y = s.y();
    // κ·w ≈ 0.03 (1e-14 + 1e-8) ≈ 3e-10 bounds the Newton residual of the sum.
    assert_abs_diff_eq!(y[0] + y[1] + y[2], 1.0, epsilon = 3e-10);
}

#[test]
fn hires_within_tolerance() {
    check_problem("HIRES", &Hires, |rtol| 1e-4 * rtol);
}

#[test]
fn van_der_pol_within_tolerance() {
    check_problem("VanDerPol", &VanDerPol::new(1e-6), |rtol| rtol);
}

#[test]
fn ndf_variant_within_tolerance() {
    for rtol in [1e-4, 1e-8] {
        let (err, stats) = run(&Hires, rtol, 1e-4 * rtol, bdf_options(true));
        println!("HIRES NDF rtol {rtol:e}: scaled error {err:.3}; {stats}");
        assert!(err < 10.0, "NDF HIRES rtol {rtol:e}: {err}");
    }
}

#[test]
fn hires_reuses_the_jacobian_and_the_lu() {
    let (_, stats) = run(&Hires, 1e-6, 1e-10, BdfOptions::default());
    let steps = stats.accepted_steps;
    // Jacobians only on the first step, after Newton failures with a stale Jacobian and every
    // 50 steps: measured ~25 steps per Jacobian; 8 leaves margin for platform differences.
    assert!(8 * stats.jacobian_evals < steps, "{stats}");
    // LUs only when c moves by > 30 % or J changes: measured ~8.5 steps per LU.
    assert!(3 * stats.lu_factorisations < steps, "{stats}");
    // Analytic Jacobian: no f evaluations for it.
    assert_eq!(stats.jacobian_rhs_evals, 0);
}

#[test]
fn finite_difference_jacobian_gives_the_same_accuracy() {
    let (err, stats) = run(&WithoutJacobian(Hires), 1e-8, 1e-12, BdfOptions::default());
    assert!(err < 10.0, "{err}");
    // Dense FD Jacobian of dimension 8: 8 perturbed evaluations plus f(t_n, y_n), except on
    // the first step, where f(t0, y0) is at hand.
    assert_eq!(stats.jacobian_rhs_evals, 9 * stats.jacobian_evals - 1);
    let rtol = 1e-6;
    let (err, stats) = run(
        &WithoutJacobian(Robertson),
        rtol,
        robertson_atol(rtol),
        BdfOptions::default(),
    );
    println!("Robertson, FD Jacobian, rtol {rtol:e}: scaled error {err:.3}; {stats}");
    assert!(err < 10.0, "{err}");
    let (err, stats) = run(
        &WithoutJacobian(VanDerPol::new(1e-6)),
        rtol,
        rtol,
        BdfOptions::default(),
    );
    println!("Van der Pol, FD Jacobian, rtol {rtol:e}: scaled error {err:.3}; {stats}");
    assert!(err < 10.0, "{err}");
}

#[test]
fn dense_output_between_steps_matches_the_exact_solution() {
    let p = LinearDecay;
    let (rtol, atol) = (1e-8, 1e-10);
    let options = Options::with_tolerances(rtol, atol);
    let mut s = Bdf::new(&p, 0.0, &p.initial_state(), &options, BdfOptions::default()).unwrap();
    let mut worst_dense: f64 = 0.0;
    let mut worst_step: f64 = 0.0;
    let mut out = [0.0; 2];
    while s.t() < 1.0 {
        s.step(&p, 1.0).unwrap();
        let exact = p.exact(s.t()).unwrap();
        worst_step = worst_step.max(scaled_error(s.y(), &exact, rtol, atol));
        for frac in [0.25, 0.5, 0.75] {
            let t = s.t_previous() + frac * (s.t() - s.t_previous());
            s.interpolate(t, &mut out).unwrap();
            worst_dense = worst_dense.max(scaled_error(&out, &p.exact(t).unwrap(), rtol, atol));
        }
    }
    println!("dense output: worst scaled error {worst_dense:.3}, at steps {worst_step:.3}");
    // The interpolant's own error is of the size of the local error estimate (≤ tolerance),
    // on top of the global error at the steps.
    assert!(
        worst_dense < worst_step + 1.0,
        "{worst_dense} vs {worst_step}"
    );
    assert!(worst_dense < 10.0);
}

/// `B y' = B A y` for the linear system `y' = A y` and a constant invertible non-diagonal `B`:
/// the same exact solution through a general mass matrix.
struct MixedMass {
    mass: MassMatrix,
    b: [[f64; 2]; 2],
}

impl OdeSystem for MixedMass {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        let mut g = [0.0; 2];
        LinearDecay.rhs(t, y, &mut g)?;
        for i in 0..2 {
            f[i] = self.b[i][0] * g[0] + self.b[i][1] * g[1];
        }
        Ok(())
    }
    fn mass(&self) -> &MassMatrix {
        &self.mass
    }
}

#[test]
fn general_mass_matrix_reproduces_the_exact_solution() {
    let b = [[2.0, 1.0], [0.5, 3.0]];
    let mut m = Matrix::zeros(2, &mol_core::JacobianStructure::Dense);
    for i in 0..2 {
        for j in 0..2 {
            m.set(i, j, b[i][j]).unwrap();
        }
    }
    let sys = MixedMass {
        mass: MassMatrix::General(m),
        b,
    };
    let (rtol, atol) = (1e-8, 1e-10);
    let options = Options::with_tolerances(rtol, atol);
    let mut s = Bdf::new(&sys, 0.0, &[1.0, 0.0], &options, BdfOptions::default()).unwrap();
    run_to(&mut s, &sys, 1.0).unwrap();
    let err = scaled_error(s.y(), &LinearDecay.exact(1.0).unwrap(), rtol, atol);
    assert!(err < 10.0, "{err}");
}

#[test]
fn reset_restarts_from_a_new_state() {
    let p = LinearDecay;
    let (rtol, atol) = (1e-8, 1e-10);
    let options = Options::with_tolerances(rtol, atol);
    let mut s = Bdf::new(&p, 0.0, &p.initial_state(), &options, BdfOptions::default()).unwrap();
    run_to(&mut s, &p, 0.5).unwrap();
    // Restart at t = 0.5 from the exact state: the history is discarded, the order drops to 1.
    s.reset(0.5, &p.exact(0.5).unwrap()).unwrap();
    assert_eq!((s.t(), s.t_previous()), (0.5, 0.5));
    run_to(&mut s, &p, 1.0).unwrap();
    assert!(scaled_error(s.y(), &p.exact(1.0).unwrap(), rtol, atol) < 10.0);
}

/// `y' = −y + H(t − 1/2)`, `y(0) = 1`: a jump in the forcing, as a switched load produces.
/// Exact: `y = e^{−t}` before `t = 1/2`, `y = e^{−t} + 1 − e^{−(t − 1/2)}` after.
struct SwitchedLoad;

impl OdeSystem for SwitchedLoad {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        f[0] = -y[0] + if t >= 0.5 { 1.0 } else { 0.0 };
        Ok(())
    }
}

#[test]
fn a_jump_in_the_forcing_is_stepped_over_accurately() {
    let exact = |t: f64| (-t).exp() + if t >= 0.5 { 1.0 - (0.5 - t).exp() } else { 0.0 };
    for rtol in [1e-4, 1e-8] {
        let atol = rtol;
        let options = Options::with_tolerances(rtol, atol);
        let mut s = Bdf::new(&SwitchedLoad, 0.0, &[1.0], &options, BdfOptions::default()).unwrap();
        run_to(&mut s, &SwitchedLoad, 2.0).unwrap();
        let err = scaled_error(s.y(), &[exact(2.0)], rtol, atol);
        println!(
            "switched load rtol {rtol:e}: scaled error {err:.3}; {}",
            s.stats()
        );
        assert!(err < 10.0, "rtol {rtol:e}: {err}");
    }
}
