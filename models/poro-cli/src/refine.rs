//! The a posteriori resolution check of a default finite-volume grid.
//!
//! The default grid ([`poroelastic::defaults::default_finite_volume_grid`]) is chosen before
//! the run from the linear estimate of the piston layer. After the run the same error estimate
//! (`defaults::finite_volume_error`) is evaluated with what the run saw at the piston: the
//! largest `|φ − φ0| / (φ D(φ))` over the last cycle (`defaults::observed_layer`). Where that
//! misses the 1e-6 target (a Kozeny–Carman layer compacting far below the linear estimate, for
//! instance), the run is repeated once on the grid the estimate asks for
//! (`defaults::refined_finite_volume_grid`). A grid the user chose (`n` given, `Plan::refine` false) is never changed.
//!
//! A failure is returned with the settings of the run that failed ([`FailedRun`]), so that the
//! advice (`poroelastic::diagnosis::explain_failure`) is about the grid that failed.

use crate::plan::{loading, Plan};
use poroelastic::defaults::{finite_volume_error, observed_layer, refined_finite_volume_grid};
use poroelastic::diagnosis::explain_failure;
use poroelastic::simulation::{run, Grid, RunResult, RunSettings};
use poroelastic::{PoroError, StandardConstitutive};
use std::time::Instant;

/// A run that failed: the error, the settings of the failed run (the refined grid when the
/// rerun failed), and when it started (its budget is `settings.max_seconds`).
#[derive(Debug)]
pub struct FailedRun {
    /// The model's error.
    pub error: PoroError,
    /// The settings of the run that failed.
    pub settings: RunSettings,
    /// Its ramp cycles (`Plan::ramp_cycles`).
    pub ramp_cycles: usize,
    started: Instant,
}

/// One run of `settings` with the loading ramped up over `ramp_cycles`; a failure keeps its
/// settings and start for [`FailedRun::explain`].
pub fn run_once(
    settings: &RunSettings,
    constitutive: StandardConstitutive,
    ramp_cycles: usize,
) -> Result<RunResult, Box<FailedRun>> {
    let started = Instant::now();
    run(constitutive, loading(settings, ramp_cycles), settings).map_err(|error| {
        Box::new(FailedRun {
            error,
            settings: settings.clone(),
            ramp_cycles,
            started,
        })
    })
}

impl FailedRun {
    /// The error and what to change, with a second integrator's opinion where the advice alone
    /// cannot tell (`poroelastic::diagnosis`), within what is left of the wall-clock budget.
    pub fn explain(&self, constitutive: StandardConstitutive) -> String {
        let seconds_left = self
            .settings
            .max_seconds
            .map(|s| s - self.started.elapsed().as_secs_f64());
        explain_failure(
            constitutive,
            loading(&self.settings, self.ramp_cycles),
            &self.settings,
            &self.error,
            seconds_left,
        )
    }
}

/// What the check changed.
#[derive(Debug, Clone, PartialEq)]
pub struct Refinement {
    /// The default grid of the first run.
    pub from: Grid,
    /// The grid of the result.
    pub to: Grid,
    /// The estimated error of the first run with the observed layer.
    pub estimate: f64,
    /// The lowest piston porosity of the first run.
    pub phi_min: f64,
}

fn layer_of(result: &RunResult, constitutive: &StandardConstitutive, phi0: f64) -> f64 {
    observed_layer(
        phi0,
        result
            .samples
            .iter()
            .filter_map(|s| Some((s.piston.phi, constitutive.diffusivity(s.piston.phi).ok()?))),
    )
}

/// The clustering strength of a finite-volume grid (`None`: uniform).
fn clustering(grid: &Grid) -> Option<f64> {
    match *grid {
        Grid::FiniteVolumeClustered(_, beta) => Some(beta),
        _ => None,
    }
}

/// Runs `plan`; with a default finite-volume grid (`plan.refine`), checks the result and
/// reruns once on the refined grid when the check asks for it (module documentation). The
/// wall-clock budget covers both runs (the rerun has what the first left).
pub fn run_checked(plan: &Plan) -> Result<(RunResult, Option<Refinement>), Box<FailedRun>> {
    let settings = &plan.settings;
    let constitutive = plan.constitutive;
    let first = run_once(settings, constitutive, plan.ramp_cycles)?;
    if !plan.refine {
        return Ok((first, None));
    }
    let period = settings.parameters.period();
    let layer = layer_of(&first, &constitutive, settings.parameters.phi0());
    let Some(to) = refined_finite_volume_grid(&settings.grid, period, layer) else {
        return Ok((first, None));
    };
    let refinement = Refinement {
        from: settings.grid,
        to,
        estimate: finite_volume_error(
            settings.grid.resolution(),
            clustering(&settings.grid),
            period,
            layer,
        ),
        phi_min: first
            .samples
            .iter()
            .map(|s| s.piston.phi)
            .fold(f64::INFINITY, f64::min),
    };
    let refined = RunSettings {
        grid: to,
        max_seconds: settings
            .max_seconds
            .map(|s| (s - first.wall_seconds).max(f64::MIN_POSITIVE)),
        ..settings.clone()
    };
    let result = run_once(&refined, constitutive, plan.ramp_cycles)?;
    Ok((result, Some(refinement)))
}

/// The grid in words: `400 uniform cells`, `1900 cells clustered with β = 3`.
pub fn describe(grid: &Grid) -> String {
    match *grid {
        Grid::Chebyshev(n) => format!("Chebyshev degree {n}"),
        Grid::FiniteVolume(n) => format!("{n} uniform cells"),
        Grid::FiniteVolumeClustered(n, beta) => format!("{n} cells clustered with β = {beta}"),
    }
}
