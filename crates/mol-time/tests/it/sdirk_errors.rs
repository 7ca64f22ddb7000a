//! Every typed failure of the SDIRK integrator, provoked on purpose, for every tableau.

use approx::{abs_diff_eq, assert_abs_diff_eq};
use mol_core::{OdeSystem, StateRefused};
use mol_problems::{ReferenceProblem, VanDerPol};
use mol_time::sdirk::{all_tableaus, Sdirk, SdirkOptions, SdirkTableau, TableauData};
use mol_time::{solve, NewtonSettings, Options, OutputSpec, SolverError, Stepper};

/// `y' = −y`, refusing every state once `t > t_refuse`, and returning NaN once `t > t_nan`.
struct Decay {
    t_refuse: f64,
    t_nan: f64,
}

impl OdeSystem for Decay {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        if t > self.t_refuse {
            return Err(StateRefused {
                index: 0,
                value: y[0],
                reason: "refuses every state after t_refuse",
            });
        }
        f[0] = if t > self.t_nan { f64::NAN } else { -y[0] };
        Ok(())
    }
}

const PLAIN: Decay = Decay {
    t_refuse: f64::INFINITY,
    t_nan: f64::INFINITY,
};

fn stepper<S: OdeSystem>(
    sys: &S,
    y0: &[f64],
    options: &Options,
    t: &SdirkTableau,
) -> Result<Sdirk, SolverError> {
    Sdirk::new(sys, 0.0, y0, options, SdirkOptions::with_tableau(t.clone()))
}

#[test]
fn persistent_refusal_is_reported_with_the_refusal() {
    // Every state after t0 is refused (a refusal only beyond some t* would instead drive the
    // steps towards t* and end in StepSizeTooSmall, which is also correct).
    let sys = Decay {
        t_refuse: 0.0,
        t_nan: f64::INFINITY,
    };
    let options = Options {
        initial_step: Some(0.1),
        ..Options::default()
    };
    for t in all_tableaus() {
        let mut s = stepper(&sys, &[1.0], &options, &t).unwrap();
        match solve(&mut s, &sys, 1.0, &OutputSpec::default()) {
            Err(SolverError::PersistentRefusal {
                t: at,
                refusals,
                refusal,
            }) => {
                assert!(at == 0.0 && refusals == Options::default().max_refusals + 1);
                assert_eq!(refusal.index, 0);
            }
            other => panic!("{}: expected PersistentRefusal, got {other:?}", t.name()),
        }
        assert!(s.stats().refusals > Options::default().max_refusals);
    }
}

#[test]
fn newton_failure_is_reported_with_t_and_h() {
    // One Newton iteration with κ = 1e-300 can never meet the stopping test: every stage
    // diverges, the step halves, and the failure is reported after max_newton_failures + 1.
    let options = Options {
        max_newton_failures: 3,
        ..Options::default()
    };
    for t in all_tableaus() {
        let sdirk = SdirkOptions {
            newton: NewtonSettings {
                max_iterations: 1,
                kappa: Some(1e-300),
            },
            ..SdirkOptions::with_tableau(t.clone())
        };
        let mut s = Sdirk::new(&PLAIN, 0.0, &[1.0], &options, sdirk).unwrap();
        match s.step(&PLAIN, 1.0) {
            Err(SolverError::NewtonFailure { t: at, h, failures }) => {
                assert_eq!((at, failures), (0.0, 4));
                assert!(h > 0.0 && h.is_finite());
            }
            other => panic!("{}: expected NewtonFailure, got {other:?}", t.name()),
        }
        assert_eq!(s.stats().newton_failures, 4);
    }
}

#[test]
fn non_finite_right_hand_side_is_reported() {
    let sys = Decay {
        t_refuse: f64::INFINITY,
        t_nan: 0.0,
    };
    // Hairer's initial-step probe evaluates f(t0 + h0): it already reports the NaN.
    assert!(matches!(
        stepper(&sys, &[1.0], &Options::default(), &all_tableaus()[0]),
        Err(SolverError::NonFinite { t: 0.0, .. })
    ));
    let options = Options {
        initial_step: Some(0.1),
        ..Options::default()
    };
    for t in all_tableaus() {
        let mut s = stepper(&sys, &[1.0], &options, &t).unwrap();
        assert!(
            matches!(
                s.step(&sys, 1.0),
                Err(SolverError::NonFinite { index: 0, .. })
            ),
            "{}",
            t.name()
        );
    }
    // NaN already at t0 is reported by the constructor.
    let sys = Decay {
        t_refuse: f64::INFINITY,
        t_nan: -1.0,
    };
    assert!(matches!(
        Sdirk::new(
            &sys,
            0.0,
            &[1.0],
            &Options::default(),
            SdirkOptions::default()
        ),
        Err(SolverError::NonFinite { t: 0.0, index: 0 })
    ));
}

