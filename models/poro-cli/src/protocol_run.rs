//! A `poro run` of a non-periodic protocol (a step, a ramp and hold, a table, a sine with an
//! offset or under stress control, or anything with `t_end`): the scenario's protocol built
//! and checked against the laws (`poroelastic::protocol::Protocol`: a load outside what the
//! elasticity law carries, a displacement jump and a bad table row are bad input), then run
//! from the static pre-load to `t_end` or to equilibrium
//! (`poroelastic::simulation::protocol_run`), with the scenario's integrator and tolerances on
//! [`grid`].

use crate::error::CliError;
use crate::layered;
use crate::plan::run_seconds;
use crate::run::RunResult;
use crate::scenario::{Discretisation, ProtocolChoice, Scenario, ScenarioError};
use mol_time::{Cancel, Options};
use poroelastic::diagnosis::warnings::{history_warnings, Warning};
use poroelastic::protocol::parse_table;
use poroelastic::simulation::{
    run_layered_protocol, run_protocol, Grid, ProtocolResult, ProtocolSettings,
};
use poroelastic::{Control, PoroError, Protocol, StandardConstitutive, Waveform, WaveformKind};

/// A completed protocol run.
#[derive(Debug, Clone)]
pub struct ProtocolRun {
    /// The scenario as run.
    pub scenario: Scenario,
    /// The grid.
    pub grid: Grid,
    /// What the model computed.
    pub result: ProtocolResult,
}

impl ProtocolRun {
    /// The warnings of the history (`poroelastic::diagnosis::warnings`).
    pub fn warnings(&self) -> Vec<Warning> {
        history_warnings(
            &self.result.samples,
            self.scenario.formulation,
            self.scenario.phi0,
        )
    }
}

/// The waveform of `scenario` (a table is read from its file, relative to the working
/// directory).
pub fn waveform(scenario: &Scenario) -> Result<Waveform, CliError> {
    let p = &scenario.protocol;
    Ok(match p.waveform {
        WaveformKind::Sine => Waveform::Sine {
            period: scenario.period,
        },
        WaveformKind::Step => Waveform::Step,
        WaveformKind::RampHold => Waveform::RampHold {
            ramp_time: p.ramp_time.unwrap_or(f64::NAN),
        },
        WaveformKind::Table => {
            let path = p.table.clone().unwrap_or_default();
            let text =
                std::fs::read_to_string(&path).map_err(|source| ScenarioError::Unreadable {
                    what: "table",
                    path: path.clone(),
                    source,
                })?;
            Waveform::Table(parse_table(&path, &text).map_err(CliError::Model)?)
        }
    })
}

/// The protocol of `scenario`, checked against the laws of `constitutive`.
pub fn protocol(
    scenario: &Scenario,
    constitutive: &StandardConstitutive,
) -> Result<Protocol, CliError> {
    let p = &scenario.protocol;
    let waveform = waveform(scenario)?;
    match p.control {
        Control::Displacement => {
            Protocol::displacement(waveform, scenario.amplitude, p.offset, scenario.phi0)
        }
        Control::Stress => Protocol::stress(
            waveform,
            scenario.amplitude,
            p.offset,
            constitutive.elasticity(),
        ),
    }
    .map_err(CliError::Model)
}

/// The grid of a history run: Chebyshev of degree `n`, or `n` uniform finite-volume cells.
pub fn grid(scenario: &Scenario) -> Grid {
    match scenario.discretisation {
        Discretisation::Chebyshev => Grid::Chebyshev(scenario.n),
        Discretisation::FiniteVolume => Grid::FiniteVolume(scenario.n),
    }
}

/// Runs the protocol of `scenario` within `max_seconds` (`None`: the default budget),
/// stopping early once `cancel` is raised.
pub fn run(
    scenario: &Scenario,
    max_seconds: Option<f64>,
    cancel: Option<Cancel>,
) -> Result<ProtocolRun, CliError> {
    if !scenario.layers.is_empty() {
        return layered_run(scenario, max_seconds, cancel);
    }
    let constitutive = StandardConstitutive::from_specs(
        &scenario.laws.elasticity,
        &scenario.laws.permeability,
        scenario.phi0,
    )
    .map_err(CliError::Model)?;
    let protocol = protocol(scenario, &constitutive)?;
    let settings = settings(scenario, max_seconds, cancel)?;
    let result =
        run_protocol(constitutive, protocol, &settings).map_err(|error| CliError::Run {
            explanation: error.to_string(),
            error,
        })?;
    Ok(ProtocolRun {
        scenario: scenario.clone(),
        grid: settings.grid,
        result,
    })
}

/// [`run`] of a layered scenario (`crate::layered`).
fn layered_run(
    scenario: &Scenario,
    max_seconds: Option<f64>,
    cancel: Option<Cancel>,
) -> Result<ProtocolRun, CliError> {
    let layers = layered::material(scenario)?;
    let protocol = layered::protocol(scenario, &layers)?;
    let settings = settings(scenario, max_seconds, cancel)?;
    let result =
        run_layered_protocol(layers, protocol, &settings).map_err(|error| match error {
            // A setting the layered model refuses before integrating (an asymmetric stack drained
            // at both ends under displacement control) is bad input.
            PoroError::LayeredSetting { .. } => CliError::Model(error),
            error => CliError::Run {
                explanation: error.to_string(),
                error,
            },
        })?;
    Ok(ProtocolRun {
        scenario: scenario.clone(),
        grid: settings.grid,
        result,
    })
}

/// The settings of a history run of `scenario`.
fn settings(
    scenario: &Scenario,
    max_seconds: Option<f64>,
    cancel: Option<Cancel>,
) -> Result<ProtocolSettings, CliError> {
    let mut options = Options::with_tolerances(scenario.rtol, scenario.atol);
    options.cancel = cancel;
    Ok(ProtocolSettings {
        formulation: scenario.formulation,
        drainage: scenario.drainage,
        grid: grid(scenario),
        method: scenario.integrator.method(),
        options,
        t_end: scenario.protocol.t_end,
        samples: scenario.samples,
        probes: scenario.probes.clone(),
        max_seconds: Some(run_seconds(max_seconds)?),
    })
}

/// The history of a periodic run for `--history`: the same scenario integrated from rest over
/// the cycles the run integrated, as a history run with `samples` rows per cycle (a second
/// integration; under shooting, the trajectory from rest over as many periods, not the
/// shooting iterates), stopping early once `cancel` is raised.
pub fn periodic_history(
    run: &RunResult,
    max_seconds: Option<f64>,
    cancel: Option<Cancel>,
) -> Result<ProtocolRun, CliError> {
    let s = &run.scenario;
    if s.ramp_cycles > 0 {
        return Err(CliError::out_of_range(
            "history",
            "true",
            "with ramp_cycles = 0 (the history of a ramped-up run is not available)",
        ));
    }
    let cycles = run.model.cycles.max(1);
    let scenario = Scenario {
        samples: (s.samples - 1) * cycles + 1,
        protocol: ProtocolChoice {
            t_end: Some(cycles as f64 * s.period),
            ..s.protocol.clone()
        },
        ..s.clone()
    };
    self::run(&scenario, max_seconds, cancel)
}
