//! The [`OdeSystem`] trait: what an integrator needs to know about `M y' = f(t, y)`.

use crate::{JacobianStructure, MassMatrix, Matrix, StateRefused};

static IDENTITY: MassMatrix = MassMatrix::Identity;

/// A system `M y' = f(t, y)` with constant mass matrix `M`.
///
/// Only [`dim`](OdeSystem::dim) and [`rhs`](OdeSystem::rhs) are required. A system with a
/// sparse or banded Jacobian should declare it in
/// [`jacobian_structure`](OdeSystem::jacobian_structure) even without an analytic Jacobian:
/// the finite-difference Jacobian is then coloured (a band of width `w` costs `w` evaluations of
/// `f`, not `n`) and factorised in band or sparse storage.
///
/// ```
/// use mol_core::{OdeSystem, StateRefused};
///
/// /// y' = −y, refusing negative states.
/// struct Decay;
/// impl OdeSystem for Decay {
///     fn dim(&self) -> usize { 1 }
///     fn rhs(&self, _t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
///         if y[0] < 0.0 {
///             return Err(StateRefused { index: 0, value: y[0], reason: "y must be ≥ 0" });
///         }
///         f[0] = -y[0];
///         Ok(())
///     }
/// }
/// let mut f = [0.0];
/// Decay.rhs(0.0, &[2.0], &mut f).unwrap();
/// assert_eq!(f[0], -2.0);
/// assert!(Decay.rhs(0.0, &[-1.0], &mut f).is_err());
/// ```
pub trait OdeSystem {
    /// Dimension `n` of the state.
    fn dim(&self) -> usize;

    /// Evaluates `f(t, y)` into `f`, or refuses the state. A refusal makes the integrator reject
    /// the step and retry with a smaller one.
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused>;

    /// The constant mass matrix (identity unless overridden).
    fn mass(&self) -> &MassMatrix {
        &IDENTITY
    }

    /// Structure of `∂f/∂y` (dense unless overridden). Called once when an integrator is set up.
    fn jacobian_structure(&self) -> JacobianStructure {
        JacobianStructure::Dense
    }

    /// Writes the analytic Jacobian `∂f/∂y` at `(t, y)` into `jac`, which has the storage of
    /// [`jacobian_structure`](OdeSystem::jacobian_structure) and is zero on entry. Returns `None`
    /// (the default) when there is no analytic Jacobian; the integrator then builds a coloured
    /// finite-difference one.
    fn jacobian(&self, _t: f64, _y: &[f64], _jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        None
    }
}

impl<S: OdeSystem + ?Sized> OdeSystem for &S {
    fn dim(&self) -> usize {
        (**self).dim()
    }
    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        (**self).rhs(t, y, f)
    }
    fn mass(&self) -> &MassMatrix {
        (**self).mass()
    }
    fn jacobian_structure(&self) -> JacobianStructure {
        (**self).jacobian_structure()
    }
    fn jacobian(&self, t: f64, y: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        (**self).jacobian(t, y, jac)
    }
}
