//! `poro run`: resolve the scenario (file, then options, then `--target-error`), plan it, run
//! it, write the outputs (`crate::output`) and print a summary.

use crate::console::Console;
use crate::error::CliError;
use crate::limits::search::Search;
use crate::output::write_run;
use crate::plan::{run_seconds, Plan};
use crate::refine::describe;
use crate::run::{run, RunResult};
use crate::scenario::{PiNumber, Scenario, ScenarioArgs, ScenarioFile};
use clap::Args;
use poroelastic::simulation::is_breakdown;
use std::path::{Path, PathBuf};

/// `poro run [SCENARIO.toml] [options] --out DIR`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct RunArgs {
    /// Scenario file (TOML); options given on the command line override it.
    pub scenario: Option<PathBuf>,
    /// The scenario options.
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

impl Default for RunArgs {
    /// `poro` without a subcommand: the figure-2 case into `poro-out/`.
    fn default() -> Self {
        RunArgs {
            scenario: None,
            options: ScenarioArgs::default(),
            out: PathBuf::from("poro-out"),
            target_error: None,
            max_seconds: None,
        }
    }
}

/// Reads the scenario file (if any) and merges the command-line options over it.
pub fn resolve_scenario(args: &RunArgs) -> Result<Scenario, CliError> {
    let file = match &args.scenario {
        Some(path) => ScenarioFile::read(path)?,
        None => ScenarioFile::default(),
    };
    Ok(file.overridden_by(args.options.to_file()).resolve()?)
}

/// Runs `poro run`: scenario, plan, run, write, and the summary lines on `console`.
pub fn execute(args: &RunArgs, console: &dyn Console) -> Result<(), CliError> {
    let mut scenario = resolve_scenario(args)?;
    if let Some(target) = args.target_error {
        scenario = crate::target_error::apply(target, &scenario, &args.options, console)?;
    }
    let plan = Plan::new(&scenario)?.with_max_seconds(Some(run_seconds(args.max_seconds)?));
    let run = run(&scenario, &plan).map_err(|e| with_limits(e, &scenario))?;
    write_run(&args.out, &run)?;
    report(&run, &args.out, console);
    Ok(())
}

/// Wall-clock seconds that the limits quoted with a breakdown may take.
pub const QUOTE_SECONDS: f64 = 10.0;

/// The scenario's φ0, laws and numerics as a file (the resolution only when it was given, so
/// that the defaults follow the amplitude and period of each run of a search).
fn numerics_file(s: &Scenario) -> ScenarioFile {
    ScenarioFile {
        phi0: Some(s.phi0),
        amplitude: Some(s.amplitude),
        period: Some(PiNumber::Number(s.period)),
        elasticity: Some(s.elasticity),
        permeability: Some(s.permeability),
        formulation: Some(s.formulation),
        discretisation: Some(s.discretisation),
        n: (!s.n_default).then_some(s.n),
        integrator: Some(s.integrator),
        rtol: Some(s.rtol),
        atol: Some(s.atol),
        max_cycles: Some(s.max_cycles),
        periodic: Some(s.periodic),
        ..ScenarioFile::default()
    }
}

/// A breakdown of `poro run` (the pores closing at the piston) with the limits of its period
/// appended: the largest amplitude a run from rest survives and the largest with a periodic
/// state, computed within [`QUOTE_SECONDS`] (`crate::limits`); any other error unchanged.
pub fn with_limits(error: CliError, scenario: &Scenario) -> CliError {
    let CliError::Run { error, explanation } = error else {
        return error;
    };
    if !is_breakdown(&error) {
        return CliError::Run { error, explanation };
    }
    let t = scenario.period;
    let file = numerics_file(scenario);
    let quote = match Search::new(&file, Some(QUOTE_SECONDS)).limit_at(t) {
        Ok(l) => format!(
            "at T = {t:.4e} with these laws and numerics a run from rest keeps φ > 0 up to \
             A = {:.4} and a periodic state with φ > 0 exists up to A = {:.4} (both to 1 %; \
             between them use ramp_cycles, `poro limits` maps every period)",
            l.a_max_from_rest, l.a_max_periodic
        ),
        Err(_) => format!(
            "the largest admissible amplitude at T = {t:.4e} was not found within \
             {QUOTE_SECONDS} s: `poro limits --periods {t}` computes it"
        ),
    };
    CliError::Run {
        error,
        explanation: format!("{explanation}; {quote}"),
    }
}

/// The summary lines of a finished run written to `out`.
fn report(run: &RunResult, out: &Path, console: &dyn Console) {
    let scenario = &run.scenario;
    let result = &run.model;
    let refinement = &run.refinement;
    let e = &result.extremes;
    say!(
        console,
        "poro: φ0 = {}, A = {}, T = {:.6} ({} elasticity, {} permeability, {} on {} n = {}, {})",
        scenario.phi0,
        scenario.amplitude,
        scenario.period,
        scenario.elasticity,
        scenario.permeability,
        scenario.formulation,
        scenario.discretisation,
        scenario.n,
        scenario.integrator
    );
    if let Some(r) = &refinement {
        say!(
            console,
            "  finite volumes refined after the first run: {} → {} (its estimated error \
             {:.1e} > 1e-6 with the piston porosity down to {:.4}; docs/stability.md)",
            describe(&r.from),
            describe(&r.to),
            r.estimate,
            r.phi_min
        );
    }
    let regime = if result.noise_floor {
        format!(
            "periodic regime after {} cycles, at the integrator's noise floor (the \
             cycle-to-cycle RMS stopped decreasing below {} × periodic_tol)",
            result.cycles,
            mol_time::cycles::NOISE_FACTOR
        )
    } else if result.converged && result.ramp_cycles > 0 {
        format!(
            "periodic regime after {} cycles (the first {} ramping the amplitude up)",
            result.cycles, result.ramp_cycles
        )
    } else if result.converged {
        format!("periodic regime after {} cycles", result.cycles)
    } else if scenario.cycles == 0 {
        format!("NOT periodic after {} cycles (budget)", result.cycles)
    } else {
        format!("{} cycles", result.cycles)
    };
    say!(
        console,
        "  {regime}; cycle-to-cycle RMS difference {:.2e}",
        result.periodic_rms
    );
    let p = &result.periodic;
    say!(
        console,
        "  periodic regime by {}: {} Newton, {} Krylov iterations, {} period integrations",
        p.method.name(),
        p.newton_iterations,
        p.krylov_iterations,
        p.period_integrations
    );
    say!(
        console,
        "  piston: Δφ in [{:.5}, {:.5}], σ' in [{:.5}, {:.5}], q_f in [{:.5}, {:.5}]",
        e.dphi_piston.min,
        e.dphi_piston.max,
        e.sigma_piston.min,
        e.sigma_piston.max,
        e.qf_piston.min,
        e.qf_piston.max
    );
    say!(
        console,
        "  mass error {:.1e}; work per cycle {:.6e}, dissipation {:.6e}",
        result.mass_error,
        result.energy.work_per_cycle,
        result.energy.dissipation_per_cycle
    );
    say!(
        console,
        "  {} steps, {} rejected, {:.2} s",
        result.stats.accepted_steps,
        result.stats.rejected_steps,
        result.wall_seconds
    );
    say!(
        console,
        "  wrote {}/summary.json, cycle.csv, profiles.csv{}",
        out.display(),
        if scenario.probes.is_empty() {
            ""
        } else {
            ", probes.csv"
        }
    );
}
