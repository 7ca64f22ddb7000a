//! A banded method-of-lines system without an analytic Jacobian: the coloured
//! finite-difference Jacobian and the band storage drive the same integrator.

use super::run_to;
use crate::bdf::{Bdf, BdfOptions};
use crate::{Options, Stepper};
use mol_core::{JacobianStructure, OdeSystem, StateRefused};
use mol_problems::scaled_error;
use std::f64::consts::PI;

/// `u_t = u_xx` on (0, 1), `u = 0` at both ends, second differences on `n` interior points.
struct Heat {
    n: usize,
}

impl Heat {
    fn dx(&self) -> f64 {
        1.0 / (self.n as f64 + 1.0)
    }
    /// The semi-discrete solution from `u_i(0) = sin(π x_i)`: that vector is an eigenvector of
    /// the second-difference matrix with eigenvalue `−(4/Δx²) sin²(π Δx/2)`.
    fn exact(&self, t: f64) -> Vec<f64> {
        let dx = self.dx();
        let lambda = -4.0 / (dx * dx) * (PI * dx / 2.0).sin().powi(2);
        (1..=self.n)
            .map(|i| (PI * i as f64 * dx).sin() * (lambda * t).exp())
            .collect()
    }
}

impl OdeSystem for Heat {
    fn dim(&self) -> usize {
        self.n
    }
    fn rhs(&self, _t: f64, u: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        let inv = 1.0 / (self.dx() * self.dx());
        for i in 0..self.n {
            let left = if i > 0 { u[i - 1] } else { 0.0 };
            let right = if i + 1 < self.n { u[i + 1] } else { 0.0 };
            f[i] = (left - 2.0 * u[i] + right) * inv;
        }
        Ok(())
    }
    fn jacobian_structure(&self) -> JacobianStructure {
        JacobianStructure::Banded { lower: 1, upper: 1 }
    }
}

#[test]
fn banded_heat_equation_with_coloured_jacobian() {
    let sys = Heat { n: 60 };
    let (rtol, atol) = (1e-6, 1e-9);
    let options = Options::with_tolerances(rtol, atol);
    let mut s = Bdf::new(&sys, 0.0, &sys.exact(0.0), &options, BdfOptions::default()).unwrap();
    run_to(&mut s, &sys, 0.1).unwrap();
    let err = scaled_error(s.y(), &sys.exact(0.1), rtol, atol);
    let stats = s.stats();
    println!("heat n = 60: scaled error {err:.3}; {stats}");
    assert!(err < 10.0, "{err}");
    // Three colours for a tridiagonal band, plus f(t_n, y_n) except at the start, where
    // f(t0, y0) is at hand: 60 columns in 3 evaluations instead of 60.
    assert_eq!(stats.jacobian_rhs_evals, 4 * stats.jacobian_evals - 1);
    // A linear problem: the Jacobian never goes stale, so it is evaluated on the first step
    // and then only every `jacobian.max_age` = 50 steps.
    assert!(
        stats.jacobian_evals <= 1 + stats.accepted_steps / 50,
        "{stats}"
    );
}
