//! Helpers shared by the `simulation_*` tests: one run of the model with the paper's
//! constitutive pair (Hencky elasticity, Kozeny–Carman permeability) and comparisons of
//! sample series.

use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};
use poroelastic::simulation::{run, Drainage, Formulation, Grid, Outputs, RunResult, RunSettings};
use poroelastic::{Parameters, StandardConstitutive};

/// π.
pub const PI: f64 = std::f64::consts::PI;

/// Numerics of one run.
#[derive(Debug, Clone, Copy)]
pub struct Numerics {
    pub formulation: Formulation,
    pub grid: Grid,
    pub rtol: f64,
    pub atol: f64,
    pub stop: CycleStop,
    pub samples: usize,
    pub profiles: bool,
}

impl Numerics {
    /// Eulerian, Chebyshev degree `n`, BDF at (rtol, atol), `cycles` cycles, 101 samples.
    pub fn chebyshev(n: usize, rtol: f64, atol: f64, cycles: usize) -> Self {
        Self {
            formulation: Formulation::Eulerian,
            grid: Grid::Chebyshev(n),
            rtol,
            atol,
            stop: CycleStop::Fixed(cycles),
            samples: 101,
            profiles: false,
        }
    }

    /// The same numerics with another formulation.
    pub fn with_formulation(self, formulation: Formulation) -> Self {
        Self {
            formulation,
            ..self
        }
    }

    /// The same numerics on another grid.
    pub fn with_grid(self, grid: Grid) -> Self {
        Self { grid, ..self }
    }

    /// The same numerics, integrated until the cycle-to-cycle RMS difference is below
    /// `tolerance`.
    pub fn until_periodic(self, tolerance: f64) -> Self {
        Self {
            stop: CycleStop::Periodic {
                tolerance,
                max_cycles: 2000,
            },
            ..self
        }
    }
}

/// Runs (φ0, A, T) with Hencky / Kozeny–Carman.
pub fn run_case(phi0: f64, amplitude: f64, period: f64, numerics: Numerics) -> RunResult {
    let parameters = Parameters::new(phi0, amplitude, period).unwrap();
    let constitutive = StandardConstitutive::from_names("hencky", "kozeny-carman", phi0).unwrap();
    let settings = RunSettings {
        parameters,
        formulation: numerics.formulation,
        drainage: Drainage::Piston,
        grid: numerics.grid,
        method: Method::from_name("bdf").unwrap(),
        options: Options::with_tolerances(numerics.rtol, numerics.atol),
        stop: numerics.stop,
        samples: numerics.samples,
        outputs: Outputs {
            profiles: numerics.profiles,
            ..Outputs::default()
        },
        periodic: Default::default(),
        max_seconds: None,
    };
    run(constitutive, parameters.loading(), &settings).unwrap()
}

/// φ(a, t) at the samples of the last cycle.
pub fn piston_porosity(result: &RunResult) -> Vec<f64> {
    result.samples.iter().map(|s| s.piston.phi).collect()
}
