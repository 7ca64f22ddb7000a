//! Default numerics of a run, measured over φ0 × A × T in `docs/model-defaults.md`.
//!
//! - Chebyshev degree `max(48, ⌈3.5/√T⌉)`: the piston boundary layer has width ~√T; degree 48
//!   meets 1e-6 relative in φ(a, t) down to T = 0.01π and misses it at T = 0.001π (7.6e-6),
//!   where degree 64 gives 5.2e-7.
//! - Finite volumes: 400 cells (piston porosity error ≈ 0.035/N², 2.2e-7 at N = 400, at
//!   T = 0.3π), uniform while that error, scaled to the period, meets the 1e-6 target and
//!   clustered toward the piston below ([`default_finite_volume_grid`]).
//! - Periodic tolerance `min(rtol, 3e-6·T)`: the distance to the periodic state left by a
//!   cycle-to-cycle tolerance δ is about δ/(π² T) (the transient decays by e^{−π² T} per
//!   cycle), so fast loading needs a smaller δ for the same accuracy.
//! - Time integration: BDF, rtol 1e-8 (the paper's), atol 1e-10; 101 samples per cycle.
//!
//! When a run fails, [`failure_advice`] says what to change, from the physics of the failure
//! (`docs/stability.md`): a refused porosity φ ≤ 0 means the pores close at the piston (no
//! solution of the model: reduce A or lengthen T); φ ≥ 1 means the solid fraction vanishes
//! there; a refused porosity in (φ0, 1) means the layer is stretched beyond where the law's
//! diffusivity is positive; a step-size or Newton failure
//! without a refused state points at the piston boundary layer, of width ~√T, and says how many
//! grid points resolve it and which resolution gives [`MIN_LAYER_POINTS`].

use crate::simulation::{Formulation, Grid, RunSettings};
use crate::PoroError;
use mol_space::Discretisation;
use mol_time::SolverError;

/// Smallest default Chebyshev degree; the default is [`default_chebyshev_degree`].
pub const DEFAULT_CHEBYSHEV_DEGREE: usize = 48;
/// Default number of finite-volume cells.
pub const DEFAULT_FINITE_VOLUME_CELLS: usize = 400;
/// Largest resolution accepted.
pub const MAX_N: usize = 4096;
/// Default relative tolerance of the time integration (the paper's).
pub const DEFAULT_RTOL: f64 = 1e-8;
/// Default absolute tolerance of the time integration.
pub const DEFAULT_ATOL: f64 = 1e-10;
/// Default samples per cycle.
pub const DEFAULT_SAMPLES: usize = 101;
/// Default cycle budget when integrating until periodic.
pub const DEFAULT_MAX_CYCLES: usize = 10_000;

/// Default Chebyshev degree for period `T`: `max(48, ⌈3.5/√T⌉)`, at most [`MAX_N`].
pub fn default_chebyshev_degree(period: f64) -> usize {
    let rule = (3.5 / period.sqrt()).ceil();
    if rule.is_finite() && rule > DEFAULT_CHEBYSHEV_DEGREE as f64 {
        (rule as usize).min(MAX_N)
    } else {
        DEFAULT_CHEBYSHEV_DEGREE
    }
}

/// Constant of the uniform finite-volume error `C/N²` in φ(a, t), measured at
/// [`FV_REFERENCE_PERIOD`] (`docs/model.md`: 4.2e-6 … 5.2e-8 at N = 100 … 800).
pub const FV_ERROR_CONSTANT: f64 = 0.035;
/// The period at which [`FV_ERROR_CONSTANT`] was measured (the figure-2 case, 0.3π).
pub const FV_REFERENCE_PERIOD: f64 = 0.3 * std::f64::consts::PI;
/// Accuracy target of the defaults in φ(a, t), RMS relative (`docs/model-defaults.md`).
pub const DEFAULT_TARGET_ERROR: f64 = 1e-6;
/// Clustering strength of the default clustered finite-volume grid (tanh map: piston cells
/// `β/tanh β · sech² β` ≈ 0.147 of the uniform width, wall cells ≈ 2.07×).
pub const DEFAULT_CLUSTERING: f64 = 2.0;

/// Estimated error of `n` uniform finite-volume cells at period `T`: the error of a
/// second-order scheme is `∝ (h/δ)²` with the boundary-layer width `δ = √T`, so it is
/// `C/N² · T_ref/T` from the measured constant.
pub fn uniform_finite_volume_error(n: usize, period: f64) -> f64 {
    FV_ERROR_CONSTANT / (n as f64).powi(2) * FV_REFERENCE_PERIOD / period
}

