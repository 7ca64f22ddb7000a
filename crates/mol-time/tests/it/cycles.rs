//! `cycles::run_cycles` on a forced linear problem with a known periodic solution.
//!
//! `y' = −λ y + sin(ωt)`, `ω = 2π/T`: the periodic solution is
//! `y_p = (λ sin ωt − ω cos ωt)/(λ² + ω²)` and the transient `(y0 − y_p(0)) e^{−λt}` decays by
//! `e^{−λT}` per cycle, so the cycle-to-cycle difference falls geometrically at that rate.

use approx::{abs_diff_eq, assert_abs_diff_eq, relative_eq};
use mol_core::{OdeSystem, StateRefused};
use mol_time::cycles::{rms_relative_difference, run_cycles, CycleStop};
use mol_time::{Method, Options, METHOD_NAMES};
use std::f64::consts::PI;

struct Forced {
    lambda: f64,
    omega: f64,
}

impl Forced {
    fn periodic(&self, t: f64) -> f64 {
        let (l, w) = (self.lambda, self.omega);
        (l * (w * t).sin() - w * (w * t).cos()) / (l * l + w * w)
    }
}

impl OdeSystem for Forced {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        // Offset by 2 so that the state never crosses zero (relative differences stay defined).
        f[0] = -self.lambda * (y[0] - 2.0) + (self.omega * t).sin();
        Ok(())
    }
}

#[test]
fn cycles_reach_the_periodic_solution_at_the_predicted_rate() {
    let period = 0.5;
    let sys = Forced {
        lambda: 3.0,
        omega: 2.0 * PI / period,
    };
    let phases: Vec<f64> = (0..=10).map(|k| k as f64 / 10.0).collect();
    for name in METHOD_NAMES {
        let method = Method::from_name(name).unwrap();
        let mut stepper = method
            .build(&sys, 0.0, &[2.0], &Options::with_tolerances(1e-10, 1e-12))
            .unwrap();
        let tol = 1e-7;
        let report = run_cycles(
            &mut stepper,
            &sys,
            period,
            &phases,
            CycleStop::Periodic {
                tolerance: tol,
                max_cycles: 100,
            },
            rms_relative_difference,
        )
        .unwrap();
        assert!(report.converged, "{name}");
        // Successive differences shrink by e^{−λT} = e^{−1.5} = 0.223 per cycle, up to the
        // transient's share of the relative-difference denominators (~1e-5 by the fifth
        // cycle) and the integration error (~1e-10 against differences of ~1e-5).
        let ratio = report.history[4] / report.history[3];
        assert!(
            abs_diff_eq!(ratio, (-1.5f64).exp(), epsilon = 1e-4),
            "{name}: ratio {ratio}"
        );
        // The cycle count follows from the exact solution: the difference between cycles c and
        // c + 1 is δ_c = δ_0 e^{−cλT} (to the denominators' transient share), so the first
        // δ_c below tol has c = ⌈ln(δ_0/tol)/(λT)⌉ and the run stops after c + 2 cycles.
        let exact = |t: f64| 2.0 + sys.periodic(t) - sys.periodic(0.0) * (-sys.lambda * t).exp();
        let first: Vec<Vec<f64>> = phases.iter().map(|p| vec![exact(p * period)]).collect();
        let second: Vec<Vec<f64>> = phases
            .iter()
            .map(|p| vec![exact((1.0 + p) * period)])
            .collect();
        let delta0 = rms_relative_difference(&second, &first);
        assert!(
            abs_diff_eq!(report.history[0], delta0, epsilon = 1e-6 * delta0),
            "{name}"
        );
        let predicted = (delta0 / tol).ln() / (sys.lambda * period);
        assert_eq!(
            report.cycles,
            predicted.ceil() as usize + 2,
            "{name}: predicted {predicted}, {:?}",
            report.history
        );
        // The last cycle's samples are the periodic solution, up to the remaining transient
        // (≤ tol/(1 − 0.223) relative) and the integration error.
        for (&t, y) in report.times.iter().zip(&report.states) {
            let exact = 2.0 + sys.periodic(t);
            assert!(
                relative_eq!(y[0], exact, epsilon = 0.0, max_relative = 2e-7),
                "{name} at t = {t}"
            );
        }
        assert_abs_diff_eq!(
            report.times[10],
            report.cycles as f64 * period,
            epsilon = 1e-12
        );
    }
}

#[test]
fn fixed_cycles_and_invalid_requests() {
    let sys = Forced {
        lambda: 1.0,
        omega: 2.0 * PI,
    };
    let method = Method::from_name("bdf").unwrap();
    let options = Options::with_tolerances(1e-6, 1e-8);
    let mut stepper = method.build(&sys, 0.0, &[2.0], &options).unwrap();
    let report = run_cycles(
        &mut stepper,
        &sys,
        1.0,
        &[0.0, 0.5, 1.0],
        CycleStop::Fixed(3),
        rms_relative_difference,
    )
    .unwrap();
    assert_eq!(report.cycles, 3);
    assert_eq!(report.history.len(), 2);
    assert!(!report.converged);
    assert_eq!(report.times, vec![2.0, 2.5, 3.0]);
    for bad in [
        run_cycles(
            &mut stepper,
            &sys,
            -1.0,
            &[0.0],
            CycleStop::Fixed(1),
            rms_relative_difference,
        ),
        run_cycles(
            &mut stepper,
            &sys,
            1.0,
            &[0.5, 0.2],
            CycleStop::Fixed(1),
            rms_relative_difference,
        ),
        run_cycles(
            &mut stepper,
            &sys,
            1.0,
            &[1.5],
            CycleStop::Fixed(1),
            rms_relative_difference,
        ),
        run_cycles(
            &mut stepper,
            &sys,
            1.0,
            &[0.5],
            CycleStop::Fixed(0),
            rms_relative_difference,
        ),
        run_cycles(
            &mut stepper,
            &sys,
            1.0,
            &[],
            CycleStop::Fixed(1),
            rms_relative_difference,
        ),
    ] {
        assert!(matches!(
            bad,
            Err(mol_time::SolverError::InvalidOption { .. })
        ));
    }
}
