//! Everything that defines a run besides the constitutive laws and the loading: the
//! parameters, formulation, grid, integrator and its tolerances, when to stop, what to sample
//! and compute, how the periodic regime is reached, and the wall-clock budget.

use super::drainage::Drainage;
use super::formulation::Formulation;
use super::grid::Grid;
use super::periodic::PeriodicMethod;
use crate::defaults;
use crate::Parameters;
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};

/// Which outputs of the last cycle to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    /// Profiles at t_frac = 0, 0.1, …, 1 on `profile_points` evenly spaced X.
    pub profiles: bool,
    /// Number of X points of each profile.
    pub profile_points: usize,
    /// Lagrangian coordinates X ∈ [0, 1] at which every sample also records all fields
    /// (time series at fixed material points).
    pub probes: Vec<f64>,
}

impl Default for Outputs {
    fn default() -> Self {
        Self {
            profiles: true,
            profile_points: 101,
            probes: Vec::new(),
        }
    }
}

/// Everything that defines a run besides the constitutive laws.
#[derive(Debug, Clone)]
pub struct RunSettings {
    /// φ0, A, T.
    pub parameters: Parameters,
    /// The formulation.
    pub formulation: Formulation,
    /// Which ends drain.
    pub drainage: Drainage,
    /// The grid.
    pub grid: Grid,
    /// The integrator.
    pub method: Method,
    /// Integrator tolerances.
    pub options: Options,
    /// Fixed number of cycles or until periodic.
    pub stop: CycleStop,
    /// Samples of the last cycle (≥ 3; first and last at its ends).
    pub samples: usize,
    /// What else to compute.
    pub outputs: Outputs,
    /// How the periodic regime is reached.
    pub periodic: PeriodicMethod,
    /// Wall-clock budget of the run in seconds (`None`: none), checked before every step
    /// attempt of the integrator (`mol_time::Options::wall_clock`), between output phases of
    /// the cycle-by-cycle integration and before every GMRES product of the shooting method;
    /// when it runs out the run fails with `SolverError::WallClock`.
    pub max_seconds: Option<f64>,
}

impl RunSettings {
    /// The measured defaults ([`crate::defaults`]) for `parameters`: the Eulerian formulation
    /// with the paper's drainage (through the piston)
    /// on Chebyshev collocation of degree `max(48, ⌈3.5/√T⌉)`, BDF at rtol 1e-8, atol 1e-10,
    /// integrated from rest until the cycle-to-cycle difference is below `min(rtol, 3e-6·T)`,
    /// 101 samples of the last cycle, profiles on, no probes.
    pub fn recommended(parameters: Parameters) -> Self {
        let period = parameters.period();
        Self {
            parameters,
            formulation: Formulation::Eulerian,
            drainage: Drainage::Piston,
            grid: Grid::Chebyshev(defaults::default_chebyshev_degree(period)),
            method: Method::Bdf(Default::default()),
            options: Options::with_tolerances(defaults::DEFAULT_RTOL, defaults::DEFAULT_ATOL),
            stop: CycleStop::Periodic {
                tolerance: defaults::default_periodic_tolerance(defaults::DEFAULT_RTOL, period),
                max_cycles: defaults::DEFAULT_MAX_CYCLES,
            },
            samples: defaults::DEFAULT_SAMPLES,
            outputs: Outputs::default(),
            periodic: PeriodicMethod::Transient,
            max_seconds: None,
        }
    }
}
