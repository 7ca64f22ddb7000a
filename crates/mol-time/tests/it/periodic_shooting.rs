//! `periodic::shoot` on linear problems with known periodic solutions, against the exact
//! solution and against the brute-force cycle runner.
//!
//! * `y' = −λ(y − 2) + sin ωt`: periodic part `2 + (λ sin ωt − ω cos ωt)/(λ² + ω²)`.
//! * A stiff heat equation `u' = D₂u + g(x) sin ωt` on `N` interior points (second differences,
//!   Dirichlet ends; eigenvalues from `−π²` to `−4(N+1)²`): periodic part `P sin ωt + Q cos ωt`
//!   with `D₂P + ωQ = −g`, `D₂Q − ωP = 0`, solved exactly below. With `λ₁T = π²·0.01`, the
//!   transient decays by only 10 % per cycle: ~200 cycles to 1e-8.
//! * The same with Neumann (zero-flux) ends and `Σ g = 0`: the total `Σ u` is conserved, so
//!   `I − DΦ_T` is singular; the invariant passed to `shoot` must stay at its starting value.

use approx::relative_eq;
use mol_core::metrics::{max_absolute, rms_absolute};
use mol_core::{JacobianStructure, OdeSystem, StateRefused};
use mol_time::cycles::{rms_relative_difference, run_cycles, CycleStop};
use mol_time::periodic::{shoot, ShootingSettings};
use mol_time::{Method, Options, Stepper, METHOD_NAMES};
use std::f64::consts::PI;

struct Forced {
    lambda: f64,
    omega: f64,
}

impl Forced {
    fn periodic(&self, t: f64) -> f64 {
        let (l, w) = (self.lambda, self.omega);
        2.0 + (l * (w * t).sin() - w * (w * t).cos()) / (l * l + w * w)
    }
}

impl OdeSystem for Forced {
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        f[0] = -self.lambda * (y[0] - 2.0) + (self.omega * t).sin();
        Ok(())
    }
}

fn phases(m: usize) -> Vec<f64> {
    (0..=m).map(|k| k as f64 / m as f64).collect()
}

/// Every integrator: the shooting solution at the sample phases equals the exact periodic
/// part. With rtol 1e-10 the integrators' global errors are ≲ 1e-9 relative; the stopping
/// criterion 1e-9 leaves a distance ≲ 1e-9/(1 − e^{−λT}) ≈ 1.3e-9 to the periodic state.
/// Asserted 2e-8 relative. The problem is linear, so after one Newton step the residual is the
/// error of the backward-Euler derivative (multiplier (1 + λT/K)^{−K} against e^{−λT}:
/// relative 0.6 % of 1 − μ for λT = 1.5, K = 64) times the initial distance: two or three
/// Newton steps.
#[test]
fn scalar_forced_decay_reaches_the_exact_periodic_solution() {
    let period = 0.5;
    let sys = Forced {
        lambda: 3.0,
        omega: 2.0 * PI / period,
    };
    let options = Options::with_tolerances(1e-10, 1e-12);
    for name in METHOD_NAMES {
        let method = Method::from_name(name).unwrap();
        let mut stepper = method.build(&sys, 0.0, &[0.0], &options).unwrap();
        let settings = ShootingSettings::with_tolerance(1e-9);
        let report = shoot(
            &mut stepper,
            &sys,
            &options,
            period,
            &phases(10),
            &settings,
            rms_relative_difference,
        )
        .unwrap();
        assert!(report.converged, "{name}: {report:?}");
        assert!(
            report.newton_iterations <= 3,
            "{name}: {}",
            report.newton_iterations
        );
        for (t, y) in report.times.iter().zip(&report.states) {
            let exact = sys.periodic(*t);
            assert!(
                relative_eq!(y[0], exact, epsilon = 0.0, max_relative = 2e-8),
                "{name}: t = {t}: {} vs {exact}",
                y[0]
            );
        }
    }
}

/// The 1D heat equation with a forcing profile, Dirichlet or Neumann ends.
struct Heat {
    n: usize,
    omega: f64,
    neumann: bool,
    g: Vec<f64>,
}