/// Default finite-volume grid of `n` cells for period `T`: uniform while
/// [`uniform_finite_volume_error`] meets [`DEFAULT_TARGET_ERROR`], otherwise the same cells
/// clustered toward the piston (β = [`DEFAULT_CLUSTERING`]), whose cells in the layer are
/// ≈ 6.8× smaller (≈ 46× less error while the layer lies in the fine part of the grid).
/// For 400 cells the switch is at `T = C·T_ref/(1e-6·N²)` = 0.206 = 0.066π, so on the
/// stability map T ≤ 0.01π is clustered: there the uniform grid's φ(a, t) differed from 200
/// cells by 1e-5 … 5e-2 and, in three cases, returned a wrong answer where the clustered grid
/// sees the pores closing (`docs/stability.md`).
pub fn default_finite_volume_grid(n: usize, period: f64) -> Grid {
    if uniform_finite_volume_error(n, period) <= DEFAULT_TARGET_ERROR {
        Grid::FiniteVolume(n)
    } else {
        Grid::FiniteVolumeClustered(n, DEFAULT_CLUSTERING)
    }
}

/// Default periodic tolerance: `min(rtol, 3e-6·T)`.
pub fn default_periodic_tolerance(rtol: f64, period: f64) -> f64 {
    rtol.min(3e-6 * period)
}

/// Grid points inside the piston boundary layer asked for by [`resolution_for_layer`]. The
/// default Chebyshev degree `3.5/√T` puts ≈ 2.2 T^(−1/4) points within √T of the piston when
/// √T ≪ 1 (17 at T = 1e-4π), and at least this many at every T of the stability map.
pub const MIN_LAYER_POINTS: usize = 4;

/// Width `√T` of the piston boundary layer (the diffusion length of one period).
pub fn boundary_layer_width(period: f64) -> f64 {
    period.sqrt()
}

/// Nodes of `grid` (collocation points or cell centres) within `√T` of the piston.
pub fn points_in_layer(grid: &Grid, period: f64) -> Result<usize, PoroError> {
    let width = boundary_layer_width(period);
    Ok(grid.build()?.nodes().iter().filter(|&&x| x < width).count())
}

/// The smallest resolution of `grid`'s kind with [`MIN_LAYER_POINTS`] nodes in the layer, and
/// at least twice the current one (at most [`MAX_N`]).
pub fn resolution_for_layer(grid: &Grid, period: f64) -> usize {
    let width = boundary_layer_width(period);
    let points = MIN_LAYER_POINTS as f64;
    let (n, needed) = match *grid {
        // Chebyshev nodes (1 − cos(jπ/n))/2 < w for j < (n/π)·acos(1 − 2w).
        Grid::Chebyshev(n) => (
            n,
            (points * std::f64::consts::PI / (1.0 - 2.0 * width.min(0.5)).acos()).ceil(),
        ),
        Grid::FiniteVolume(n) | Grid::FiniteVolumeClustered(n, _) => (n, (points / width).ceil()),
    };
    (needed.max(2.0 * n as f64) as usize).min(MAX_N)
}

/// What to change after `error` ended the run of `settings`: one sentence naming the cause
/// and the change (empty when there is nothing to add to the error itself).
pub fn failure_advice(settings: &RunSettings, error: &PoroError) -> String {
    let p = &settings.parameters;
    let (phi0, a, t) = (p.phi0(), p.amplitude(), p.period());
    let solver = match error {
        PoroError::Integration(e) => e,
        _ => return String::new(),
    };
    let refused = match solver {
        SolverError::StepSizeTooSmall {
            last_refusal: Some(r),
            t,
            ..
        } => Some((r.value, *t)),
        SolverError::PersistentRefusal { refusal, t, .. } => Some((refusal.value, *t)),
        _ => None,
    };
    if let Some((value, time)) = refused {
        let phi = match settings.formulation {
            Formulation::Lagrangian => 1.0 - (1.0 - phi0) / value,
            _ => value,
        };
        let when = format!("at t = {time:.4e} (cycle {:.2})", time / t);
        return if phi < phi0 {
            format!(
                "the pores close at the piston (φ = {phi:.3e} refused {when}): the model has \
                 no solution for A = {a} at T = {t:.4e} with these laws; reduce A or lengthen T"
            )
        } else if phi >= 1.0 {
            format!(
                "the solid fraction vanishes at the piston (φ = {phi} refused {when}): the model \
                 has no solution for A = {a} at T = {t:.4e} with these laws; reduce A or \
                 lengthen T"
            )
        } else {
            format!(
                "the layer at the piston is stretched to φ = {phi:.4} {when}, beyond where the \
                 diffusivity of these laws is positive: reduce A, lengthen T or use another \
                 elasticity law"
            )
        };
    }
    match solver {
        SolverError::StepSizeTooSmall { .. }
        | SolverError::NewtonFailure { .. }
        | SolverError::NonFinite { .. } => {
            let width = boundary_layer_width(t);
            let points = points_in_layer(&settings.grid, t).unwrap_or(0);
            let n = resolution_for_layer(&settings.grid, t);
            format!(
                "boundary layer of width ~√T = {width:.3} is resolved by {points} points; \
                 use n ≥ {n} or the clustered finite-volume grid (if a finer grid fails at the \
                 same time, the solution itself breaks down there: the pores close at the piston)"
            )
        }
        SolverError::WallClock { t: time, seconds } => format!(
            "the wall-clock budget ({seconds} s) ran out at t = {time:.4e} (cycle {:.2}); raise \
             max-seconds, use a coarser resolution, or the periodic shooting method for a long \
             transient",
            time / t
        ),
        SolverError::TooManySteps { max_steps, .. } => format!(
            "the step budget ({max_steps} steps) ran out: the run needs more cycles than the \
             budget allows; raise the budget or use the periodic shooting method"
        ),
        _ => String::new(),
    }
}

