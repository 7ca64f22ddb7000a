//! The model assembled for the time layer, shared by the cycle runner ([`super::run`](mod@super::run)) and the
//! load-history runner ([`super::history`]): a formulation on a grid as a `MethodOfLines`
//! system (conserved state `h φ` for the Eulerian form), integrated in the deviation from its
//! exact total ([`super::shifted`]), and the measurements taken on a state.
//!
//! The layer starts in the uniform equilibrium of the loading at t = 0 (`crate::protocol::statics`):
//! under displacement control `J = 1 − a(0)` (Eulerian `φ = (φ0 − a(0))/(1 − a(0))`, linearised
//! `φ = φ0 − (1 − φ0) a(0)`), the relaxed state for a(0) = 0; under stress control
//! `σ'(J) = −S(0⁻)`. Under stress control the total `∫ J dX = 1 − a(t)` is not prescribed (the
//! piston position is an outcome), so the Lagrangian state is integrated unshifted, and the
//! Eulerian one is the creep system with the piston as a global unknown; either way the piston
//! position and velocity are measured from the state ([`super::system`]).
//!
//! The drainage ([`Drainage`]) changes only the boundary conditions (`super::formulation`):
//! the exact totals below hold for every drainage, since the fluid volume in the layer is the
//! layer's volume less the solid's, `∫ φ dx = (1 − a) − (1 − φ0)`.

use super::drainage::Drainage;
use super::fields::{PointFields, Profile};
use super::formulation::{Formulation, PoroLaw};
use super::grid::Grid;
use super::layers::Layered;
use super::shifted::{KnownTotal, ShiftedTotal};
pub use super::system::System;
use crate::constitutive::{Constitutive, Elasticity, Permeability};
use crate::loading::Loading;
use crate::PoroError;
use mol_space::{AnyDiscretisation, MethodOfLines, StateForm};
use mol_time::Options;

/// The exact `Σ w_k y_k` of a formulation: `φ0 − a` (Eulerian, conserved), `1 − a`
/// (Lagrangian), `φ0 − (1 − φ0) a` (linearised).
#[derive(Debug, Clone)]
pub struct ExactTotal<L> {
    formulation: Formulation,
    phi0: f64,
    loading: L,
}

impl<L: Loading> KnownTotal for ExactTotal<L> {
    fn total(&self, t: f64) -> (f64, f64) {
        if self.loading.preload().is_some() {
            // Stress control: no prescribed total; the state is integrated as is.
            return (0.0, 0.0);
        }
        let (a, a_dot) = (self.loading.position(t), self.loading.velocity(t));
        let phi0 = self.phi0;
        match self.formulation {
            Formulation::Eulerian => (phi0 - a, -a_dot),
            Formulation::Lagrangian => (1.0 - a, -a_dot),
            Formulation::Linearised => (phi0 - (1.0 - phi0) * a, -(1.0 - phi0) * a_dot),
        }
    }
}

/// Measurements at one time.
#[derive(Debug, Clone, PartialEq)]
pub struct Sample {
    /// Time.
    pub t: f64,
    /// Piston position a(t).
    pub a: f64,
    /// Fields at the piston (X = 0).
    pub piston: PointFields,
    /// Fields at X = 0.5.
    pub middle: PointFields,
    /// Fields at the wall (X = 1).
    pub wall: PointFields,
    /// ∫ φ dx − its exact value.
    pub mass_defect: f64,
    /// ∫ w²/k dx, w = q − v_s (the continuous dissipation rate, by the discretisation's
    /// quadrature of the reconstructed fields).
    pub dissipation_rate: f64,
    /// The scheme's own dissipation rate D_h, with dE_h/dt = −σ ȧ − D_h exactly for the
    /// semi-discrete system (`super::discrete_energy`; finite volumes); for Chebyshev
    /// collocation (and where the identity is not built) the continuous rate.
    pub discrete_dissipation_rate: f64,
    /// Fields at each requested probe X.
    pub probes: Vec<PointFields>,
}

/// Steps are capped at `time_scale / STEP_CAP_DIVISOR`: the forcing enters only through ȧ(t),
/// which vanishes at every cycle boundary (and at the start of a smooth ramp), so an integrator
/// whose first steps see f = 0 could otherwise step over the loading without noticing it. The
/// cap is far above the steps the error test chooses at the tolerances of interest.
const STEP_CAP_DIVISOR: f64 = 10.0;

