//! `poro run`: resolve the scenario, run the model, write the outputs, print a summary.

use crate::args::{RunArgs, ScenarioArgs};
use crate::output::write_run;
use crate::scenario::{Scenario, ScenarioFile};
use crate::CliError;
use mol_time::cycles::CycleStop;
use mol_time::{Method, Options};
use poroelastic::simulation::{
    Formulation, Grid, Outputs, PeriodicMethod, RunSettings, PERIODIC_METHOD_NAMES,
};
use poroelastic::{Parameters, StandardConstitutive};

/// Reads the scenario file (if any) and merges the command-line options over it.
pub fn resolve_scenario(args: &RunArgs) -> Result<Scenario, CliError> {
    let file = match &args.scenario {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| {
                CliError::Input(format!("cannot read scenario file {}: {e}", path.display()))
            })?;
            ScenarioFile::from_toml(&path.display().to_string(), &text)
                .map_err(|e| CliError::Input(e.to_string()))?
        }
        None => ScenarioFile::default(),
    };
    file.overridden_by(args.options.to_file())
        .resolve()
        .map_err(|e| CliError::Input(e.to_string()))
}

/// The scenario of command-line options alone.
pub fn resolve_scenario_options(options: &ScenarioArgs) -> Result<Scenario, CliError> {
    options
        .to_file()
        .resolve()
        .map_err(|e| CliError::Input(e.to_string()))
}

/// The model's settings for a validated scenario.
pub fn settings(scenario: &Scenario) -> Result<(RunSettings, StandardConstitutive), CliError> {
    let input = |e: &dyn std::fmt::Display| CliError::Input(e.to_string());
    let parameters = Parameters::new(scenario.phi0, scenario.amplitude, scenario.period)
        .map_err(|e| input(&e))?;
    let constitutive = StandardConstitutive::from_names(
        &scenario.elasticity,
        &scenario.permeability,
        scenario.phi0,
    )
    .map_err(|e| input(&e))?;
    let formulation = Formulation::parse(&scenario.formulation).ok_or_else(|| {
        CliError::Input(format!("unknown formulation `{}`", scenario.formulation))
    })?;
    let grid = match scenario.discretisation.as_str() {
        "chebyshev" => Grid::Chebyshev(scenario.n),
        _ => poroelastic::defaults::default_finite_volume_grid(
            Some(scenario.n),
            scenario.phi0,
            scenario.amplitude,
            scenario.period,
        ),
    };
    let method = Method::from_name(&scenario.integrator).map_err(|e| input(&e))?;
    let stop = if scenario.cycles == 0 {
        CycleStop::Periodic {
            tolerance: scenario.periodic_tol,
            max_cycles: scenario.max_cycles,
        }
    } else {
        CycleStop::Fixed(scenario.cycles)
    };
    Ok((
        RunSettings {
            parameters,
            formulation,
            grid,
            method,
            options: Options::with_tolerances(scenario.rtol, scenario.atol),
            stop,
            samples: scenario.samples,
            outputs: Outputs {
                probes: scenario.probes.clone(),
                ..Outputs::default()
            },
            periodic: PeriodicMethod::parse(&scenario.periodic).ok_or_else(|| {
                CliError::Input(format!(
                    "unknown periodic method `{}`: expected one of {}",
                    scenario.periodic,
                    PERIODIC_METHOD_NAMES.join(", ")
                ))
            })?,
            max_seconds: None,
        },
        constitutive,
    ))
}

/// Runs `poro run`.
pub fn execute(args: &RunArgs) -> Result<(), CliError> {
    let mut scenario = resolve_scenario(args)?;
    if let Some(target) = args.target_error {
        scenario = crate::target_error::apply(target, &scenario, &args.options)?;
    }
    let (mut settings, constitutive) = settings(&scenario)?;
    settings.max_seconds = Some(crate::args::run_seconds(args.max_seconds)?);
    let (result, refinement) = crate::refine::run_checked(&scenario, &settings, constitutive)
        .map_err(|failed| CliError::Numerical(failed.explain(constitutive)))?;
    let grid = refinement.as_ref().map_or(settings.grid, |r| r.to);
    scenario.n = grid.resolution();
    write_run(&args.out, &scenario, &result, &grid, refinement.as_ref())?;
    let e = &result.extremes;
    say!(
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
            "  finite volumes refined after the first run: {} → {} (its estimated error \
             {:.1e} > 1e-6 with the piston porosity down to {:.4}; docs/stability.md)",
            crate::refine::describe(&r.from),
            crate::refine::describe(&r.to),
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
    } else if result.converged {
        format!("periodic regime after {} cycles", result.cycles)
    } else if scenario.cycles == 0 {
        format!("NOT periodic after {} cycles (budget)", result.cycles)
    } else {
        format!("{} cycles", result.cycles)
    };
    say!(
        "  {regime}; cycle-to-cycle RMS difference {:.2e}",
        result.periodic_rms
    );
    let p = &result.periodic;
    say!(
        "  periodic regime by {}: {} Newton, {} Krylov iterations, {} period integrations",
        p.method.name(),
        p.newton_iterations,
        p.krylov_iterations,
        p.period_integrations
    );
    say!(
        "  piston: Δφ in [{:.5}, {:.5}], σ' in [{:.5}, {:.5}], q_f in [{:.5}, {:.5}]",
        e.dphi_piston.min,
        e.dphi_piston.max,
        e.sigma_piston.min,
        e.sigma_piston.max,
        e.qf_piston.min,
        e.qf_piston.max
    );
    say!(
        "  mass error {:.1e}; work per cycle {:.6e}, dissipation {:.6e}",
        result.mass_error,
        result.energy.work_per_cycle,
        result.energy.dissipation_per_cycle
    );
    say!(
        "  {} steps, {} rejected, {:.2} s",
        result.stats.accepted_steps,
        result.stats.rejected_steps,
        result.wall_seconds
    );
    say!(
        "  wrote {}/summary.json, cycle.csv, profiles.csv{}",
        args.out.display(),
        if scenario.probes.is_empty() {
            ""
        } else {
            ", probes.csv"
        }
    );
    Ok(())
}
