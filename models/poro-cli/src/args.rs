//! Command-line syntax of `poro` (clap). Option names are a contract with users' scripts:
//! add, never rename.

use crate::scenario::{PiNumber, ScenarioFile};
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// Periodic loading of a soft porous layer (large-deformation poroelasticity).
///
/// Without a subcommand, runs the paper's figure-2 case (φ0 = 0.75, A = 0.2, T = 0.3π, Hencky,
/// Kozeny–Carman) to the periodic regime and writes its outputs to ./poro-out/.
#[derive(Debug, Parser)]
#[command(name = "poro", version)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a scenario to the periodic regime (or a fixed number of cycles).
    Run(RunArgs),
    /// Write an analytical solution (lpe, et, vf, qs) in the columns of a run.
    Analytic(AnalyticArgs),
    /// Print the poroelastic time T_pe and the dimensionless A and T of SI inputs.
    Units(UnitsArgs),
    /// Recompute a figure of the paper (or Table 1), or all of them: PNG, SVG and CSV.
    Figure(crate::figure::FigureArgs),
    /// Run a parameter sweep (a grid of scenarios) in parallel: one CSV row per case.
    Sweep(crate::sweep::SweepArgs),
    /// Run the stability map over the parameter space.
    Stress(crate::stress::StressArgs),
}

/// Options shared by the commands that define a scenario.
#[derive(Debug, Clone, Default, Args)]
pub struct ScenarioArgs {
    /// Relaxed porosity φ0, in (0, 1).
    #[arg(long, allow_hyphen_values = true)]
    pub phi0: Option<f64>,
    /// Loading amplitude A, in (0, φ0).
    #[arg(long, allow_hyphen_values = true)]
    pub amplitude: Option<f64>,
    /// Loading period T > 0; accepts multiples of π such as `0.3pi`.
    #[arg(long, allow_hyphen_values = true)]
    pub period: Option<String>,
    /// Elasticity law: linear, hencky, neo-hookean, log-neo-hookean.
    #[arg(long)]
    pub elasticity: Option<String>,
    /// Permeability law: kozeny-carman, power-law, constant.
    #[arg(long)]
    pub permeability: Option<String>,
    /// Formulation: eulerian, lagrangian, linearised.
    #[arg(long)]
    pub formulation: Option<String>,
    /// Discretisation: chebyshev, finite-volume.
    #[arg(long)]
    pub discretisation: Option<String>,
    /// Resolution: Chebyshev degree, or number of finite-volume cells.
    #[arg(long)]
    pub n: Option<usize>,
    /// Integrator: bdf, radau5, sdirk.
    #[arg(long)]
    pub integrator: Option<String>,
    /// Relative tolerance of the time integration.
    #[arg(long, allow_hyphen_values = true)]
    pub rtol: Option<f64>,
    /// Absolute tolerance of the time integration.
    #[arg(long, allow_hyphen_values = true)]
    pub atol: Option<f64>,
    /// Number of cycles; 0 (default) integrates until the periodic regime.
    #[arg(long)]
    pub cycles: Option<usize>,
    /// Rows of cycle.csv, evenly over the last cycle (default 101).
    #[arg(long)]
    pub samples: Option<usize>,
    /// Lagrangian coordinates X for time series in probes.csv, comma-separated (e.g. 0.25,0.5).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub probes: Option<Vec<f64>>,
    /// Periodic regime: transient, shooting, auto (default: shooting when the transient is
    /// estimated to exceed 10 cycles).
    #[arg(long)]
    pub periodic: Option<String>,
}

impl ScenarioArgs {
    /// The options as a partial scenario (unset options stay unset).
    pub fn to_file(&self) -> ScenarioFile {
        ScenarioFile {
            phi0: self.phi0,
            amplitude: self.amplitude,
            period: self.period.clone().map(PiNumber::Text),
            elasticity: self.elasticity.clone(),
            permeability: self.permeability.clone(),
            formulation: self.formulation.clone(),
            discretisation: self.discretisation.clone(),
            n: self.n,
            integrator: self.integrator.clone(),
            rtol: self.rtol,
            atol: self.atol,
            cycles: self.cycles,
            samples: self.samples,
            periodic_tol: None,
            max_cycles: None,
            probes: self.probes.clone(),
            periodic: self.periodic.clone(),
        }
    }
}

/// `poro run [SCENARIO.toml] [options] --out DIR`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct RunArgs {
    /// Scenario file (TOML); options given on the command line override it.
    pub scenario: Option<PathBuf>,
    #[command(flatten)]
    pub options: ScenarioArgs,
    /// Output directory.
    #[arg(long, default_value = "poro-out")]
    pub out: PathBuf,
    /// Pick the cheapest measured configuration (discretisation, n, integrator, rtol, atol)
    /// whose RMS relative error of φ(a, t) is at most E; explicit options override it.
    #[arg(long, value_name = "E")]
    pub target_error: Option<f64>,
    /// Wall-clock budget of the run in seconds (default 3600): past it the run stops with a
    /// numerical failure (exit 3) naming the time reached (checked before every integrator
    /// step and every GMRES product of the shooting method).
    #[arg(long, value_name = "S")]
    pub max_seconds: Option<f64>,
}

/// Wall-clock budget of a `poro run` and of each `poro sweep` case when none is given: 100×
/// the slowest case of the stability map (`docs/stability.md`), so that every run ends.
pub const DEFAULT_RUN_SECONDS: f64 = 3600.0;

/// `--max-seconds` of `poro run`, validated, or [`DEFAULT_RUN_SECONDS`].
pub fn run_seconds(value: Option<f64>) -> Result<f64, crate::CliError> {
    Ok(max_seconds(value)?.unwrap_or(DEFAULT_RUN_SECONDS))
}

/// Validates `--max-seconds` (positive and finite).
pub fn max_seconds(value: Option<f64>) -> Result<Option<f64>, crate::CliError> {
    match value {
        Some(s) if !(s > 0.0 && s.is_finite()) => Err(crate::CliError::Input(format!(
            "parameter `max-seconds` = {s} is out of range: allowed (0, inf)"
        ))),
        other => Ok(other),
    }
}

/// `poro analytic {lpe,et,vf,qs} [options] --out DIR`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct AnalyticArgs {
    /// Which solution.
    #[arg(value_enum)]
    pub solution: crate::analytic::Solution,
    #[command(flatten)]
    pub options: ScenarioArgs,
    /// Output directory.
    #[arg(long, default_value = "poro-out")]
    pub out: PathBuf,
}

/// `poro units` (SI inputs).
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct UnitsArgs {
    /// Relaxed length of the layer L (m).
    #[arg(long)]
    pub length: f64,
    /// Reference permeability k0 (m²).
    #[arg(long)]
    pub permeability: f64,
    /// Oedometric modulus M (Pa).
    #[arg(long)]
    pub modulus: f64,
    /// Fluid viscosity μ (Pa s) (default: water, 1e-3).
    #[arg(long, default_value_t = 1e-3)]
    pub viscosity: f64,
    /// Loading frequency f (Hz).
    #[arg(long)]
    pub frequency: f64,
    /// Piston amplitude (m).
    #[arg(long)]
    pub amplitude: f64,
    /// Relaxed porosity φ0.
    #[arg(long)]
    pub porosity: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_run_gets_a_wall_clock_budget() {
        assert_eq!(run_seconds(None).unwrap(), 3600.0);
        assert_eq!(run_seconds(Some(2.5)).unwrap(), 2.5);
        for bad in [0.0, -1.0, f64::INFINITY, f64::NAN] {
            assert!(run_seconds(Some(bad)).is_err(), "{bad}");
        }
    }
}
