//! Robertson's chemical kinetics (Robertson 1966), as in the Test Set for IVP Solvers
//! (Mazzia & Magherini, problem ROBER):
//!
//! ```text
//!     y1' = −0.04 y1 + 1e4 y2 y3
//!     y2' =  0.04 y1 − 1e4 y2 y3 − 3e7 y2²
//!     y3' =  3e7 y2²
//! ```
//!
//! `y(0) = (1, 0, 0)`, integrated to `t = 1e11`. The DAE form replaces the third equation by
//! the conservation law `0 = y1 + y2 + y3 − 1` (mass matrix diag(1, 1, 0)).
//! Reference values at `t = 1e11` from the Test Set (computed with RADAU5 in quadruple precision).

use crate::ReferenceProblem;
use mol_core::{MassMatrix, Matrix, OdeSystem, StateRefused};

const REFERENCE: [f64; 3] = [
    0.208_334_014_970_125_5e-7,
    0.833_336_077_033_471_3e-13,
    0.999_999_979_166_505,
];

/// Robertson's problem as an ODE.
#[derive(Debug, Clone, Copy, Default)]
pub struct Robertson;

fn kinetics(y: &[f64], f: &mut [f64]) {
    f[0] = -0.04 * y[0] + 1e4 * y[1] * y[2];
    f[1] = 0.04 * y[0] - 1e4 * y[1] * y[2] - 3e7 * y[1] * y[1];
}

fn kinetics_jacobian(y: &[f64], jac: &mut Matrix) -> Result<(), StateRefused> {
    let entries = [
        (0, 0, -0.04),
        (0, 1, 1e4 * y[2]),
        (0, 2, 1e4 * y[1]),
        (1, 0, 0.04),
        (1, 1, -1e4 * y[2] - 6e7 * y[1]),
        (1, 2, -1e4 * y[1]),
    ];
    for (r, c, v) in entries {
        // The storage is dense (the default structure), so every entry is in range.
        let _ = jac.set(r, c, v);
    }
    Ok(())
}

impl OdeSystem for Robertson {
    fn dim(&self) -> usize {
        3
    }
    fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        kinetics(y, f);
        f[2] = 3e7 * y[1] * y[1];
        Ok(())
    }
    fn jacobian(&self, _t: f64, y: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        let result = kinetics_jacobian(y, jac);
        let _ = jac.set(2, 1, 6e7 * y[1]);
        Some(result)
    }
}

impl ReferenceProblem for Robertson {
    fn t_end(&self) -> f64 {
        1e11
    }
    fn initial_state(&self) -> Vec<f64> {
        vec![1.0, 0.0, 0.0]
    }
    fn reference(&self) -> Vec<f64> {
        REFERENCE.to_vec()
    }
}

/// Robertson's problem with the conservation law as an algebraic row (index-1 DAE).
#[derive(Debug, Clone)]
pub struct RobertsonDae {
    mass: MassMatrix,
}

impl Default for RobertsonDae {
    fn default() -> Self {
        Self {
            mass: MassMatrix::Diagonal(vec![1.0, 1.0, 0.0]),
        }
    }
}

impl OdeSystem for RobertsonDae {
    fn dim(&self) -> usize {
        3
    }
    fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        kinetics(y, f);
        f[2] = y[0] + y[1] + y[2] - 1.0;
        Ok(())
    }
    fn mass(&self) -> &MassMatrix {
        &self.mass
    }
    fn jacobian(&self, _t: f64, y: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        let result = kinetics_jacobian(y, jac);
        for c in 0..3 {
            let _ = jac.set(2, c, 1.0);
        }
        Some(result)
    }
}

impl ReferenceProblem for RobertsonDae {
    fn t_end(&self) -> f64 {
        1e11
    }
    fn initial_state(&self) -> Vec<f64> {
        vec![1.0, 0.0, 0.0]
    }
    fn reference(&self) -> Vec<f64> {
        REFERENCE.to_vec()
    }
}
