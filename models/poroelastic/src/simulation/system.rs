//! The semi-discrete model the integrators see: one of two method-of-lines systems behind one
//! `OdeSystem`.
//!
//! * [`System::Prescribed`]: a formulation as a conservation law (`super::formulation`),
//!   integrated in the deviation from its exact total (`super::shifted`); every formulation
//!   under displacement control, and the Lagrangian one under stress control (`J(0, t)`
//!   given, the total unshifted, `a = 1 − ∫ J dX` measured).
//! * [`System::Creep`]: the Eulerian formulation under stress control, whose piston position,
//!   velocity and total flux are global unknowns `z = (a, ȧ, q)` after the nodal porosities
//!   (`super::creep`), in conserved variables `h φ`.
//!
//! Under stress control the piston is measured from the state ([`System::piston`]). In the
//! Lagrangian form `a = 1 − Σ_k w_k J_k` (the discretisation's quadrature) and
//! `ȧ = −d/dt ∫ J dX = F(1, t) − F(0, t)`, the discrete diffusive fluxes `F = −D_L J_X` through
//! the two ends (one of them prescribed, zero, at a sealed end); the total flux is
//! `q = F(1, t)` (`v_s(1) = q − F(1) = 0`; zero for the paper's drainage). In the Eulerian
//! form they are the globals themselves.

use super::creep::Creep;
use super::discrete_energy::{discrete_dissipation_rate, CellBalance};
use super::fields::Piston;
use super::formulation::PoroLaw;
use super::grid::Grid;
use super::model::ExactTotal;
use super::shifted::ShiftedTotal;
use crate::constitutive::{Elasticity, Permeability};
use crate::loading::Loading;
use crate::PoroError;
use mol_core::{JacobianStructure, MassMatrix, Matrix, OdeSystem, StateRefused};
use mol_space::{AnyDiscretisation, MethodOfLines, Side, StateForm};

/// A formulation as a conservation law, integrated in the deviation from its exact total.
pub type PrescribedSystem<E, K, L> =
    ShiftedTotal<MethodOfLines<PoroLaw<E, K, L>, AnyDiscretisation>, ExactTotal<L>>;

/// The semi-discrete model; see the module documentation.
pub enum System<E, K, L> {
    /// A conservation law integrated in the deviation from its exact total.
    Prescribed(PrescribedSystem<E, K, L>),
    /// The Eulerian layer under stress control, the piston a global unknown.
    Creep(MethodOfLines<Creep<E, K, L>, AnyDiscretisation>),
}

impl<E: Elasticity, K: Permeability, L: Loading> System<E, K, L> {
    /// The creep system of the Eulerian, stress-controlled `law` on `grid` and its initial
    /// state: uniform in equilibrium with the pre-load, at rest.
    pub fn creep(law: PoroLaw<E, K, L>, grid: &Grid) -> Result<(Self, Vec<f64>), PoroError> {
        let creep = Creep::new(law);
        let (phi, a) = creep.initial();
        let mol = MethodOfLines::new(creep, grid.build()?).with_state_form(StateForm::Conserved);
        let y0 = mol.initial_state_with(0.0, |_| phi, &[a, 0.0, 0.0])?;
        Ok((System::Creep(mol), y0))
    }

    /// The law: formulation, drainage, constitutive pair and loading.
    pub fn law(&self) -> &PoroLaw<E, K, L> {
        match self {
            System::Prescribed(s) => s.inner().law(),
            System::Creep(s) => s.law().law(),
        }
    }

    /// The discretisation.
    pub fn discretisation(&self) -> &AnyDiscretisation {
        match self {
            System::Prescribed(s) => s.inner().discretisation(),
            System::Creep(s) => s.discretisation(),
        }
    }

