//! Fixed-step convergence orders and dense output of every registered SDIRK tableau.

use approx::abs_diff_eq;
use mol_core::metrics::{log_log_slope, max_absolute};
use mol_core::OdeSystem;
use mol_problems::{LinearDecay, ProtheroRobinson, ReferenceProblem};
use mol_time::sdirk::{all_tableaus, Sdirk, SdirkOptions, SdirkTableau};
use mol_time::{solve, Options, OutputSpec, Stepper};

/// Max-norm error at `t_end` of a fixed-step run with `steps` steps.
fn fixed_step_error<P: ReferenceProblem>(problem: &P, tableau: &SdirkTableau, steps: u32) -> f64 {
    let (t0, t1) = (problem.t0(), problem.t_end());
    let options = Options::fixed((t1 - t0) / f64::from(steps));
    let sdirk = SdirkOptions::with_tableau(tableau.clone());
    let mut stepper = Sdirk::new(problem, t0, &problem.initial_state(), &options, sdirk).unwrap();
    solve(&mut stepper, problem, t1, &OutputSpec::default()).unwrap();
    assert_eq!(stepper.stats().accepted_steps, steps as usize);
    max_absolute(stepper.y(), &problem.reference()).unwrap()
}

/// Least-squares slope of log(error) against log(h) over step counts `steps`.
fn observed_order<P: ReferenceProblem>(problem: &P, tableau: &SdirkTableau, steps: &[u32]) -> f64 {
    let (h, errors): (Vec<f64>, Vec<f64>) = steps
        .iter()
        .map(|&m| {
            let e = fixed_step_error(problem, tableau, m);
            println!("{} m = {m}: error {e:e}", tableau.name());
            (1.0 / f64::from(m), e)
        })
        .unzip();
    log_log_slope(&h, &errors).unwrap()
}

#[test]
fn fixed_step_order_on_a_linear_system_is_the_classical_order() {
    for t in all_tableaus() {
        // h = 1/8 … 1/64 on [0, 1]: errors 1e-5 … 1e-11 for order 4, well above the Newton
        // tolerance of fixed-step mode (1e-12 · 0.03) and round-off.
        let p = observed_order(&LinearDecay, &t, &[8, 16, 32, 64]);
        println!(
            "{}: observed order {p:.3} (classical {})",
            t.name(),
            t.order()
        );
        // Asymptotic slopes carry an O(h) correction; 0.3 is the brief's tolerance.
        assert!(
            abs_diff_eq!(p, t.order() as f64, epsilon = 0.3),
            "{}: slope {p}",
            t.name()
        );
    }
}

#[test]
fn prothero_robinson_shows_order_reduction_to_the_stage_order() {
    // y' = λ(y − sin t) + cos t, λ = −1e6, h = 1/10 … 1/80: h|λ| ≥ 1.25e4 ≫ 1 (the stiff
    // limit). Writing y = sin + e, the stage errors solve (I − zA)E = 𝟙e_n − Δ with stage
    // defects Δ = O(h^{q+1}) (stage order q), so for a stiffly accurate method
    // e_{n+1} = R(z)e_n − e_sᵀ(I − zA)⁻¹Δ = R(z)e_n + O(h^{q+1}/(hλ)). L-stability makes
    // R(z) = O(1/z) negligible, so the global error is the last local one, C h^q /|λ|:
    // order q in h (Prothero & Robinson 1974; Hairer & Wanner II, §IV.15). Predicted slopes:
    // 1 for SDIRK4 (q = 1), 2 for the ESDIRKs (q = 2), instead of 4 or 3.
    let problem = ProtheroRobinson::new(-1e6);
    for t in all_tableaus() {
        let p = observed_order(&problem, &t, &[10, 20, 40, 80]);
        let q = t.stage_order() as f64;
        println!(
            "{}: observed stiff order {p:.3}, stage order {q}, classical {}",
            t.name(),
            t.order()
        );
        assert!(
            abs_diff_eq!(p, q, epsilon = 0.3),
            "{}: slope {p}, stage order {q}",
            t.name()
        );
    }
}

#[test]
fn dense_output_is_accurate_between_steps() {
    // Adaptive run on the linear system; dense output at 101 points against the exact solution.
    let problem = LinearDecay;
    for t in all_tableaus() {
        for rtol in [1e-5, 1e-8] {
            let options = Options::with_tolerances(rtol, rtol);
            let sdirk = SdirkOptions::with_tableau(t.clone());
            let mut stepper =
                Sdirk::new(&problem, 0.0, &problem.initial_state(), &options, sdirk).unwrap();
            let times: Vec<f64> = (0..=100).map(|k| f64::from(k) / 100.0).collect();
            let sol = solve(&mut stepper, &problem, 1.0, &OutputSpec::at(times.clone())).unwrap();
            let worst = sol
                .t
                .iter()
                .zip(&sol.y)
                .map(|(&tk, y)| {
                    let exact = problem.exact(tk).unwrap();
                    mol_problems::scaled_error(y, &exact, rtol, rtol)
                })
                .fold(0.0, f64::max);
            println!(
                "{} rtol {rtol:e}: worst scaled dense-output error {worst:.3}",
                t.name()
            );
            // The Hermite cubic has an O(h⁴) error like the step itself; with the local error
            // kept below the tolerance, the interpolated error stays within the same bound
            // as the end error (10 tolerances).
            assert!(worst < 10.0, "{}: {worst}", t.name());
        }
    }
}

#[test]
fn dense_output_matches_the_end_points_and_refuses_outside_the_step() {
    let problem = LinearDecay;
    for t in all_tableaus() {
        let options = Options::with_tolerances(1e-6, 1e-6);
        let sdirk = SdirkOptions::with_tableau(t.clone());
        let mut stepper = Sdirk::new(&problem, 0.0, &[1.0, 0.0], &options, sdirk).unwrap();
        stepper.step(&problem, 1.0).unwrap();
        stepper.step(&problem, 1.0).unwrap();
        let mut out = [0.0; 2];
        stepper.interpolate(stepper.t(), &mut out).unwrap();
        assert_eq!(out, [stepper.y()[0], stepper.y()[1]]);
        let outside = stepper.t() + 0.5 * (stepper.t() - stepper.t_previous());
        assert!(matches!(
            stepper.interpolate(outside, &mut out),
            Err(mol_time::SolverError::OutsideStep { .. })
        ));
        assert_eq!(problem.dim(), 2);
    }
}
