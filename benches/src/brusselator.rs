//! The Brusselator benchmark: the system of `mol_space::problems::Brusselator` on finite
//! volumes (N = 500) or Chebyshev collocation (N = 48), run to t = 10 with an integrator at a
//! tolerance, and its deviation from the converged reference values. Shared by the criterion
//! bench (`benches/brusselator.rs`), the work-precision listing
//! (`src/bin/brusselator_work_precision.rs`) and the export for the scipy peer.

use mol_space::problems::Brusselator;
use mol_space::{AnyDiscretisation, Chebyshev, Discretisation, FiniteVolume, MethodOfLines};
use mol_time::{Method, Options, OutputSpec, SolverError, Stats};

/// The semi-discrete Brusselator.
pub type System = MethodOfLines<Brusselator, AnyDiscretisation, 2>;

/// The end time.
pub const T_END: f64 = 10.0;

/// A discretisation of the benchmark.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Setting {
    /// 500 uniform finite volumes (1000 unknowns, block-tridiagonal Jacobian).
    FiniteVolume500,
    /// Chebyshev degree 48 (98 unknowns, dense Jacobian).
    Chebyshev48,
}

impl Setting {
    /// Both settings.
    pub const ALL: [Setting; 2] = [Setting::FiniteVolume500, Setting::Chebyshev48];

    /// `"fv500"` or `"cheb48"`.
    pub fn label(self) -> &'static str {
        match self {
            Setting::FiniteVolume500 => "fv500",
            Setting::Chebyshev48 => "cheb48",
        }
    }

    /// Number of cells or Chebyshev degree, as the work-precision schema counts it.
    pub fn resolution(self) -> usize {
        match self {
            Setting::FiniteVolume500 => 500,
            Setting::Chebyshev48 => 48,
        }
    }

    /// The discretisation.
    pub fn discretisation(self) -> AnyDiscretisation {
        match self {
            Setting::FiniteVolume500 => FiniteVolume::uniform(500)
                .unwrap_or_else(|_| unreachable!("500 cells are valid"))
                .into(),
            Setting::Chebyshev48 => Chebyshev::new(48)
                .unwrap_or_else(|_| unreachable!("degree 48 is valid"))
                .into(),
        }
    }
}

/// The system and its initial state.
pub fn system(setting: Setting) -> (System, Vec<f64>) {
    let sys = MethodOfLines::new(Brusselator::default(), setting.discretisation());
    let y0 = sys
        .initial_state(0.0, Brusselator::initial)
        .unwrap_or_else(|_| unreachable!("the Brusselator's initial state is valid"));
    (sys, y0)
}

/// One run's outcome.
#[derive(Debug, Clone, Copy)]
pub struct Outcome {
    /// `u(0.25), u(0.5), v(0.25), v(0.5)` at t = 10.
    pub values: [f64; 4],
    /// Max deviation of `values` from [`Brusselator::REFERENCE`].
    pub error: f64,
    /// Statistics.
    pub stats: Stats,
}

/// The values at x = 0.25 and 0.5 of the state `y` at t = 10.
pub fn probe(sys: &System, y: &[f64]) -> [f64; 4] {
    let disc = sys.discretisation();
    let at = |field: usize, x: f64| disc.interpolate(&sys.field_values(T_END, y, field), x);
    [at(0, 0.25), at(0, 0.5), at(1, 0.25), at(1, 0.5)]
}

/// Runs `setting` to t = 10 with `method` at rtol = atol = `tol`.
pub fn run(setting: Setting, method: &Method, tol: f64) -> Result<Outcome, SolverError> {
    let (sys, y0) = system(setting);
    let options = Options::with_tolerances(tol, tol);
    let mut stepper = method.build(&sys, 0.0, &y0, &options)?;
    let sol = mol_time::solve(&mut stepper, &sys, T_END, &OutputSpec::at(vec![T_END]))?;
    let values = probe(&sys, &sol.y[0]);
    let error = values
        .iter()
        .zip(Brusselator::REFERENCE)
        .map(|(v, r)| (v - r).abs())
        .fold(0.0, f64::max);
    Ok(Outcome {
        values,
        error,
        stats: sol.stats,
    })
}