    /// The nodal values of the unknown (φ, or J in the Lagrangian form) in the integrated
    /// state `z` at time `t`.
    pub fn field(&self, t: f64, z: &[f64]) -> Vec<f64> {
        match self {
            System::Prescribed(s) => s.inner().field(t, &s.unshift(t, z)),
            System::Creep(s) => s.field(t, z),
        }
    }

    /// The scheme's dissipation rate `D_h` of the state `z` at `t`
    /// ([`super::discrete_energy`]), the piston working against `total_stress`: on finite
    /// volumes with flux ends, from the cell balances of the unshifted system; `None`
    /// otherwise (Chebyshev collocation, stress control, layers).
    pub fn discrete_dissipation_rate(
        &self,
        t: f64,
        z: &[f64],
        total_stress: f64,
    ) -> Result<Option<f64>, PoroError> {
        let (System::Prescribed(s), AnyDiscretisation::FiniteVolume(fv)) =
            (self, self.discretisation())
        else {
            return Ok(None);
        };
        let (mol, y) = (s.inner(), s.unshift(t, z));
        let mut rates = vec![0.0; y.len()];
        mol.rhs(t, &y, &mut rates).map_err(|refusal| {
            PoroError::Integration(mol_time::SolverError::TrajectoryRefused { t, refusal })
        })?;
        let values = mol.field(t, &y);
        let cells = CellBalance {
            faces: fv.grid().faces(),
            values: &values,
            rates: &rates,
        };
        discrete_dissipation_rate(self.law(), t, &cells, total_stress)
    }

    /// The piston and the total flux measured from the state `z` at `t` under stress control
    /// (module documentation); `None` under displacement control, where the loading gives them.
    pub fn piston(&self, t: f64, z: &[f64]) -> Result<Option<Piston>, StateRefused> {
        let law = self.law();
        if law.drained_volume_ratio(t).is_none() {
            return Ok(None);
        }
        let drainage = law.drainage();
        match self {
            System::Prescribed(s) => {
                let (mol, y) = (s.inner(), s.unshift(t, z));
                // Each drained end's own J_S (its layer's law in a layered material).
                let drained = |side| law.drained_volume_ratio_at(side, t);
                let probes = mol.probes(t, &y)?;
                let (left, right) = (probes.flux(Side::Left, 0), probes.flux(Side::Right, 0));
                Ok(Some(Piston {
                    a: 1.0 - mol.total(t, &y),
                    a_dot: right - left,
                    q: right,
                    left: drained(Side::Left).filter(|_| drainage.piston_drained()),
                    right: drained(Side::Right).filter(|_| drainage.base_drained()),
                }))
            }
            System::Creep(s) => {
                let g = s.globals(z);
                let phi = s.law().drained_porosity(t);
                Ok(Some(Piston {
                    a: g[0],
                    a_dot: g[1],
                    q: g[2],
                    left: drainage.piston_drained().then_some(phi),
                    right: drainage.base_drained().then_some(phi),
                }))
            }
        }
    }
}

impl<E: Elasticity, K: Permeability, L: Loading> OdeSystem for System<E, K, L> {
    fn dim(&self) -> usize {
        match self {
            System::Prescribed(s) => s.dim(),
            System::Creep(s) => s.dim(),
        }
    }

    fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
        match self {
            System::Prescribed(s) => s.rhs(t, y, f),
            System::Creep(s) => s.rhs(t, y, f),
        }
    }

    fn mass(&self) -> &MassMatrix {
        match self {
            System::Prescribed(s) => s.mass(),
            System::Creep(s) => s.mass(),
        }
    }

    fn jacobian_structure(&self) -> JacobianStructure {
        match self {
            System::Prescribed(s) => s.jacobian_structure(),
            System::Creep(s) => s.jacobian_structure(),
        }
    }

    fn jacobian(&self, t: f64, y: &[f64], jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        match self {
            System::Prescribed(s) => s.jacobian(t, y, jac),
            System::Creep(s) => s.jacobian(t, y, jac),
        }
    }
}
