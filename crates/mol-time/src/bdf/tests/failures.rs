//! Every error variant the integrator reports, provoked on purpose.

use super::run_to;
use crate::bdf::{Bdf, BdfOptions};
use crate::{Options, SolverError, Stepper};
use mol_core::{Matrix, OdeSystem, StateRefused};
use mol_problems::{scaled_error, LinearDecay, ReferenceProblem, RefuseAfter, Robertson};
use std::cell::Cell;

#[test]
fn persistent_refusal_is_reported_with_the_refusal() {
    let sys = RefuseAfter { t_refuse: 0.0 };
    let options = Options::default();
    let mut s = Bdf::new(&sys, 0.0, &[1.0], &options, BdfOptions::default()).unwrap();
    match s.step(&sys, 1.0) {
        Err(SolverError::PersistentRefusal {
            t,
            refusals,
            refusal,
        }) => {
            assert_eq!(t, 0.0);
            assert_eq!(refusals, options.max_refusals + 1);
            assert_eq!(
                refusal.reason,
                "test problem: no state is accepted after t_refuse"
            );
        }
        other => panic!("expected PersistentRefusal, got {other:?}"),
    }
    assert_eq!(s.stats().refusals, options.max_refusals + 1);
}

#[test]
fn occasional_refusals_are_retried_with_smaller_steps() {
    /// The linear system, refusing every tenth evaluation of `f`.
    struct Flaky {
        calls: Cell<usize>,
    }
    impl OdeSystem for Flaky {
        fn dim(&self) -> usize {
            2
        }
        fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
            let calls = self.calls.get() + 1;
            self.calls.set(calls);
            if calls.is_multiple_of(10) {
                return Err(StateRefused {
                    index: 0,
                    value: y[0],
                    reason: "every tenth call",
                });
            }
            LinearDecay.rhs(t, y, f)
        }
        fn jacobian(
            &self,
            t: f64,
            y: &[f64],
            jac: &mut Matrix,
        ) -> Option<Result<(), StateRefused>> {
            LinearDecay.jacobian(t, y, jac)
        }
    }
    let sys = Flaky {
        calls: Cell::new(0),
    };
    let (rtol, atol) = (1e-8, 1e-10);
    let options = Options::with_tolerances(rtol, atol);
    let mut s = Bdf::new(&sys, 0.0, &[1.0, 0.0], &options, BdfOptions::default()).unwrap();
    run_to(&mut s, &sys, 1.0).unwrap();
    // Every tenth of the Newton evaluations was refused, and each refusal retried.
    assert!(
        s.stats().refusals >= s.stats().rhs_evals / 10 - 1,
        "{}",
        s.stats()
    );
    let err = scaled_error(s.y(), &LinearDecay.exact(1.0).unwrap(), rtol, atol);
    assert!(err < 10.0, "{err}");
}

#[test]
fn blow_up_ends_in_step_size_too_small() {
    /// y' = y², y(0) = 1: y = 1/(1 − t) blows up at t = 1.
    struct BlowUp;
    impl OdeSystem for BlowUp {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
            f[0] = y[0] * y[0];
            Ok(())
        }
    }
    let options = Options {
        min_step: 1e-6,
        ..Options::with_tolerances(1e-6, 1e-8)
    };
    let mut s = Bdf::new(&BlowUp, 0.0, &[1.0], &options, BdfOptions::default()).unwrap();
    match run_to(&mut s, &BlowUp, 2.0) {
        Err(SolverError::StepSizeTooSmall { t, h, h_min, .. }) => {
            assert_eq!(h_min, 1e-6);
            assert!(h < h_min);
            // The steps shrink as the singularity approaches: it is reached close to t = 1.
            assert!(t > 0.99 && t < 1.0, "t = {t}");
        }
        other => panic!("expected StepSizeTooSmall, got {other:?}"),
    }
}

#[test]
fn step_budget_ends_in_too_many_steps() {
    let options = Options {
        max_steps: 10,
        ..Options::with_tolerances(1e-6, 1e-12)
    };
    let p = Robertson;
    let mut s = Bdf::new(&p, 0.0, &p.initial_state(), &options, BdfOptions::default()).unwrap();
    match run_to(&mut s, &p, p.t_end()) {
        Err(SolverError::TooManySteps { t, max_steps }) => {
            assert_eq!(max_steps, 10);
            assert!(t > 0.0 && t < p.t_end());
        }
        other => panic!("expected TooManySteps, got {other:?}"),
    }
    let stats = s.stats();
    assert!(stats.accepted_steps + stats.rejected_steps <= 10);
}

