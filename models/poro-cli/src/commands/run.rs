//! `poro run`: the request of the command line (`crate::request`: scenario file, options,
//! `--target-error`, `--max-seconds`) resolved, planned and run (refined until the estimated
//! error meets `--target-error`, `crate::error_estimate`), the outputs written
//! (`crate::output`, under the directory's lock `crate::outcome::RUN_LOCK`; an output directory
//! that existed at the start and is gone at the end is [`CliError::Vanished`]), a summary
//! printed and each warning of the result (`poroelastic::diagnosis::warnings`) printed on
//! standard error after `warning: `.

use crate::console::Console;
use crate::error::CliError;
use crate::outcome::Outcome;
use crate::protocol_run::ProtocolRun;
use crate::refine::describe;
use crate::request::RunRequest;
use crate::run::RunResult;
use crate::scenario::{ScenarioArgs, ScenarioFile};
use clap::Args;
use poro_figures::render::font::ensure_font;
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
    /// Reach an RMS relative error of φ(a, t) of at most E: start from the cheapest measured
    /// configuration (discretisation, n, integrator, rtol, atol; explicit options override
    /// it), estimate the achieved error against a finer rerun and refine until the estimate is
    /// at most E (`summary.json` `error_estimate`; exit 3 when E is not reached).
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

/// The request of `args`: the scenario file (if any) and the options over it.
pub fn request(args: &RunArgs) -> Result<RunRequest, CliError> {
    let file = match &args.scenario {
        Some(path) => ScenarioFile::read(path)?,
        None => ScenarioFile::default(),
    };
    Ok(RunRequest {
        file,
        options: args.options.to_file(),
        target_error: args.target_error,
        max_seconds: args.max_seconds,
        cancel: None,
    })
}

/// Runs `poro run`: scenario, plan, run ([`RunRequest::run`]), write, and the summary lines on
/// `console`.
pub fn execute(args: &RunArgs, console: &dyn Console) -> Result<(), CliError> {
    let request = request(args)?;
    if request.resolved()?.outputs.plots {
        // The picture needs a font: missing, nothing is run or written.
        ensure_font()?;
    }
    // An output directory removed during the run is an error, not silently made again.
    let existed = args.out.is_dir();
    let outcome = request.execute(console)?;
    if existed && !args.out.is_dir() {
        return Err(CliError::Vanished(args.out.clone()));
    }
    outcome.write(&args.out)?;
    for warning in outcome.warnings() {
        console.complain(&format!("warning: {}", warning.message));
    }
    match &outcome {
        Outcome::History(run) => {
            report_history(run, &args.out, console);
            Ok(())
        }
        Outcome::Periodic { run, .. } => {
            report(run, &args.out, console);
            match &run.error_estimate {
                Some(e) if !e.met => Err(CliError::TargetNotReached {
                    target: e.target,
                    estimate: e.value,
                    runs: e.runs,
                }),
                _ => Ok(()),
            }
        }
    }
}

/// The summary lines of a finished history run written to `out`.
fn report_history(run: &ProtocolRun, out: &Path, console: &dyn Console) {
    let s = &run.scenario;
    let p = &s.protocol;
    let r = &run.result;
    say!(
        console,
        "poro: φ0 = {}, {} control, {} waveform, amplitude {}, offset {} ({} elasticity, {} \
         permeability, {} on {} n = {}, {})",
        s.phi0,
        p.control,
        p.waveform,
        s.amplitude,
        p.offset,
        s.laws.elasticity,
        s.laws.permeability,
        s.formulation,
        s.discretisation,
        s.n,
        s.integrator
    );
    let end = if p.t_end.is_some() {
        format!("to t_end = {}", r.t_end)
    } else {
        format!("to equilibrium at t = {:.6}", r.t_end)
    };
    say!(
        console,
        "  integrated {end}; final settlement a = {:.8} (exact static {:.8})",
        r.samples.last().map_or(f64::NAN, |x| x.a),
        r.final_settlement
    );
    say!(
        console,
        "  mass error {:.1e}; {} steps, {} rejected, {:.2} s",
        r.mass_error,
        r.stats.accepted_steps,
        r.stats.rejected_steps,
        r.wall_seconds
    );
    say!(
        console,
        "  wrote {}/summary.json, history.csv ({} rows){}{}",
        out.display(),
        r.samples.len(),
        if s.probes.is_empty() {
            ""
        } else {
            ", probes.csv"
        },
        if s.outputs.plots {
            ", run.png, run.svg"
        } else {
            ""
        }
    );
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
        scenario.laws.elasticity,
        scenario.laws.permeability,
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
    let o = &scenario.outputs;
    let files: Vec<&str> = [
        (true, "summary.json"),
        (o.cycle, "cycle.csv"),
        (o.profiles, "profiles.csv"),
        (!scenario.probes.is_empty(), "probes.csv"),
        (o.history, "history.csv"),
        (o.plots, "run.png"),
        (o.plots, "run.svg"),
    ]
    .into_iter()
    .filter_map(|(written, name)| written.then_some(name))
    .collect();
    say!(console, "  wrote {}/{}", out.display(), files.join(", "));
}
