//! Adaptive SDIRK runs on the stiff benchmarks of the Test Set for IVP Solvers, for every
//! registered tableau: end error against the published reference, in units of the tolerance.

use mol_problems::{
    scaled_error, Hires, ReferenceProblem, Robertson, RobertsonDae, VanDerPol, WithoutJacobian,
};
use mol_time::sdirk::{all_tableaus, Sdirk, SdirkOptions, SdirkTableau};
use mol_time::{solve, Options, OutputSpec, Stats, Stepper};
use std::time::Instant;

/// Integrates `problem` to its end time; returns the scaled end error against `reference`
/// and the statistics.
fn run_against<P: ReferenceProblem>(
    problem: &P,
    reference: &[f64],
    tableau: &SdirkTableau,
    rtol: f64,
    atol: f64,
) -> (f64, Stats) {
    let options = Options::with_tolerances(rtol, atol);
    let sdirk = SdirkOptions::with_tableau(tableau.clone());
    let start = Instant::now();
    let mut stepper = Sdirk::new(
        problem,
        problem.t0(),
        &problem.initial_state(),
        &options,
        sdirk,
    )
    .unwrap();
    let sol = solve(
        &mut stepper,
        problem,
        problem.t_end(),
        &OutputSpec::default(),
    )
    .unwrap();
    let err = scaled_error(stepper.y(), reference, rtol, atol);
    println!(
        "{:14} rtol {rtol:.0e}: scaled error {err:7.3}  [{}]  {:.1} ms",
        tableau.name(),
        sol.stats,
        start.elapsed().as_secs_f64() * 1e3
    );
    (err, sol.stats)
}

/// [`run_against`] the problem's own reference.
fn run<P: ReferenceProblem>(
    problem: &P,
    tableau: &SdirkTableau,
    rtol: f64,
    atol: f64,
) -> (f64, Stats) {
    run_against(problem, &problem.reference(), tableau, rtol, atol)
}

/// The tolerances of the brief: the end error must stay below 10 tolerances at each.
const RTOLS: [f64; 4] = [1e-4, 1e-6, 1e-8, 1e-10];

/// Tolerance proportionality: the scaled error is below 10 at every tolerance. The controller
/// bounds the local error of each step by the tolerance; the end error accumulates the local
/// errors, damped on these dissipative problems, so a small multiple of the tolerance is the
/// expected outcome and 10 (the brief's bound) leaves room for it without hiding a method that
/// misses its tolerance by orders of magnitude.
fn assert_tolerance_proportional<P: ReferenceProblem>(
    problem: &P,
    reference: &[f64],
    atol_over_rtol: f64,
) {
    for t in all_tableaus() {
        for rtol in RTOLS {
            let (err, _) = run_against(problem, reference, &t, rtol, atol_over_rtol * rtol);
            assert!(
                err < 10.0,
                "{} at rtol {rtol:e}: scaled error {err}",
                t.name()
            );
        }
    }
}

#[test]
fn robertson_to_1e11() {
    // atol = 1e-6·rtol as in Hairer & Wanner's Robertson runs: y2 peaks at 3.6e-5.
    assert_tolerance_proportional(&Robertson, &Robertson.reference(), 1e-6);
}

#[test]
fn hires() {
    // atol = 1e-4·rtol (Hairer & Wanner's HIRES setting): components reach 1e-4·scale.
    assert_tolerance_proportional(&Hires, &Hires.reference(), 1e-4);
}

#[test]
fn van_der_pol_eps_1e6() {
    // atol = rtol, the Test Set's setting for VDPOL; reference at t = 2 from the Test Set
    // (Mazzia & Magherini, problem VDPOL, ε = 1e-6).
    let problem = VanDerPol::new(1e-6);
    assert_tolerance_proportional(&problem, &problem.reference(), 1.0);
}

