//! [`WithoutJacobian`]: a problem with its analytic Jacobian hidden.

use crate::ReferenceProblem;
use mol_core::{JacobianStructure, MassMatrix, Matrix, OdeSystem, StateRefused};

/// Forwards everything to the wrapped problem except the analytic Jacobian, so that the
/// integrator builds a (coloured) finite-difference one.
#[derive(Debug, Clone, Copy, Default)]
pub struct WithoutJacobian<P>(pub P);

impl<P: OdeSystem> OdeSystem for WithoutJacobian<P> {
    fn dim(&self) -> usize {
        self.0.dim()
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        self.0.rhs(t, y, f)
    }
    fn mass(&self) -> &MassMatrix {
        self.0.mass()
    }
    fn jacobian_structure(&self) -> JacobianStructure {
        self.0.jacobian_structure()
    }
    fn jacobian(&self, _t: f64, _y: &[f64], _jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        None
    }
}

impl<P: ReferenceProblem> ReferenceProblem for WithoutJacobian<P> {
    fn t0(&self) -> f64 {
        self.0.t0()
    }
    fn t_end(&self) -> f64 {
        self.0.t_end()
    }
    fn initial_state(&self) -> Vec<f64> {
        self.0.initial_state()
    }
    fn reference(&self) -> Vec<f64> {
        self.0.reference()
    }
    fn exact(&self, t: f64) -> Option<Vec<f64>> {
        self.0.exact(t)
    }
}