/// What a displacement-controlled layered material drained at both ends needs: q = ȧ/2 holds
/// only for a stack symmetric under X → 1 − X (`super::layers`, `super::drainage`).
const BOTH_ENDS_NEED: &str = "a stack symmetric under X -> 1 - X to drain at both ends under \
    displacement control (an asymmetric stack splits its outflow between the two drained ends \
    unequally, an unknown of the run that is not solved for); use drainage piston or wall, or \
    stress control";

/// The system, its initial (relaxed) state and the integrator options for it.
pub struct Model<E, K, L> {
    sys: System<E, K, L>,
    z0: Vec<f64>,
}

impl<E: Elasticity, K: Permeability, L: Loading + Clone> Model<E, K, L> {
    /// The model of `formulation` on `grid` with the paper's drainage (through the piston),
    /// relaxed at t = 0.
    pub fn new(
        constitutive: Constitutive<E, K>,
        loading: L,
        formulation: Formulation,
        grid: &Grid,
    ) -> Result<Self, PoroError> {
        Self::drained(constitutive, loading, formulation, Drainage::Piston, grid)
    }

    /// The model of `formulation` with `drainage` on `grid`, relaxed at t = 0.
    pub fn drained(
        constitutive: Constitutive<E, K>,
        loading: L,
        formulation: Formulation,
        drainage: Drainage,
        grid: &Grid,
    ) -> Result<Self, PoroError> {
        let phi0 = constitutive.relaxed_porosity();
        if loading.preload().is_some() && formulation == Formulation::Linearised {
            return Err(PoroError::StressControlFormulation {
                formulation: formulation.name(),
            });
        }
        let total = ExactTotal {
            formulation,
            phi0,
            loading: loading.clone(),
        };
        let law = PoroLaw::new(formulation, drainage, constitutive, loading);
        if law.stress_controlled() && formulation == Formulation::Eulerian {
            let (sys, z0) = System::creep(law, grid)?;
            return Ok(Self { sys, z0 });
        }
        let form = match formulation {
            Formulation::Eulerian => StateForm::Conserved,
            _ => StateForm::Primitive,
        };
        let mol = MethodOfLines::new(law, grid.build()?).with_state_form(form);
        let start = initial_value(mol.law());
        let y0 = mol.initial_state(0.0, |_| start)?;
        let sys = ShiftedTotal::new(mol, total);
        let z0 = sys.shift(0.0, &y0);
        Ok(Self {
            sys: System::Prescribed(sys),
            z0,
        })
    }

    /// The model of the layered material `layers` (Lagrangian form, finite volumes with faces
    /// on the layers' ends: [`Grid::build_layered`]) with `drainage` on `grid`, starting in the
    /// static equilibrium of the loading at t = 0: `J_i(S)` in each layer, `S` the pre-load
    /// under stress control, else the load of the settlement a(0) (`super::layers`). Under
    /// displacement control the `both` drainage needs a stack symmetric under X → 1 − X
    /// ([`Layered::mirror_symmetric`]; else [`PoroError::LayeredSetting`] naming `drainage`).
    pub fn layered(
        layers: Layered<E, K>,
        loading: L,
        drainage: Drainage,
        grid: &Grid,
    ) -> Result<Self, PoroError>
    where
        E: Clone,
        K: Clone,
    {
        let formulation = Formulation::Lagrangian;
        if drainage == Drainage::Both && loading.preload().is_none() && !layers.mirror_symmetric() {
            return Err(PoroError::LayeredSetting {
                name: "drainage",
                value: drainage.name().into(),
                allowed: BOTH_ENDS_NEED,
            });
        }
        let disc = grid.build_layered(layers.boundaries(), layers.interfaces())?;
        let s0 = loading
            .preload()
            .unwrap_or_else(|| layers.load_of_settlement(loading.position(0.0)));
        let start: Vec<f64> = (0..layers.layers().len())
            .map(|i| layers.volume_ratio(i, s0))
            .collect();
        let total = ExactTotal {
            formulation,
            phi0: layers.mean_porosity(),
            loading: loading.clone(),
        };
        let constitutive = layers.layers()[0].constitutive.clone();
        let law =
            PoroLaw::new(formulation, drainage, constitutive, loading).with_layers(layers.clone());
        let mol = MethodOfLines::new(law, disc);
        let y0 = mol.initial_state(0.0, |x| start[layers.index(x)])?;
        let sys = ShiftedTotal::new(mol, total);
        let z0 = sys.shift(0.0, &y0);
        Ok(Self {
            sys: System::Prescribed(sys),
            z0,
        })
    }

