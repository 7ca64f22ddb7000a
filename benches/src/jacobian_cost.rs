//! The cost of a finite-difference Jacobian of a tridiagonal system, BDF against Radau IIA.
//!
//! A band of total width 3 is differenced in 3 coloured evaluations of `f` (Curtis, Powell &
//! Reid 1974), all around `f0 = f(t_n, y_n)`. Radau IIA evaluates `f(t_{n+1}, y_{n+1})` after
//! every accepted step anyway (its error estimate needs it; counted in `rhs_evals`), so each of
//! its Jacobians costs exactly 3. BDF never evaluates `f` at an accepted state (its corrector
//! stops at the last Newton update), so every Jacobian after the first (where `f(t0, y0)` is at
//! hand from the start) needs one more evaluation of `f(t_n, y_n)`, charged to the Jacobian: `4J
//! − 1` evaluations for `J` Jacobians, e.g. 11/3 = 3.67 per Jacobian for `J = 3`. The tests count
//! the calls of `f` inside the system, so they show this is real work, not a counting artefact.

use mol_core::{JacobianStructure, OdeSystem, StateRefused};
use mol_time::{Method, Options, OutputSpec, Stats};
use std::cell::Cell;

/// `u' = (u_{i−1} − 2u_i + u_{i+1})/Δx² − u_i³` on `(0, 1)` with `u = 0` at both ends: a stiff
/// nonlinear reaction-diffusion chain with a tridiagonal Jacobian and no analytic one, so every
/// Jacobian is a coloured finite difference. Counts its own `f` calls.
struct Chain {
    n: usize,
    calls: Cell<usize>,
}

impl OdeSystem for Chain {
    fn dim(&self) -> usize {
        self.n
    }
    fn rhs(&self, _t: f64, u: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        self.calls.set(self.calls.get() + 1);
        let dx = 1.0 / (self.n as f64 + 1.0);
        let inv = 1.0 / (dx * dx);
        for i in 0..self.n {
            let left = if i > 0 { u[i - 1] } else { 0.0 };
            let right = if i + 1 < self.n { u[i + 1] } else { 0.0 };
            f[i] = (left - 2.0 * u[i] + right) * inv - u[i].powi(3);
        }
        Ok(())
    }
    fn jacobian_structure(&self) -> JacobianStructure {
        JacobianStructure::Banded { lower: 1, upper: 1 }
    }
}

/// Integrates the chain (n = 50, `u0 = 2 sin(πx)`) to `t = 0.5` and returns the statistics and
/// the number of `f` calls the system saw.
fn run(name: &str) -> (Stats, usize) {
    let sys = Chain {
        n: 50,
        calls: Cell::new(0),
    };
    let dx = 1.0 / 51.0;
    let u0: Vec<f64> = (1..=50)
        .map(|i| 2.0 * (std::f64::consts::PI * i as f64 * dx).sin())
        .collect();
    let options = Options::with_tolerances(1e-6, 1e-9);
    let method = Method::from_name(name).unwrap();
    let mut stepper = method.build(&sys, 0.0, &u0, &options).unwrap();
    let sol = mol_time::solve(&mut stepper, &sys, 0.5, &OutputSpec::at(vec![0.5])).unwrap();
    (sol.stats, sys.calls.get())
}

#[test]
fn radau_jacobian_costs_three_evaluations() {
    let (stats, calls) = run("radau5");
    println!("radau5: {stats}; f calls {calls}");
    assert!(stats.jacobian_evals >= 2, "{stats}");
    assert_eq!(stats.jacobian_rhs_evals, 3 * stats.jacobian_evals);
    // The counters account for every call of f, no more and no less.
    assert_eq!(stats.total_rhs_evals(), calls);
}

#[test]
fn bdf_jacobian_costs_three_evaluations_plus_f_at_the_current_state() {
    let (stats, calls) = run("bdf");
    println!("bdf: {stats}; f calls {calls}");
    assert!(stats.jacobian_evals >= 2, "{stats}");
    // 3 colours per Jacobian, plus f(t_n, y_n) for all but the first.
    assert_eq!(stats.jacobian_rhs_evals, 4 * stats.jacobian_evals - 1);
    // The extra evaluation is a real call of f, not a double count.
    assert_eq!(stats.total_rhs_evals(), calls);
}
