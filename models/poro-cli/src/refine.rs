//! The a posteriori resolution check of a default finite-volume grid.
//!
//! The default grid ([`poroelastic::defaults::default_finite_volume_grid`]) is chosen before
//! the run from the linear estimate of the piston layer. After the run the same error estimate
//! (`defaults::finite_volume_error`) is evaluated with what the run saw at the piston: the
//! largest `|φ − φ0| / (φ D(φ))` over the last cycle (`defaults::observed_layer`). Where that
//! misses the 1e-6 target (a Kozeny–Carman layer compacting far below the linear estimate, for
//! instance), the run is repeated once on the grid the estimate asks for
//! (`defaults::refined_finite_volume_grid`). A grid the user chose (`n` given) is never changed.

use crate::scenario::Scenario;
use poroelastic::defaults::{finite_volume_error, observed_layer, refined_finite_volume_grid};
use poroelastic::simulation::{run, Grid, RunResult, RunSettings};
use poroelastic::{PoroError, StandardConstitutive};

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

/// Runs `settings`; with a default finite-volume grid, checks the result and reruns once on
/// the refined grid when the check asks for it (module documentation). The wall-clock budget
/// covers both runs.
pub fn run_checked(
    scenario: &Scenario,
    settings: &RunSettings,
    constitutive: StandardConstitutive,
) -> Result<(RunResult, Option<Refinement>), PoroError> {
    let first = run(constitutive, settings.parameters.loading(), settings)?;
    if !scenario.n_default {
        return Ok((first, None));
    }
    let period = settings.parameters.period();
    let layer = layer_of(&first, &constitutive, scenario.phi0);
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
    let result = run(constitutive, refined.parameters.loading(), &refined)?;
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
