//! The plan of a run: what the model needs for a validated [`Scenario`] (the second step of
//! parse → scenario → plan → run → write). The plan holds the model's settings
//! (`poroelastic::simulation::RunSettings`: parameters, formulation, grid, integrator and
//! tolerances, when to stop, what to compute, the periodic method, the wall-clock budget), the
//! constitutive pair, and whether a default finite-volume grid may be refined after the run
//! (`crate::refine`).
//!
//! The grid: Chebyshev collocation of degree `n`, or the finite-volume grid of `n` cells that
//! `poroelastic::defaults::default_finite_volume_grid` clusters toward the piston at short
//! periods.

use crate::error::CliError;
use crate::scenario::{Discretisation, Scenario};
use mol_time::cycles::CycleStop;
use mol_time::{Cancel, Options};
use poroelastic::defaults::default_finite_volume_grid;
use poroelastic::simulation::{Grid, Outputs, RunSettings};
use poroelastic::{CosineLoading, Parameters, Ramped, StandardConstitutive};

/// Wall-clock budget of a `poro run` and of each `poro sweep` case when none is given: 100×
/// the slowest case of the stability map (`docs/stability.md`), so that every run ends.
pub const DEFAULT_RUN_SECONDS: f64 = 3600.0;

/// Validates a `--max-seconds` (positive and finite).
pub fn max_seconds(value: Option<f64>) -> Result<Option<f64>, CliError> {
    match value {
        Some(s) if !(s > 0.0 && s.is_finite()) => {
            Err(CliError::out_of_range("max-seconds", s, "(0, inf)"))
        }
        other => Ok(other),
    }
}

/// A `--max-seconds` of a run, validated, or [`DEFAULT_RUN_SECONDS`].
pub fn run_seconds(value: Option<f64>) -> Result<f64, CliError> {
    Ok(max_seconds(value)?.unwrap_or(DEFAULT_RUN_SECONDS))
}

/// The loading of a run of `settings`: the paper's cosine of its A and T, ramped up over
/// `ramp_cycles` cycles (none for 0).
pub fn loading(settings: &RunSettings, ramp_cycles: usize) -> Ramped<CosineLoading> {
    Ramped::over_cycles(settings.parameters.loading(), ramp_cycles)
}

/// The grid of a scenario.
pub fn grid(scenario: &Scenario) -> Grid {
    match scenario.discretisation {
        Discretisation::Chebyshev => Grid::Chebyshev(scenario.n),
        Discretisation::FiniteVolume => default_finite_volume_grid(
            Some(scenario.n),
            scenario.phi0,
            scenario.amplitude,
            scenario.period,
        ),
    }
}

/// What the model runs for a scenario.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The model's settings; `max_seconds` is [`DEFAULT_RUN_SECONDS`] unless changed.
    pub settings: RunSettings,
    /// The constitutive pair.
    pub constitutive: StandardConstitutive,
    /// Whether a default finite-volume grid is checked after the run and refined once when its
    /// a posteriori estimate asks for it (`crate::refine`): true when `n` was not given.
    pub refine: bool,
    /// Cycles over which the amplitude grows from 0 to A before the run proper (0: none).
    pub ramp_cycles: usize,
}

impl Plan {
    /// The plan of `scenario`; the model's own checks of the inputs (a law at this φ0) are bad
    /// input.
    pub fn new(scenario: &Scenario) -> Result<Plan, CliError> {
        let parameters = Parameters::new(scenario.phi0, scenario.amplitude, scenario.period)
            .map_err(CliError::Model)?;
        let constitutive = StandardConstitutive::from_specs(
            &scenario.laws.elasticity,
            &scenario.laws.permeability,
            scenario.phi0,
        )
        .map_err(CliError::Model)?;
        let stop = if scenario.cycles == 0 {
            CycleStop::Periodic {
                tolerance: scenario.periodic_tol,
                max_cycles: scenario.max_cycles,
            }
        } else {
            CycleStop::Fixed(scenario.cycles)
        };
        let settings = RunSettings {
            parameters,
            formulation: scenario.formulation,
            drainage: scenario.drainage,
            grid: grid(scenario),
            method: scenario.integrator.method(),
            options: Options::with_tolerances(scenario.rtol, scenario.atol),
            stop,
            samples: scenario.samples,
            outputs: Outputs {
                profiles: scenario.outputs.profiles,
                probes: scenario.probes.clone(),
                ..Outputs::default()
            },
            periodic: scenario.periodic,
            max_seconds: Some(DEFAULT_RUN_SECONDS),
        };
        Ok(Plan {
            settings,
            constitutive,
            refine: scenario.n_default,
            ramp_cycles: scenario.ramp_cycles,
        })
    }

    /// The plan with the wall-clock budget `seconds` (`None`: unlimited).
    pub fn with_max_seconds(mut self, seconds: Option<f64>) -> Plan {
        self.settings.max_seconds = seconds;
        self
    }

    /// The plan with the cancellation flag `cancel` (`None`: none): once another thread raises
    /// it, the run stops before its next step attempt (`mol_time::Options::cancel`).
    pub fn with_cancel(mut self, cancel: Option<Cancel>) -> Plan {
        self.settings.options.cancel = cancel;
        self
    }

    /// The plan computing piston values only: no profiles, no probes (a sweep case).
    pub fn piston_only(mut self) -> Plan {
        self.settings.outputs = Outputs {
            profiles: false,
            profile_points: 0,
            probes: Vec::new(),
        };
        self
    }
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
        let plan = Plan::new(&Scenario::default()).unwrap();
        assert_eq!(plan.settings.max_seconds, Some(DEFAULT_RUN_SECONDS));
        assert_eq!(plan.settings.grid, Grid::Chebyshev(48));
    }
}
