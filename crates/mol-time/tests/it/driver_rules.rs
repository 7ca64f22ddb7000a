//! The rules of the one step driver, the same for every method: the step budget counts every
//! attempt, a step lands on the stop time when it lies within 1.0001 planned steps, and a stop
//! time closer than the step floor is reached rather than refused.

use mol_problems::{LinearDecay, ReferenceProblem, RefuseFirst};
use mol_time::{Method, Options, SolverError, Stepper};

#[test]
fn the_step_budget_counts_refused_attempts() {
    // Five refused attempts, a budget of three: every method stops at its budget, whatever
    // the kind of the failed attempts (max_refusals = 20 is far away).
    let options = Options {
        initial_step: Some(0.1),
        max_steps: 3,
        ..Options::default()
    };
    for method in Method::registered() {
        let label = method.to_string();
        let sys = RefuseFirst::new(5);
        let mut stepper = method.build(&sys, 0.0, &[1.0], &options).unwrap();
        assert_eq!(
            stepper.step(&sys, 1.0),
            Err(SolverError::TooManySteps {
                t: 0.0,
                max_steps: 3
            }),
            "{label}"
        );
        assert_eq!(stepper.stats().refusals, 3, "{label}");
        // With a budget for all of them the step goes through.
        let sys = RefuseFirst::new(5);
        let options = Options {
            max_steps: 6,
            ..options.clone()
        };
        let mut stepper = method.build(&sys, 0.0, &[1.0], &options).unwrap();
        stepper.step(&sys, 1.0).unwrap();
        assert_eq!(stepper.stats().refusals, 5, "{label}");
    }
}

/// Steps `stepper` to `t_stop` with exactly one call when it lands, asserting that it does.
fn lands<St: Stepper>(stepper: &mut St, t_stop: f64) -> bool {
    stepper.step(&LinearDecay, t_stop).unwrap();
    stepper.t() == t_stop
}

#[test]
fn a_step_lands_on_the_stop_time_within_one_ten_thousandth_of_a_step() {
    let p = LinearDecay;
    for fixed in [true, false] {
        let options = if fixed {
            Options::fixed(0.01)
        } else {
            Options::with_tolerances(1e-6, 1e-9)
        };
        for method in Method::registered() {
            let label = method.to_string();
            let mut stepper = method.build(&p, 0.0, &p.initial_state(), &options).unwrap();
            stepper.step(&p, 1.0).unwrap();
            stepper.step(&p, 1.0).unwrap();
            // 0.5e-4 beyond the planned step: stretched onto the stop time.
            let h = stepper.next_step_size();
            let t_stop = stepper.t() + h * (1.0 + 0.5e-4);
            assert!(lands(&mut stepper, t_stop), "{label}, fixed {fixed}");
            // 2e-4 beyond it: the planned step is taken (or a smaller one, after a
            // rejection), and the stop time is reached by the next step.
            let h = stepper.next_step_size();
            let t_stop = stepper.t() + h * (1.0 + 2e-4);
            assert!(!lands(&mut stepper, t_stop), "{label}, fixed {fixed}");
            while stepper.t() < t_stop {
                stepper.step(&p, t_stop).unwrap();
            }
            assert_eq!(stepper.t(), t_stop, "{label}");
        }
    }
}

/// Integrates `LinearDecay` on to `t = 1` and checks the end state against the exact
/// solution: within 10 tolerances of rtol = 1e-6, atol = 1e-9.
fn finish_within_tolerance<St: Stepper>(stepper: &mut St, label: &str) {
    let p = LinearDecay;
    while stepper.t() < 1.0 {
        stepper.step(&p, 1.0).unwrap();
    }
    let exact = p.exact(1.0).unwrap();
    let err = mol_problems::scaled_error(stepper.y(), &exact, 1e-6, 1e-9);
    assert!(err < 10.0, "{label}: scaled error {err}");
}

#[test]
fn a_stop_time_within_round_off_is_reached_without_a_step() {
    let p = LinearDecay;
    let options = Options::with_tolerances(1e-6, 1e-9);
    for method in Method::registered() {
        let label = method.to_string();
        let mut stepper = method.build(&p, 0.0, &p.initial_state(), &options).unwrap();
        stepper.step(&p, 1.0).unwrap();
        // One ulp ahead: far below the round-off 16 ε |t| of the current time.
        let t_stop = stepper.t().next_up();
        let (y, stats) = (stepper.y().to_vec(), *stepper.stats());
        stepper.step(&p, t_stop).unwrap();
        assert_eq!(stepper.t(), t_stop, "{label}");
        assert_eq!(
            (stepper.y(), stepper.stats()),
            (y.as_slice(), &stats),
            "{label}"
        );
        finish_within_tolerance(&mut stepper, &label);
    }
}

#[test]
fn a_stop_time_closer_than_min_step_is_reached() {
    // min_step bounds the step-size control, not the distance to a stop time: the remainder
    // 0.3 min_step is a step of its own, and the run goes on.
    let p = LinearDecay;
    let min_step = 1e-5;
    let options = Options {
        min_step,
        ..Options::with_tolerances(1e-6, 1e-9)
    };
    for method in Method::registered() {
        let label = method.to_string();
        let mut stepper = method.build(&p, 0.0, &p.initial_state(), &options).unwrap();
        while stepper.next_step_size() < 10.0 * min_step {
            stepper.step(&p, 1.0).unwrap();
        }
        let t_stop = stepper.t() + 0.3 * min_step;
        assert!(lands(&mut stepper, t_stop), "{label}");
        finish_within_tolerance(&mut stepper, &label);
    }
}

#[test]
fn a_fixed_step_above_the_step_bound_is_refused() {
    let p = LinearDecay;
    let options = Options {
        max_step: 0.05,
        ..Options::fixed(0.1)
    };
    for method in Method::registered() {
        let label = method.to_string();
        assert!(
            matches!(
                method.build(&p, 0.0, &p.initial_state(), &options),
                Err(SolverError::InvalidOption {
                    name: "fixed_step",
                    ..
                })
            ),
            "{label}"
        );
    }
}
