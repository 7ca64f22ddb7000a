//! The one Jacobian policy, tuned by `JacobianReuse`, works the same for every method: its
//! knobs have the effect the rules in `jacobian_policy.rs` state, whatever the method.

use mol_problems::{scaled_error, Hires, ReferenceProblem};
use mol_time::{JacobianReuse, Method, Options, Stats, Stepper};

/// `method` with its Jacobian policy changed by `change`.
fn with_reuse(method: &Method, change: impl Fn(&mut JacobianReuse)) -> Method {
    let mut method = method.clone();
    match &mut method {
        Method::Bdf(o) => change(&mut o.jacobian),
        Method::Radau5(o) => change(&mut o.jacobian),
        Method::Sdirk(o) => change(&mut o.jacobian),
    }
    method
}

/// Integrates HIRES at rtol 1e-6: statistics and the scaled error at the end.
fn hires(method: &Method) -> (Stats, f64) {
    let (rtol, atol) = (1e-6, 1e-10);
    let p = Hires;
    let options = Options::with_tolerances(rtol, atol);
    let mut stepper = method.build(&p, 0.0, &p.initial_state(), &options).unwrap();
    while stepper.t() < p.t_end() {
        stepper.step(&p, p.t_end()).unwrap();
    }
    let err = scaled_error(stepper.y(), &p.reference(), rtol, atol);
    (*stepper.stats(), err)
}

#[test]
fn an_age_limit_of_one_step_refreshes_the_jacobian_after_every_step() {
    for method in Method::registered() {
        let label = method.to_string();
        let (stats, err) = hires(&with_reuse(&method, |r| r.max_age = Some(1)));
        // Before the first attempt and after every accepted step but the last: at least as
        // many evaluations as accepted steps.
        assert!(
            stats.jacobian_evals >= stats.accepted_steps,
            "{label}: {stats}"
        );
        assert!(err < 10.0, "{label}: scaled error {err}");
    }
}

#[test]
fn without_rate_and_age_limits_only_failures_refresh_the_jacobian() {
    for method in Method::registered() {
        let label = method.to_string();
        let (stats, err) = hires(&with_reuse(&method, |r| {
            r.max_rate = None;
            r.max_age = None;
        }));
        // The first evaluation, then at most one per failed attempt.
        assert!(
            stats.jacobian_evals <= 1 + stats.newton_failures + stats.rejected_steps,
            "{label}: {stats}"
        );
        assert!(err < 10.0, "{label}: scaled error {err}");
    }
}

#[test]
fn a_refresh_ratio_saves_factorisations_of_every_method() {
    for method in Method::registered() {
        let label = method.to_string();
        let (exact, _) = hires(&with_reuse(&method, |r| r.lu_refresh_ratio = 0.0));
        let (loose, err) = hires(&with_reuse(&method, |r| r.lu_refresh_ratio = 0.3));
        println!("{label}: ratio 0: {exact}; ratio 0.3: {loose}, scaled error {err:.2}");
        assert!(
            loose.lu_factorisations < exact.lu_factorisations,
            "{label}: {loose} against {exact}"
        );
        assert!(err < 10.0, "{label}: scaled error {err}");
    }
}