impl Heat {
    fn new(n: usize, period: f64, neumann: bool) -> Self {
        let g = (0..n)
            .map(|i| {
                let x = (i as f64 + 1.0) / (n as f64 + 1.0);
                if neumann {
                    // Zero mean over the points (Σ g = 0 by symmetry of cos about x = 1/2).
                    (PI * x).cos() * 50.0
                } else {
                    50.0 * x * (1.0 - x)
                }
            })
            .collect();
        Self {
            n,
            omega: 2.0 * PI / period,
            neumann,
            g,
        }
    }

    /// `(D₂ u)_i`.
    fn d2(&self, u: &[f64], i: usize) -> f64 {
        let h2 = ((self.n + 1) as f64).powi(2);
        let left = if i == 0 {
            if self.neumann {
                u[0]
            } else {
                0.0
            }
        } else {
            u[i - 1]
        };
        let right = if i + 1 == self.n {
            if self.neumann {
                u[i]
            } else {
                0.0
            }
        } else {
            u[i + 1]
        };
        h2 * (left - 2.0 * u[i] + right)
    }
}

impl OdeSystem for Heat {
    fn dim(&self) -> usize {
        self.n
    }
    fn rhs(&self, t: f64, u: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        let s = (self.omega * t).sin();
        for i in 0..self.n {
            f[i] = self.d2(u, i) + self.g[i] * s;
        }
        Ok(())
    }
    fn jacobian_structure(&self) -> JacobianStructure {
        JacobianStructure::Banded { lower: 1, upper: 1 }
    }
}