    /// The system to integrate.
    pub fn system(&self) -> &System<E, K, L> {
        &self.sys
    }

    /// The initial state of [`system`](Self::system).
    pub fn initial_state(&self) -> &[f64] {
        &self.z0
    }

    /// `base` with the step cap of the loading's time scale.
    pub fn options(&self, base: &Options) -> Options {
        let mut options = base.clone();
        let scale = self.sys.law().loading().time_scale();
        options.max_step = options.max_step.min(scale / STEP_CAP_DIVISOR);
        options
    }

    /// The porosity at the nodes of the integrated state `z` at time `t`.
    pub fn porosity_values(&self, t: f64, z: &[f64]) -> Vec<f64> {
        let law = self.sys.law();
        let y = self.sys.field(t, z);
        match law.formulation() {
            Formulation::Lagrangian => {
                let solid0 = 1.0 - law.phi0();
                y.iter().map(|j| 1.0 - solid0 / j).collect()
            }
            _ => y,
        }
    }

    /// The derived fields of the state `z` at time `t` (Δφ relative to `mean_porosity`), passed
    /// to `f`.
    pub fn with_profile<R>(
        &self,
        t: f64,
        z: &[f64],
        mean_porosity: f64,
        f: impl FnOnce(&Profile<'_, E, K, L, AnyDiscretisation>) -> Result<R, PoroError>,
    ) -> Result<R, PoroError> {
        let (law, disc) = (self.sys.law(), self.sys.discretisation());
        let u = self.sys.field(t, z);
        let piston = self.sys.piston(t, z).map_err(|refusal| {
            PoroError::Integration(mol_time::SolverError::TrajectoryRefused { t, refusal })
        })?;
        let profile = match piston {
            None => Profile::new(law, disc, &u, t, mean_porosity)?,
            Some(piston) => Profile::with_piston(law, disc, &u, mean_porosity, piston)?,
        };
        f(&profile)
    }

    /// The measurements of the state `z` at time `t`.
    pub fn sample(
        &self,
        t: f64,
        z: &[f64],
        mean_porosity: f64,
        probes: &[f64],
    ) -> Result<Sample, PoroError> {
        self.with_profile(t, z, mean_porosity, |profile| {
            let dissipation_rate = profile.dissipation_rate()?;
            let discrete_dissipation_rate = self
                .sys
                .discrete_dissipation_rate(t, z, profile.piston_stress())?
                .unwrap_or(dissipation_rate);
            Ok(Sample {
                t,
                a: profile.piston_position(),
                piston: profile.piston()?,
                middle: profile.at_lagrangian(&[0.5])?[0],
                wall: profile.wall()?,
                mass_defect: profile.porosity_integral() - profile.porosity_integral_exact(),
                dissipation_rate,
                discrete_dissipation_rate,
                probes: if probes.is_empty() {
                    Vec::new()
                } else {
                    profile.at_lagrangian(probes)?
                },
            })
        })
    }
}

/// The uniform value of the unknown in equilibrium with the loading at t = 0 (module
/// documentation).
fn initial_value<E: Elasticity, K: Permeability, L: Loading>(law: &PoroLaw<E, K, L>) -> f64 {
    if let Some(j) = law.preload_volume_ratio() {
        return j;
    }
    let a0 = law.loading().position(0.0);
    let phi0 = law.phi0();
    match law.formulation() {
        Formulation::Lagrangian => 1.0 - a0,
        Formulation::Eulerian => (phi0 - a0) / (1.0 - a0),
        Formulation::Linearised => phi0 - (1.0 - phi0) * a0,
    }
}

/// Checks that every probe lies in [0, 1].
pub fn check_probes(probes: &[f64]) -> Result<(), PoroError> {
    match probes.iter().find(|x| !(0.0..=1.0).contains(*x)) {
        Some(&bad) => Err(PoroError::InvalidSetting {
            name: "probe X",
            value: bad,
            allowed: "[0, 1]",
        }),
        None => Ok(()),
    }
}