/// What to change when a run to the periodic regime ran out of cycles: `cycles` integrated,
/// the last cycle-to-cycle RMS difference `rms` above `tolerance`.
pub fn not_periodic_advice(cycles: usize, rms: f64, tolerance: f64, period: f64) -> String {
    let decay = (-std::f64::consts::PI.powi(2) * period).exp();
    format!(
        "not periodic after {cycles} cycles (cycle-to-cycle RMS {rms:.2e} > {tolerance:.2e}): the \
         transient decays by about e^(-π²T) = {decay:.3e} per cycle; raise max_cycles, use the \
         periodic shooting method, or (if the RMS has stopped decreasing) loosen periodic_tol \
         to above the integrator's cycle-to-cycle noise"
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn rules_at_the_measured_points() {
        // T = 0.3π: 3.5/√0.942 = 3.6 < 48; T = 0.001π: ⌈3.5/√0.0031416⌉ = ⌈62.45⌉ = 63.
        assert_eq!(default_chebyshev_degree(0.3 * PI), 48);
        assert_eq!(default_chebyshev_degree(0.001 * PI), 63);
        assert_eq!(default_chebyshev_degree(1e-12), MAX_N);
        assert_eq!(default_periodic_tolerance(1e-8, 0.3 * PI), 1e-8);
        assert!((default_periodic_tolerance(1e-8, 0.001 * PI) - 3e-6 * 0.001 * PI).abs() < 1e-22);
    }

    #[test]
    fn finite_volumes_cluster_where_uniform_cells_miss_the_target() {
        // 400 cells: error 0.035/160000 · 0.3π/T ≤ 1e-6 ⇔ T ≥ 0.2062 (0.0656π).
        let switch =
            FV_ERROR_CONSTANT * FV_REFERENCE_PERIOD / (DEFAULT_TARGET_ERROR * 400.0 * 400.0);
        assert!((switch - 0.2062).abs() < 1e-4, "{switch}");
        assert_eq!(
            default_finite_volume_grid(400, 0.1 * PI),
            Grid::FiniteVolume(400)
        );
        assert_eq!(
            default_finite_volume_grid(400, 0.01 * PI),
            Grid::FiniteVolumeClustered(400, 2.0)
        );
        // At the reference period the estimate is the measured 2.2e-7.
        assert!((uniform_finite_volume_error(400, 0.3 * PI) - 2.1875e-7).abs() < 1e-12);
        // β = 2 piston cell relative to uniform: x'(0) = β sech²β / tanh β = 0.146575, plus the
        // curvature term x''(0)/(2N) = 2β² sech²β/(2N) = 0.56521/2000 = 2.83e-4 at N = 1000;
        // the next term is O(1/N²) ≈ 1e-6.
        let grid = default_finite_volume_grid(1000, 1e-3).build().unwrap();
        let piston = 2.0 * grid.nodes()[0] * 1000.0;
        assert!((piston - 0.146858).abs() < 1e-5, "{piston}");
    }

    #[test]
    fn layer_points_follow_the_node_formulas() {
        // T = 1e-4π: √T = 0.01772. Chebyshev degree 48: nodes (1 − cos(jπ/48))/2 < 0.01772
        // for j < 48·acos(0.96456)/π = 4.07, i.e. j = 0…4: 5 points. 400 uniform cells:
        // centres (k + 1/2)/400 < 0.01772 for k ≤ 6: 7 points.
        let t = 1e-4 * PI;
        assert_eq!(points_in_layer(&Grid::Chebyshev(48), t).unwrap(), 5);
        assert_eq!(points_in_layer(&Grid::FiniteVolume(400), t).unwrap(), 7);
        // The default rule gives ≥ MIN_LAYER_POINTS − 1 at every period of the map.
        for t_over_pi in [1e-4, 1e-3, 0.01, 0.1, 1.0] {
            let t = t_over_pi * PI;
            let n = default_chebyshev_degree(t);
            assert!(points_in_layer(&Grid::Chebyshev(n), t).unwrap() >= MIN_LAYER_POINTS);
        }
        // Doubling is the floor of the suggestion; 4 points in 0.0177 needs 226 cells.
        assert_eq!(resolution_for_layer(&Grid::Chebyshev(48), t), 96);
        assert_eq!(resolution_for_layer(&Grid::FiniteVolume(100), t), 226);
    }
}