/// Solves the dense system `a x = b` by Gaussian elimination with partial pivoting.
fn solve_dense(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let f = a[r][c] / a[c][c];
            for k in c..n {
                a[r][k] -= f * a[c][k];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x
}

/// The exact periodic part `P sin ωt + Q cos ωt` of the Dirichlet heat problem.
fn heat_periodic(sys: &Heat) -> (Vec<f64>, Vec<f64>) {
    let n = sys.n;
    let column = |j: usize| {
        let mut e = vec![0.0; n];
        e[j] = 1.0;
        (0..n).map(|i| sys.d2(&e, i)).collect::<Vec<f64>>()
    };
    let d: Vec<Vec<f64>> = (0..n).map(column).collect(); // d[j][i] = (D₂)_{ij}
    let mut a = vec![vec![0.0; 2 * n]; 2 * n];
    let mut b = vec![0.0; 2 * n];
    for i in 0..n {
        for j in 0..n {
            a[i][j] = d[j][i];
            a[n + i][n + j] = d[j][i];
        }
        a[i][n + i] = sys.omega;
        a[n + i][i] = -sys.omega;
        b[i] = -sys.g[i];
    }
    let x = solve_dense(a, b);
    (x[..n].to_vec(), x[n..].to_vec())
}

/// Absolute cycle-to-cycle measure (the heat solution crosses zero): the RMS difference over
/// every component of every phase.
fn cycle_difference(current: &[Vec<f64>], previous: &[Vec<f64>]) -> f64 {
    rms_absolute(&current.concat(), &previous.concat()).unwrap()
}

/// Stiff system (λ_max·h ≫ 1 for the variational steps), BDF: shooting gives the exact
/// periodic solution, and the cycle runner reaches the same state with ≥ 10 times the cycles.
/// The solution has amplitude ~0.3; rtol 1e-9 with atol 1e-11 gives global errors ≲ 1e-8; the
/// criterion 1e-10 (absolute RMS) leaves ≲ 1e-10/(1 − e^{−π²T}) ≈ 1e-9. Asserted 1e-7
/// absolute (max over points and phases), both for shooting and for the cycles.
#[test]
fn stiff_heat_equation_matches_its_exact_periodic_solution() {
    let period = 0.01;
    let sys = Heat::new(40, period, false);
    let (p, q) = heat_periodic(&sys);
    let options = Options::with_tolerances(1e-9, 1e-11);
    let method = Method::from_name("bdf").unwrap();
    let ph = phases(8);
    let tol = 1e-10;

    let mut stepper = method.build(&sys, 0.0, &vec![0.0; 40], &options).unwrap();
    let report = shoot(
        &mut stepper,
        &sys,
        &options,
        period,
        &ph,
        &ShootingSettings::with_tolerance(tol),
        cycle_difference,
    )
    .unwrap();
    assert!(report.converged);
    let exact = |t: f64| -> Vec<f64> {
        let (s, c) = (sys.omega * t).sin_cos();
        p.iter().zip(&q).map(|(pi, qi)| pi * s + qi * c).collect()
    };
    for (t, y) in report.times.iter().zip(&report.states) {
        let err = max_absolute(y, &exact(*t)).unwrap();
        assert!(err < 1e-7, "shooting, t = {t}: error {err:e}");
    }

    let mut brute = method.build(&sys, 0.0, &vec![0.0; 40], &options).unwrap();
    let cycles = run_cycles(
        &mut brute,
        &sys,
        period,
        &ph,
        CycleStop::Periodic {
            tolerance: tol,
            max_cycles: 2000,
        },
        cycle_difference,
    )
    .unwrap();
    assert!(cycles.converged);
    for (y, z) in cycles.states.iter().zip(&report.states) {
        assert!(max_absolute(y, z).unwrap() < 1e-7);
    }
    eprintln!(
        "shooting: {} Newton, {} Krylov, {} cycles; transient: {} cycles",
        report.newton_iterations,
        report.krylov_iterations,
        report.period_integrations,
        cycles.cycles
    );
    assert!(10 * report.period_integrations <= cycles.cycles);
}

/// Neumann ends: `Σ u` is conserved, `I − DΦ_T` singular. Started from a state with total 3,
/// the shooting solution keeps the total to round-off (1e-12 relative) and equals the
/// cycle runner's periodic state (which keeps it too) to 1e-7 as above.
#[test]
fn conserved_total_stays_fixed_through_the_newton_steps() {
    let period = 0.01;
    let n = 40;
    let sys = Heat::new(n, period, true);
    let total: Vec<f64> = vec![1.0; n];
    let options = Options::with_tolerances(1e-9, 1e-11);
    let method = Method::from_name("bdf").unwrap();
    let ph = phases(8);
    let y0: Vec<f64> = (0..n)
        .map(|i| 3.0 / n as f64 + 0.01 * i as f64 - 0.195)
        .collect();
    let start_total: f64 = y0.iter().sum();
    let settings = ShootingSettings {
        invariants: vec![total.clone()],
        ..ShootingSettings::with_tolerance(1e-10)
    };
    let mut stepper = method.build(&sys, 0.0, &y0, &options).unwrap();
    let report = shoot(
        &mut stepper,
        &sys,
        &options,
        period,
        &ph,
        &settings,
        cycle_difference,
    )
    .unwrap();
    assert!(
        report.converged,
        "{:?} {} {}",
        report.history, report.newton_iterations, report.krylov_iterations
    );
    for y in &report.states {
        let s: f64 = y.iter().sum();
        assert!(
            relative_eq!(s, start_total, epsilon = 0.0, max_relative = 1e-12),
            "{s} vs {start_total}"
        );
    }
    let mut brute = method.build(&sys, 0.0, &y0, &options).unwrap();
    let cycles = run_cycles(
        &mut brute,
        &sys,
        period,
        &ph,
        CycleStop::Periodic {
            tolerance: 1e-10,
            max_cycles: 3000,
        },
        cycle_difference,
    )
    .unwrap();
    assert!(cycles.converged);
    for (y, z) in cycles.states.iter().zip(&report.states) {
        let d = max_absolute(y, z).unwrap();
        assert!(d < 1e-7, "{d:e}");
    }
    assert!(stepper.t() > 0.0);
}

#[test]
fn invalid_settings_are_named() {
    let sys = Forced {
        lambda: 1.0,
        omega: 1.0,
    };
    let options = Options::default();
    let method = Method::from_name("bdf").unwrap();
    let mut stepper = method.build(&sys, 0.0, &[0.0], &options).unwrap();
    let bad = ShootingSettings {
        invariants: vec![vec![1.0, 2.0]],
        ..ShootingSettings::with_tolerance(1e-8)
    };
    let err = shoot(
        &mut stepper,
        &sys,
        &options,
        1.0,
        &[0.0, 1.0],
        &bad,
        rms_relative_difference,
    )
    .unwrap_err();
    assert!(err.to_string().contains("invariant (length)"), "{err}");
    let bad = ShootingSettings::with_tolerance(0.0);
    let err = shoot(
        &mut stepper,
        &sys,
        &options,
        1.0,
        &[0.0, 1.0],
        &bad,
        rms_relative_difference,
    )
    .unwrap_err();
    assert!(err.to_string().contains("tolerance"), "{err}");
}
