//! Every failure of Radau5 ends in its typed error, with the time (and step) where it happened.

use approx::assert_abs_diff_eq;
use mol_core::{MassMatrix, Matrix, OdeSystem, StateRefused};
use mol_problems::{ReferenceProblem, RefuseAfter, RefuseFirst, Robertson};
use mol_time::radau::{Radau5, RadauOptions};
use mol_time::{Options, SolverError, Stepper};

fn integrate<S: OdeSystem>(sys: &S, y0: &[f64], options: &Options, t_end: f64) -> SolverError {
    let mut radau = Radau5::new(sys, 0.0, y0, options, RadauOptions::default()).unwrap();
    loop {
        if let Err(e) = radau.step(sys, t_end) {
            return e;
        }
        assert!(radau.t() < t_end, "integration was expected to fail");
    }
}

#[test]
fn persistent_refusal_after_halvings() {
    // Every stage beyond t = 0 is refused: h is halved max_refusals = 20 times, then the
    // error reports the count and the last refusal, at the start of the failing step.
    let err = integrate(
        &RefuseAfter { t_refuse: 0.0 },
        &[1.0],
        &Options::default(),
        1.0,
    );
    match err {
        SolverError::PersistentRefusal {
            t,
            refusals,
            refusal,
        } => {
            assert_eq!(t, 0.0);
            assert_eq!(refusals, 21);
            assert_eq!(refusal.index, 0);
        }
        other => panic!("expected PersistentRefusal, got {other:?}"),
    }
}

#[test]
fn transient_refusals_are_retried_and_counted() {
    // Three refusals: the first step is halved three times, then the integration proceeds.
    let sys = RefuseFirst::new(3);
    let options = Options {
        initial_step: Some(0.1),
        ..Options::default()
    };
    let mut radau = Radau5::new(&sys, 0.0, &[1.0], &options, RadauOptions::default()).unwrap();
    radau.step(&sys, 1.0).unwrap();
    assert_eq!(radau.stats().refusals, 3);
    assert_eq!(radau.t(), 0.1 * 0.5f64.powi(3));
    while radau.t() < 1.0 {
        radau.step(&sys, 1.0).unwrap();
    }
    // The exact solution e^{−t}: within 10 tolerances (rtol = 1e-6, atol = 1e-8).
    assert_abs_diff_eq!(
        radau.y()[0],
        (-1f64).exp(),
        epsilon = 10.0 * (1e-8 + 1e-6 * 0.37)
    );
}

/// y' = 1e10 sin(1e10 y) with a (wrong) zero Jacobian: simplified Newton is a fixed-point
/// iteration with Lipschitz constant ~ h·1e20/γ and diverges for every representable step.
struct Wild;

impl OdeSystem for Wild {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        f[0] = 1e10 * (1e10 * y[0]).sin();
        Ok(())
    }
    fn jacobian(&self, _t: f64, _y: &[f64], _jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        Some(Ok(()))
    }
}

#[test]
fn newton_failure_is_reported_after_the_budget() {
    let options = Options {
        initial_step: Some(1e-3),
        ..Options::default()
    };
    match integrate(&Wild, &[0.3], &options, 1.0) {
        SolverError::NewtonFailure { t, h, failures } => {
            assert_eq!(t, 0.0);
            assert_eq!(failures, 21);
            // Every failure at least halves h (slow convergence shrinks by 0.8 q^{−1/…} ≤ 0.8
            // as well, with q ≥ 1).
            assert!(h < 1e-3 * 0.8f64.powi(20), "h = {h}");
        }
        other => panic!("expected NewtonFailure, got {other:?}"),
    }
}

/// y' = NaN for t > 0.
struct NotANumber;

impl OdeSystem for NotANumber {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, _y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        f[0] = if t > 0.0 { f64::NAN } else { 1.0 };
        Ok(())
    }
}