#[test]
fn invalid_options_name_the_field() {
    let p = LinearDecay;
    let y0 = p.initial_state();
    let expect_field = |options: &Options, bdf: BdfOptions, field: &str| match Bdf::new(
        &p, 0.0, &y0, options, bdf,
    ) {
        Err(SolverError::InvalidOption { name, .. }) => assert_eq!(name, field),
        Err(other) => panic!("expected InvalidOption({field}), got {other:?}"),
        Ok(_) => panic!("expected InvalidOption({field}), got a stepper"),
    };
    let ok = Options::default();
    let d = BdfOptions::default;
    expect_field(
        &ok,
        BdfOptions {
            max_order: 6,
            ..d()
        },
        "max_order",
    );
    expect_field(
        &ok,
        BdfOptions {
            max_order: 0,
            ..d()
        },
        "max_order",
    );
    expect_field(
        &ok,
        BdfOptions {
            max_order: 3,
            fixed_order: Some(4),
            ..d()
        },
        "fixed_order",
    );
    let mut bad_newton = d();
    bad_newton.newton.kappa = Some(1.5);
    expect_field(&ok, bad_newton, "newton.kappa");
    let mut bad_age = d();
    bad_age.jacobian.max_age = Some(0);
    expect_field(&ok, bad_age, "jacobian.max_age");
    expect_field(
        &ok,
        BdfOptions {
            error_bias: 0.5,
            ..d()
        },
        "error_bias",
    );
    let mut bad_refusal = d();
    bad_refusal.controller_settings.refusal_factor = 1.0;
    expect_field(&ok, bad_refusal, "controller_settings.refusal_factor");
    expect_field(&Options::with_tolerances(2.0, 1e-8), d(), "rtol");
    // Wrong state length.
    assert!(matches!(
        Bdf::new(&p, 0.0, &[1.0], &ok, d()),
        Err(SolverError::InvalidInitialState { .. })
    ));
    // History too short for with_history.
    assert!(matches!(
        Bdf::with_history(&p, 0.0, 0.1, std::slice::from_ref(&y0), &ok, d()),
        Err(SolverError::InvalidOption {
            name: "history (length)",
            ..
        })
    ));
    // Stepping backwards, and dense output outside the last step.
    let mut s = Bdf::new(&p, 0.0, &y0, &ok, d()).unwrap();
    assert!(matches!(
        s.step(&p, 0.0),
        Err(SolverError::InvalidOption { name: "t_stop", .. })
    ));
    s.step(&p, 1.0).unwrap();
    let mut out = [0.0; 2];
    assert!(matches!(
        s.interpolate(s.t() + 1.0, &mut out),
        Err(SolverError::OutsideStep { .. })
    ));
}

#[test]
fn non_finite_right_hand_side_is_reported() {
    /// y' = 1/(y − 1) from y0 = 1: f is infinite at the initial state.
    struct Pole;
    impl OdeSystem for Pole {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
            f[0] = 1.0 / (y[0] - 1.0);
            Ok(())
        }
    }
    assert!(matches!(
        Bdf::new(
            &Pole,
            0.0,
            &[1.0],
            &Options::default(),
            BdfOptions::default()
        ),
        Err(SolverError::NonFinite { t: 0.0, index: 0 })
    ));
}

#[test]
fn newton_failure_in_fixed_step_mode_is_fatal() {
    /// y' = −y³ from y0 = 10 with a step far too large for Newton from the predictor.
    struct Cubic;
    impl OdeSystem for Cubic {
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
            f[0] = -y[0].powi(3);
            Ok(())
        }
    }
    let options = Options::fixed(10.0);
    let bdf = BdfOptions {
        fixed_step_newton: crate::newton::NewtonSettings {
            max_iterations: 3,
            kappa: Some(1e-4),
        },
        ..BdfOptions::default()
    };
    let mut s = Bdf::new(&Cubic, 0.0, &[10.0], &options, bdf).unwrap();
    match s.step(&Cubic, 100.0) {
        Err(SolverError::NewtonFailure { t, h, .. }) => {
            assert_eq!((t, h), (0.0, 10.0));
        }
        other => panic!("expected NewtonFailure, got {other:?}"),
    }
}
