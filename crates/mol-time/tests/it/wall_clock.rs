//! `Options::wall_clock` ends every integrator's run, the cycle runner's and the shooting
//! method's, with `SolverError::WallClock` naming the time reached; a raised `Options::cancel`
//! flag ends them the same way with `SolverError::Cancelled`.
//!
//! The problem is a stiff forced heat equation (40 points, eigenvalues down to −6724) with the
//! step size capped at 1e-4 and the end time at 1e3: 1e7 steps, far more than the default step
//! budget of 1e6 steps. Without the wall-clock check every run below would end with
//! `TooManySteps` instead (after seconds), so the assertions fail if a path ignores the clock.

use mol_core::{JacobianStructure, OdeSystem, StateRefused};
use mol_time::cycles::{rms_relative_difference, run_cycles, CycleStop};
use mol_time::periodic::{shoot, ShootingSettings};
use mol_time::{Cancel, Method, Options, SolverError, Stepper, WallClock, METHOD_NAMES};
use std::time::{Duration, Instant};

const N: usize = 40;
const PERIOD: f64 = 0.01;
const BUDGET: f64 = 0.02;

struct ForcedHeat;

impl OdeSystem for ForcedHeat {
    fn dim(&self) -> usize {
        N
    }
    fn rhs(&self, t: f64, u: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        let h2 = ((N + 1) as f64).powi(2);
        let s = (2.0 * std::f64::consts::PI * t / PERIOD).sin();
        for i in 0..N {
            let left = if i == 0 { 0.0 } else { u[i - 1] };
            let right = if i + 1 == N { 0.0 } else { u[i + 1] };
            f[i] = h2 * (left - 2.0 * u[i] + right) + 50.0 * s;
        }
        Ok(())
    }
    fn jacobian_structure(&self) -> JacobianStructure {
        JacobianStructure::Banded { lower: 1, upper: 1 }
    }
}

fn budgeted(seconds: f64) -> Options {
    Options {
        max_step: 1e-4,
        wall_clock: Some(WallClock::from_now(seconds)),
        ..Options::with_tolerances(1e-8, 1e-10)
    }
}

fn assert_wall_clock(result: Result<(), SolverError>, what: &str) {
    match result {
        Err(SolverError::WallClock { t, seconds }) => {
            assert_eq!(seconds, BUDGET, "{what}");
            assert!(t > 0.0 && t < 1e3, "{what}: t = {t}");
        }
        other => panic!("{what}: expected a wall-clock error, got {other:?}"),
    }
}

#[test]
fn every_integrator_stops_at_its_wall_clock_budget() {
    for name in METHOD_NAMES {
        let method = Method::from_name(name).unwrap();
        let options = budgeted(BUDGET);
        let mut stepper = method.build(&ForcedHeat, 0.0, &[0.0; N], &options).unwrap();
        let result = (|| {
            while stepper.t() < 1e3 {
                stepper.step(&ForcedHeat, 1e3)?;
            }
            Ok(())
        })();
        assert_wall_clock(result, name);
    }
}

#[test]
fn the_cycle_runner_and_shooting_stop_at_the_stepper_budget() {
    let method = Method::from_name("bdf").unwrap();
    let phases: Vec<f64> = (0..=4).map(|k| k as f64 / 4.0).collect();

    let options = budgeted(BUDGET);
    let mut stepper = method.build(&ForcedHeat, 0.0, &[0.0; N], &options).unwrap();
    let stop = CycleStop::Fixed(100_000);
    let report = run_cycles(
        &mut stepper,
        &ForcedHeat,
        PERIOD,
        &phases,
        stop,
        rms_relative_difference,
    );
    assert_wall_clock(report.map(|_| ()), "run_cycles");

    // A tolerance no integration reaches keeps Newton and the plain cycles going.
    let options = budgeted(BUDGET);
    let mut stepper = method.build(&ForcedHeat, 0.0, &[0.0; N], &options).unwrap();
    let settings = ShootingSettings {
        max_period_integrations: 100_000,
        ..ShootingSettings::with_tolerance(1e-300)
    };
    let report = shoot(
        &mut stepper,
        &ForcedHeat,
        &options,
        PERIOD,
        &phases,
        &settings,
        rms_relative_difference,
    );
    assert_wall_clock(report.map(|_| ()), "shoot");
}

#[test]
fn an_exhausted_budget_stops_before_the_first_step_and_a_bad_one_is_named() {
    let spent = Options {
        wall_clock: Some(WallClock {
            start: Instant::now() - Duration::from_millis(50),
            seconds: BUDGET,
        }),
        ..Options::default()
    };
    for name in METHOD_NAMES {
        let method = Method::from_name(name).unwrap();
        let mut stepper = method.build(&ForcedHeat, 0.0, &[0.0; N], &spent).unwrap();
        let result = stepper.step(&ForcedHeat, 1.0);
        assert!(
            matches!(result, Err(SolverError::WallClock { t, .. }) if t == 0.0),
            "{name}: {result:?}"
        );
    }
    let bad = Options {
        wall_clock: Some(WallClock::from_now(f64::NAN)),
        ..Options::default()
    };
    match bad.validate(N) {
        Err(SolverError::InvalidOption { name, .. }) => assert_eq!(name, "wall_clock (seconds)"),
        other => panic!("expected InvalidOption, got {other:?}"),
    }
}

/// Options whose flag another thread raises after `after`.
fn cancelled_after(after: Duration) -> (Options, std::thread::JoinHandle<()>) {
    let cancel = Cancel::new();
    let options = Options {
        max_step: 1e-4,
        cancel: Some(cancel.clone()),
        ..Options::with_tolerances(1e-8, 1e-10)
    };
    let raiser = std::thread::spawn(move || {
        std::thread::sleep(after);
        cancel.cancel();
    });
    (options, raiser)
}

fn assert_cancelled(result: Result<(), SolverError>, what: &str) {
    match result {
        Err(SolverError::Cancelled { t }) => assert!(t > 0.0 && t < 1e3, "{what}: t = {t}"),
        other => panic!("{what}: expected a cancellation, got {other:?}"),
    }
}

#[test]
fn a_flag_raised_by_another_thread_stops_every_integrator_and_shooting() {
    let after = Duration::from_millis(20);
    for name in METHOD_NAMES {
        let method = Method::from_name(name).unwrap();
        let (options, raiser) = cancelled_after(after);
        let mut stepper = method.build(&ForcedHeat, 0.0, &[0.0; N], &options).unwrap();
        let result = (|| {
            while stepper.t() < 1e3 {
                stepper.step(&ForcedHeat, 1e3)?;
            }
            Ok(())
        })();
        raiser.join().unwrap();
        assert_cancelled(result, name);
    }
    let method = Method::from_name("bdf").unwrap();
    let phases: Vec<f64> = (0..=4).map(|k| k as f64 / 4.0).collect();
    let (options, raiser) = cancelled_after(after);
    let mut stepper = method.build(&ForcedHeat, 0.0, &[0.0; N], &options).unwrap();
    let settings = ShootingSettings {
        max_period_integrations: 100_000,
        ..ShootingSettings::with_tolerance(1e-300)
    };
    let report = shoot(
        &mut stepper,
        &ForcedHeat,
        &options,
        PERIOD,
        &phases,
        &settings,
        rms_relative_difference,
    );
    raiser.join().unwrap();
    assert_cancelled(report.map(|_| ()), "shoot");
}
