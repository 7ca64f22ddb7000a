//! One run of a configuration on a case: [`CYCLES`] cycles from rest, φ(a, t) at the
//! [`SAMPLES`] phases of the last cycle, and the integrator's counters.
//!
//! With the analytic Jacobian the run is the model's own `poroelastic::simulation::run` with
//! piston outputs only (`Outputs::profiles = false`, no probes): exactly what `poro run` does.
//! The finite-difference dense variant (the paper's set-up: ode15s with a dense
//! finite-difference Jacobian) drives the same model through `mol_time::cycles::run_cycles`
//! with the system wrapped in [`FdDense`], which withholds the analytic Jacobian and declares the
//! structure dense, so the integrator differences all `n + 1` columns.

use super::cases::{Case, CYCLES, SAMPLES};
use super::configurations::{Configuration, JacobianKind};
use mol_core::metrics::{max_relative, rms_relative, MetricsError};
use mol_core::{JacobianStructure, MassMatrix, Matrix, OdeSystem, StateRefused};
use mol_time::cycles::{run_cycles, CycleStop};
use mol_time::{Options, Stats, Stepper};
use poroelastic::simulation::model::Model;
use poroelastic::simulation::{run, Drainage, Formulation, Outputs, RunSettings};
use poroelastic::PoroError;

/// What a run gives.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// φ(a, t) at the samples of the last cycle.
    pub piston_phi: Vec<f64>,
    /// Integrator counters.
    pub stats: Stats,
}

/// A failed run.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The model refused the settings or the integration failed.
    #[error(transparent)]
    Model(#[from] PoroError),
    /// The integrator failed in the finite-difference path.
    #[error(transparent)]
    Solver(#[from] mol_time::SolverError),
    /// The run's φ(a, t) cannot be compared with the reference (e.g. a different number of
    /// samples).
    #[error("comparison with the reference: {0}")]
    Comparison(#[from] MetricsError),
}

/// A system with its Jacobian withheld and a dense structure declared.
pub struct FdDense<'a, S>(pub &'a S);

impl<S: OdeSystem> OdeSystem for FdDense<'_, S> {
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
        JacobianStructure::Dense
    }
    fn jacobian(&self, _t: f64, _y: &[f64], _jac: &mut Matrix) -> Option<Result<(), StateRefused>> {
        None
    }
}

/// The model's settings for `config` on `case` (piston outputs only).
pub fn settings(case: &Case, config: &Configuration) -> Result<RunSettings, PoroError> {
    Ok(RunSettings {
        parameters: case.parameters()?,
        formulation: Formulation::Eulerian,
        drainage: Drainage::Piston,
        grid: config.discretisation.grid(config.n),
        method: config.method.clone(),
        options: Options::with_tolerances(config.rtol, config.atol),
        stop: CycleStop::Fixed(CYCLES),
        samples: SAMPLES,
        outputs: Outputs {
            profiles: false,
            profile_points: 2,
            probes: Vec::new(),
        },
        periodic: Default::default(),
        max_seconds: None,
    })
}

/// Runs `config` on `case` once.
pub fn run_once(case: &Case, config: &Configuration) -> Result<Outcome, RunError> {
    run_with(case, config, Formulation::Eulerian)
}

/// Runs `config` on `case` once in `formulation` (the reference's cross-check uses the
/// Lagrangian form).
pub fn run_with(
    case: &Case,
    config: &Configuration,
    formulation: Formulation,
) -> Result<Outcome, RunError> {
    let mut settings = settings(case, config)?;
    settings.formulation = formulation;
    match config.jacobian {
        JacobianKind::Analytic => {
            let result = run(
                case.constitutive()?,
                settings.parameters.loading(),
                &settings,
            )?;
            Ok(Outcome {
                piston_phi: result.samples.iter().map(|s| s.piston.phi).collect(),
                stats: result.stats,
            })
        }
        JacobianKind::FiniteDifferenceDense => run_fd_dense(case, &settings),
    }
}

fn run_fd_dense(case: &Case, settings: &RunSettings) -> Result<Outcome, RunError> {
    let params = settings.parameters;
    let model = Model::new(
        case.constitutive()?,
        params.loading(),
        settings.formulation,
        &settings.grid,
    )?;
    let sys = FdDense(model.system());
    let options = model.options(&settings.options);
    let mut stepper = settings
        .method
        .build(&sys, 0.0, model.initial_state(), &options)?;
    let m = settings.samples;
    let phases: Vec<f64> = (0..m).map(|k| k as f64 / (m - 1) as f64).collect();
    let report = run_cycles(
        &mut stepper,
        &sys,
        params.period(),
        &phases,
        settings.stop,
        |_, _| 0.0,
    )?;
    let piston_phi = report
        .times
        .iter()
        .zip(&report.states)
        .map(|(&t, z)| model.with_profile(t, z, 0.0, |p| Ok(p.piston()?.phi)))
        .collect::<Result<Vec<f64>, PoroError>>()?;
    Ok(Outcome {
        piston_phi,
        stats: *stepper.stats(),
    })
}

/// RMS and maximum relative difference of `phi` from `reference` ([`mol_core::metrics`]).
pub fn relative_errors(phi: &[f64], reference: &[f64]) -> Result<(f64, f64), MetricsError> {
    Ok((rms_relative(phi, reference)?, max_relative(phi, reference)?))
}