#[test]
fn van_der_pol_with_the_raw_error_estimate() {
    // The unfiltered estimate (SdirkOptions::error_filter = false) also keeps every tableau
    // within 10 tolerances (same reference and atol = rtol as above).
    let problem = VanDerPol::new(1e-6);
    let reference = problem.reference();
    for t in all_tableaus() {
        for rtol in [1e-4, 1e-6, 1e-8] {
            let options = Options::with_tolerances(rtol, rtol);
            let sdirk = SdirkOptions {
                error_filter: false,
                ..SdirkOptions::with_tableau(t.clone())
            };
            let mut stepper =
                Sdirk::new(&problem, 0.0, &problem.initial_state(), &options, sdirk).unwrap();
            solve(
                &mut stepper,
                &problem,
                problem.t_end(),
                &OutputSpec::default(),
            )
            .unwrap();
            let err = scaled_error(stepper.y(), &reference, rtol, rtol);
            println!(
                "{:14} raw estimate rtol {rtol:.0e}: scaled error {err:.3} [{}]",
                t.name(),
                stepper.stats()
            );
            assert!(err < 10.0, "{} at {rtol:e}: {err}", t.name());
        }
    }
}

#[test]
fn robertson_dae_with_singular_mass() {
    // The conservation law is an algebraic row (mass diag(1, 1, 0)): the stiffly accurate
    // methods keep y_{n+1} on the constraint, since it is the last stage.
    let problem = RobertsonDae::default();
    for t in all_tableaus() {
        for rtol in [1e-4, 1e-6, 1e-8] {
            let options = Options::with_tolerances(rtol, 1e-6 * rtol);
            let sdirk = SdirkOptions::with_tableau(t.clone());
            let mut stepper =
                Sdirk::new(&problem, 0.0, &problem.initial_state(), &options, sdirk).unwrap();
            let mut worst_residual: f64 = 0.0;
            while stepper.t() < problem.t_end() {
                stepper.step(&problem, problem.t_end()).unwrap();
                let y = stepper.y();
                worst_residual = worst_residual.max((y[0] + y[1] + y[2] - 1.0).abs());
            }
            let err = scaled_error(stepper.y(), &problem.reference(), rtol, 1e-6 * rtol);
            println!(
                "{:14} DAE rtol {rtol:.0e}: scaled error {err:.3}, constraint residual {worst_residual:.1e} [{}]",
                t.name(),
                stepper.stats()
            );
            assert!(err < 10.0, "{} at {rtol:e}: {err}", t.name());
            // The constraint is linear, so Newton satisfies it to the iteration's tolerance
            // (κ·atol-weighted ≤ 1e-2·1e-6·rtol) plus round-off (1e-16 · 1).
            assert!(
                worst_residual < 1e-10,
                "{}: residual {worst_residual:e}",
                t.name()
            );
        }
    }
}

#[test]
fn jacobian_is_reused_across_steps_on_hires() {
    // Reuse policy: re-evaluate only after slow contraction (θ > 0.1) or a failure. At
    // rtol 1e-6 the large late steps of ESDIRK4(3)6L[2]SA (h up to 30) contract slowly even
    // with a fresh Jacobian, so it is re-evaluated every 4 steps there (30 for 117); at 1e-8
    // every tableau takes ≥ 400 steps and keeps each Jacobian for ≥ 5 of them.
    for t in all_tableaus() {
        let (_, loose) = run(&Hires, &t, 1e-6, 1e-10);
        let (_, stats) = run(&Hires, &t, 1e-8, 1e-12);
        for s in [loose, stats] {
            assert!(s.jacobian_evals < s.accepted_steps, "{}", t.name());
        }
        let steps = stats.accepted_steps + stats.rejected_steps;
        assert!(
            5 * stats.jacobian_evals < steps,
            "{}: {} Jacobians for {steps} steps",
            t.name(),
            stats.jacobian_evals
        );
        // Step-size holds keep the LU as well.
        assert!(stats.lu_factorisations < steps, "{}", t.name());
    }
}

#[test]
fn finite_difference_jacobian_gives_the_same_accuracy() {
    // HIRES without its analytic Jacobian: the coloured finite differences cost 8 evaluations
    // each (dense structure), which appear in `jacobian_rhs_evals`.
    let problem = WithoutJacobian(Hires);
    for t in all_tableaus() {
        let (err, stats) = run(&problem, &t, 1e-6, 1e-10);
        assert!(err < 10.0, "{}: {err}", t.name());
        assert!(stats.jacobian_rhs_evals >= 8 * stats.jacobian_evals);
    }
}