#[test]
fn step_budget_and_step_floor_are_enforced() {
    let vdp = VanDerPol::new(1e-6);
    for t in all_tableaus() {
        let options = Options {
            max_steps: 5,
            ..Options::default()
        };
        let mut s = stepper(&vdp, &vdp.initial_state(), &options, &t).unwrap();
        match solve(&mut s, &vdp, vdp.t_end(), &OutputSpec::default()) {
            Err(SolverError::TooManySteps { max_steps: 5, .. }) => {}
            other => panic!("{}: expected TooManySteps, got {other:?}", t.name()),
        }
        // The fast transition near t ≈ 0.8 needs steps far below 1e-3 at rtol 1e-6.
        let options = Options {
            min_step: 1e-3,
            initial_step: Some(1e-2),
            ..Options::default()
        };
        let mut s = stepper(&vdp, &vdp.initial_state(), &options, &t).unwrap();
        match solve(&mut s, &vdp, vdp.t_end(), &OutputSpec::default()) {
            Err(SolverError::StepSizeTooSmall { h, h_min, .. }) => {
                assert!(h < h_min && h_min == 1e-3)
            }
            other => panic!("{}: expected StepSizeTooSmall, got {other:?}", t.name()),
        }
    }
}

#[test]
fn invalid_input_is_rejected() {
    let t = all_tableaus().swap_remove(0);
    assert!(matches!(
        stepper(&PLAIN, &[1.0, 2.0], &Options::default(), &t),
        Err(SolverError::InvalidInitialState { .. })
    ));
    assert!(matches!(
        stepper(&PLAIN, &[1.0], &Options::with_tolerances(2.0, 1e-8), &t),
        Err(SolverError::InvalidOption { name: "rtol", .. })
    ));
    let mut bad = SdirkOptions::default();
    bad.jacobian.max_rate = Some(1.5);
    assert!(matches!(
        Sdirk::new(&PLAIN, 0.0, &[1.0], &Options::default(), bad),
        Err(SolverError::InvalidOption {
            name: "jacobian.max_rate",
            ..
        })
    ));
    // A valid tableau that is not stiffly accurate: the 2-stage order-3 SDIRK of Crouzeix
    // (γ = 1/2 + √3/6) with a backward-Euler embedding. The engine needs y_{n+1} = Z_s.
    let g = 0.5 + 3f64.sqrt() / 6.0;
    let crouzeix = SdirkTableau::new(TableauData {
        name: "crouzeix3",
        citation: "Crouzeix 1975",
        a: vec![vec![g, 0.0], vec![1.0 - 2.0 * g, g]],
        b: vec![0.5, 0.5],
        b_hat: vec![1.0, 0.0],
        c: vec![g, 1.0 - g],
        order: 3,
        embedded_order: 1,
        stiffly_accurate: false,
        l_stable: false,
    })
    .unwrap();
    // The error names the tableau (its stage count, 2, is no name).
    let refused = stepper(&PLAIN, &[1.0], &Options::default(), &crouzeix);
    assert!(matches!(
        refused,
        Err(SolverError::TableauNotStifflyAccurate {
            tableau: "crouzeix3"
        })
    ));
    assert!(refused
        .err()
        .is_some_and(|e| e.to_string().contains("`crouzeix3`")));
    let mut s = stepper(&PLAIN, &[1.0], &Options::default(), &t).unwrap();
    assert!(matches!(
        s.step(&PLAIN, 0.0),
        Err(SolverError::InvalidOption { name: "t_stop", .. })
    ));
}

#[test]
fn reset_restarts_from_a_new_state_and_counts_statistics() {
    for t in all_tableaus() {
        let options = Options::with_tolerances(1e-8, 1e-10);
        let mut s = stepper(&PLAIN, &[1.0], &options, &t).unwrap();
        solve(&mut s, &PLAIN, 1.0, &OutputSpec::default()).unwrap();
        let first = *s.stats();
        assert!(first.accepted_steps > 0 && first.rhs_evals > first.accepted_steps);
        assert!(
            first.newton_iterations > 0 && first.lu_factorisations > 0 && first.jacobian_evals > 0
        );
        // Restart at t = 1 from y = 2: y(2) = 2 e^{−1}.
        s.reset(1.0, &[2.0]).unwrap();
        assert_eq!((s.t(), s.t_previous(), s.y()), (1.0, 1.0, &[2.0][..]));
        solve(&mut s, &PLAIN, 2.0, &OutputSpec::default()).unwrap();
        // Global error ≈ a few local tolerances (1e-8 relative): 1e-7 bounds it.
        assert!(
            abs_diff_eq!(s.y()[0], 2.0 * (-1f64).exp(), epsilon = 1e-7),
            "{}",
            t.name()
        );
        assert!(s.stats().accepted_steps > first.accepted_steps);
        assert_eq!(s.name(), t.name());
    }
}

#[test]
fn fixed_step_mode_takes_exactly_the_given_steps() {
    for t in all_tableaus() {
        let mut s = stepper(&PLAIN, &[1.0], &Options::fixed(0.3), &t).unwrap();
        let sol = solve(
            &mut s,
            &PLAIN,
            1.0,
            &OutputSpec {
                times: vec![],
                every_step: true,
            },
        )
        .unwrap();
        // 0.3, 0.6, 0.9 and the last step clipped to 1.0.
        assert_eq!(sol.t.len(), 4);
        for (k, &tk) in sol.t.iter().take(3).enumerate() {
            assert_abs_diff_eq!(tk, 0.3 * (k + 1) as f64, epsilon = 1e-15);
        }
        assert_eq!(sol.t[3], 1.0);
        assert_eq!((s.stats().accepted_steps, s.stats().rejected_steps), (4, 0));
    }
}