#[test]
fn non_finite_values_are_reported() {
    // A given first step keeps the NaN out of the constructor (Hairer's initial-step
    // algorithm would already meet it at t0 + h0 and report it from `new`).
    let options = Options {
        initial_step: Some(1e-2),
        ..Options::default()
    };
    match integrate(&NotANumber, &[1.0], &options, 1.0) {
        SolverError::NonFinite { t, index } => {
            assert_eq!(t, 0.0);
            assert_eq!(index, 0);
        }
        other => panic!("expected NonFinite, got {other:?}"),
    }
}

/// y' = y², y(0) = 1: blows up at t = 1.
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

#[test]
fn step_size_below_the_floor() {
    // With h_min = 1e-4 the solver cannot follow y = 1/(1 − t) past t ≈ 1 − O(1e-4·…).
    let options = Options {
        min_step: 1e-4,
        ..Options::default()
    };
    match integrate(&BlowUp, &[1.0], &options, 2.0) {
        SolverError::StepSizeTooSmall { t, h, h_min, .. } => {
            assert_eq!(h_min, 1e-4);
            assert!(h < 1e-4);
            assert!(t > 0.9 && t < 1.0, "t = {t}");
        }
        other => panic!("expected StepSizeTooSmall, got {other:?}"),
    }
}

#[test]
fn step_budget() {
    // Robertson needs hundreds of steps; a budget of 10 attempts runs out.
    let problem = Robertson;
    let options = Options {
        max_steps: 10,
        ..Options::default()
    };
    match integrate(
        &problem,
        &problem.initial_state(),
        &options,
        problem.t_end(),
    ) {
        SolverError::TooManySteps { t, max_steps } => {
            assert_eq!(max_steps, 10);
            assert!(t > 0.0 && t < 1.0);
        }
        other => panic!("expected TooManySteps, got {other:?}"),
    }
}

#[test]
fn invalid_inputs_are_rejected() {
    let options = Options::default();
    // Radau options out of range name the field.
    let mut bad = RadauOptions::default();
    bad.jacobian.hold_upper = 0.5;
    assert!(matches!(
        Radau5::new(&BlowUp, 0.0, &[1.0], &options, bad),
        Err(SolverError::InvalidOption {
            name: "jacobian.hold_upper",
            ..
        })
    ));
    // A refused initial state: the refusal, as for every method.
    assert!(matches!(
        Radau5::new(
            &RefuseAfter { t_refuse: -1.0 },
            0.0,
            &[1.0],
            &options,
            RadauOptions::default()
        ),
        Err(SolverError::PersistentRefusal {
            t: 0.0,
            refusals: 1,
            refusal: StateRefused { index: 0, .. }
        })
    ));
    // Wrong length.
    assert!(matches!(
        Radau5::new(&BlowUp, 0.0, &[1.0, 2.0], &options, RadauOptions::default()),
        Err(SolverError::InvalidInitialState { .. })
    ));
    // Dense output outside the last step, and a stop time in the past.
    let mut radau = Radau5::new(&BlowUp, 0.0, &[1.0], &options, RadauOptions::default()).unwrap();
    radau.step(&BlowUp, 0.5).unwrap();
    let mut out = [0.0];
    assert!(matches!(
        radau.interpolate(radau.t() + 1.0, &mut out),
        Err(SolverError::OutsideStep { .. })
    ));
    assert!(matches!(
        radau.step(&BlowUp, 0.0),
        Err(SolverError::InvalidOption { name: "t_stop", .. })
    ));
}

/// A singular mass matrix whose algebraic row does not depend on y: every iteration matrix
/// `c·M − J` is singular, for every h.
struct SingularDae {
    mass: MassMatrix,
}

impl OdeSystem for SingularDae {
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        f[0] = -y[0];
        f[1] = t;
        Ok(())
    }
    fn mass(&self) -> &MassMatrix {
        &self.mass
    }
}

#[test]
fn singular_iteration_matrix_is_a_linalg_error() {
    let sys = SingularDae {
        mass: MassMatrix::Diagonal(vec![1.0, 0.0]),
    };
    match integrate(&sys, &[1.0, 0.0], &Options::default(), 1.0) {
        SolverError::Linalg { t, .. } => assert_eq!(t, 0.0),
        other => panic!("expected Linalg, got {other:?}"),
    }
}
