//! Default numerics of a run, measured over φ0 × A × T in `docs/model-defaults.md`.
//!
//! - Chebyshev degree `max(48, ⌈3.5/√T⌉)`: the piston boundary layer has width ~√T; degree 48
//!   meets 1e-6 relative in φ(a, t) down to T = 0.01π and misses it at T = 0.001π (7.6e-6),
//!   where degree 64 gives 5.2e-7.
//! - Finite volumes: the fewest cells (at least 400) and the least clustering toward the piston
//!   whose estimated error [`finite_volume_error`] meets the 1e-6 target
//!   ([`default_finite_volume_grid`]): 400 uniform cells at the figure-2 case (measured error
//!   2.2e-7), clustered cells at short periods, up to [`MAX_N`] where the piston layer is thin
//!   and strained (T = 1e-4π, A√(π/T) = 1).
//! - Periodic tolerance `min(rtol, 3e-6·T)`: the distance to the periodic state left by a
//!   cycle-to-cycle tolerance δ is about δ/(π² T) (the transient decays by e^{−π² T} per
//!   cycle), so fast loading needs a smaller δ for the same accuracy.
//! - Time integration: BDF, rtol 1e-8 (the paper's), atol 1e-10; 101 samples per cycle.
//!
//! The piston boundary layer, of width ~√T, also measures how well a grid resolves a run
//! ([`points_in_layer`], [`resolution_for_layer`]); `crate::diagnosis` uses it to say what to
//! change after a failure.

use crate::simulation::Grid;
use crate::PoroError;
use mol_space::Discretisation;

/// Smallest default Chebyshev degree; the default is [`default_chebyshev_degree`].
pub const DEFAULT_CHEBYSHEV_DEGREE: usize = 48;
/// Fewest finite-volume cells of the default ([`default_finite_volume_grid`]).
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

/// Constant of the finite-volume error estimate [`finite_volume_error`], set so that every
/// measured error lies below the estimate with the [`observed_layer`]: the measured ratio error /
/// estimate is at most 0.92 (and 0.42 with the [`a_priori_layer`] at T ≤ 0.01π, for the
/// clustering the rule picks) over 959 runs: 7 periods (1e-4π … 100π) × 17 (φ0, A) pairs × 7
/// law pairs (every law) × uniform and clustered grids of 400 … 1600 cells, against Chebyshev
/// references (`cargo run --release -p mol-benches --bin fv-resolution [-- --long] [--laws
/// …]`, data in `benches/results/fv-resolution/`, `docs/stability.md`).
pub const FV_ERROR_CONSTANT: f64 = 1.5;
/// Accuracy target of the defaults in φ(a, t), RMS relative (`docs/model-defaults.md`).
pub const DEFAULT_TARGET_ERROR: f64 = 1e-6;
/// Clustering strengths the finite-volume default chooses from, after uniform cells (tanh map
/// toward the piston; piston cells `β sech²β / tanh β` of the uniform width: 0.147 for β = 2,
/// 0.0298 for β = 3).
pub const FV_CLUSTERINGS: [f64; 2] = [2.0, 3.0];

/// Effective cell width in the piston layer of `n` cells, uniform (`clustering = None`) or
/// clustered by the tanh map of strength β: `1/n`, or the width at the middle of the layer,
/// `(β sech²β / tanh β + β δ)/n` (the map's cell width grows as `r₀ + 2β x` away from the
/// piston), at most the widest cell `β / (n tanh β)`.
pub fn finite_volume_layer_cell(n: usize, clustering: Option<f64>, period: f64) -> f64 {
    let relative = match clustering {
        None => 1.0,
        Some(beta) => {
            let piston = beta / (beta.tanh() * beta.cosh().powi(2));
            (piston + beta * boundary_layer_width(period)).min(beta / beta.tanh())
        }
    };
    relative / n as f64
}

/// Estimated RMS relative error of φ(a, t) with `n` finite-volume cells (uniform or clustered
/// with strength β) for a piston layer of strength `layer`:
/// `C (h/δ)² · layer`, with `C` = [`FV_ERROR_CONSTANT`]. A second-order scheme's error is
/// `∝ (h/δ)²` in the cell width `h` of [`finite_volume_layer_cell`] relative to the layer
/// width `δ = √T` (at long periods the part of φ that varies in space falls as 1/T); `layer`
/// is the amplitude of the porosity wave at the piston relative to φ, divided by the
/// diffusivity there relative to the relaxed state (the layer is `√(D T)` wide; at most 1,
/// [`observed_layer`]): [`a_priori_layer`] before a run, [`observed_layer`] after it.
pub fn finite_volume_error(n: usize, clustering: Option<f64>, period: f64, layer: f64) -> f64 {
    let h = finite_volume_layer_cell(n, clustering, period) / boundary_layer_width(period);
    FV_ERROR_CONSTANT * h * h * layer
}

/// The layer strength of [`finite_volume_error`] before a run: the piston strain of linear
/// poroelasticity, `A√(π/T)` at short periods (`A` at long ones), times `(1 − φ0)/φ0` (the
/// porosity change per strain over the porosity), with the diffusivity of the relaxed state.
pub fn a_priori_layer(phi0: f64, amplitude: f64, period: f64) -> f64 {
    let strain = amplitude * (std::f64::consts::PI / period).sqrt().max(1.0);
    (1.0 - phi0) / phi0 * strain
}

/// The layer strength of [`finite_volume_error`] from the piston porosities `phi` of a run and
/// the diffusivity `D(φ)/D(φ0)` there: the largest `|φ − φ0| / (φ min(D(φ), 1))`. This sees
/// what the linear estimate cannot: a Kozeny–Carman layer compacted to φ = 0.08 at φ0 = 0.25,
/// A = 0.1, T = π (linear theory: 0.175), where `D(φ0)/D(φ)` = 30 (`docs/stability.md`). The
/// layer is as narrow as its least diffusive part, and between the piston and the relaxed
/// state a monotone D lies between D(φ) and D(φ0) = 1: where compaction raises D
/// (log-neo-Hookean with constant permeability at φ0 = 0.9, D(φ)/D(φ0) = 2.7 at the piston),
/// the front toward the relaxed state keeps the width of D(φ0), hence `min(D(φ), 1)`.
pub fn observed_layer(phi0: f64, piston: impl IntoIterator<Item = (f64, f64)>) -> f64 {
    piston
        .into_iter()
        .map(|(phi, diffusivity)| (phi - phi0).abs() / (phi * diffusivity.min(1.0)))
        .filter(|v| v.is_finite())
        .fold(0.0, f64::max)
}

fn finite_volume(n: usize, clustering: Option<f64>) -> Grid {
    match clustering {
        None => Grid::FiniteVolume(n),
        Some(beta) => Grid::FiniteVolumeClustered(n, beta),
    }
}

/// Uniform cells, then each of [`FV_CLUSTERINGS`].
fn finite_volume_kinds() -> impl Iterator<Item = Option<f64>> {
    std::iter::once(None).chain(FV_CLUSTERINGS.iter().copied().map(Some))
}

/// The fewest cells, at least `floor`, rounded up to a multiple of 100 and at most [`MAX_N`],
/// with which uniform cells or a clustering meets [`DEFAULT_TARGET_ERROR`].
fn cells_for_target(period: f64, layer: f64, floor: usize) -> usize {
    // The estimate is ∝ 1/n²: n = ⌈√(error(1)/target)⌉ meets the target.
    let needed = finite_volume_kinds()
        .map(|k| (finite_volume_error(1, k, period, layer) / DEFAULT_TARGET_ERROR).sqrt())
        .fold(f64::INFINITY, f64::min);
    let rounded = if needed.is_finite() {
        ((needed / 100.0).ceil() * 100.0).min(MAX_N as f64) as usize
    } else {
        MAX_N
    };
    rounded.clamp(floor.min(MAX_N), MAX_N)
}

/// With `n` cells: uniform if they meet the target, else the first clustering that does, else
/// the kind of least estimated error.
fn kind_for_cells(n: usize, period: f64, layer: f64) -> Grid {
    let error = |k| finite_volume_error(n, k, period, layer);
    let chosen = finite_volume_kinds()
        .find(|&k| error(k) <= DEFAULT_TARGET_ERROR)
        .or_else(|| finite_volume_kinds().min_by(|&a, &b| error(a).total_cmp(&error(b))))
        .flatten();
    finite_volume(n, chosen)
}

/// Default finite-volume grid for (φ0, A, T), with `cells` cells if given.
///
/// Without `cells`: the fewest cells, at least [`DEFAULT_FINITE_VOLUME_CELLS`], rounded up to a
/// multiple of 100 and at most [`MAX_N`], for which uniform cells or one of [`FV_CLUSTERINGS`]
/// meets [`DEFAULT_TARGET_ERROR`] by [`finite_volume_error`] with the [`a_priori_layer`]. With
/// that number of cells (or `cells`): uniform cells if they meet the target, else the first
/// clustering that does, else the clustering of least estimated error. So the figure-2 case
/// keeps 400 uniform cells (estimate 8.1e-7), T ≤ 0.01π is clustered, and at T = 1e-4π with
/// A = 0.01 (piston strain 1) the rule asks for more than [`MAX_N`] cells and gets [`MAX_N`]
/// with β = 3. After the run, [`refined_finite_volume_grid`] checks the estimate against what
/// the run saw.
pub fn default_finite_volume_grid(
    cells: Option<usize>,
    phi0: f64,
    amplitude: f64,
    period: f64,
) -> Grid {
    let layer = a_priori_layer(phi0, amplitude, period);
    let n = cells.unwrap_or_else(|| cells_for_target(period, layer, DEFAULT_FINITE_VOLUME_CELLS));
    kind_for_cells(n, period, layer)
}

/// The a posteriori check of a default finite-volume grid: `None` when [`finite_volume_error`]
/// with the [`observed_layer`] of the run meets [`DEFAULT_TARGET_ERROR`] (or no finer grid is
/// possible); otherwise the grid the estimate asks for (more cells than `grid`, chosen as in
/// [`default_finite_volume_grid`]). Chebyshev grids are left alone.
pub fn refined_finite_volume_grid(grid: &Grid, period: f64, observed_layer: f64) -> Option<Grid> {
    let (n, clustering) = match *grid {
        Grid::Chebyshev(_) => return None,
        Grid::FiniteVolume(n) => (n, None),
        Grid::FiniteVolumeClustered(n, beta) => (n, Some(beta)),
    };
    if finite_volume_error(n, clustering, period, observed_layer) <= DEFAULT_TARGET_ERROR {
        return None;
    }
    let cells = cells_for_target(period, observed_layer, n + 1);
    let refined = kind_for_cells(cells, period, observed_layer);
    (refined != *grid
        && finite_volume_error(cells, kind_of(&refined), period, observed_layer)
            < finite_volume_error(n, clustering, period, observed_layer))
    .then_some(refined)
}

fn kind_of(grid: &Grid) -> Option<f64> {
    match *grid {
        Grid::FiniteVolumeClustered(_, beta) => Some(beta),
        _ => None,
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
    fn finite_volume_rule_at_the_measured_points() {
        // Figure-2 case: 1.5 (1/400)²/(0.3π) · (1/3) · 0.2·√(1/0.3) = 1.2107e-6 > 1e-6: uniform
        // cells need n ≥ 440.1, 500 cells.
        let e = finite_volume_error(400, None, 0.3 * PI, a_priori_layer(0.75, 0.2, 0.3 * PI));
        assert!((e - 1.2107e-6).abs() < 1e-10, "{e}");
        assert_eq!(
            default_finite_volume_grid(None, 0.75, 0.2, 0.3 * PI),
            Grid::FiniteVolume(500)
        );
        // T = 0.01π, φ0 = 0.5, A = 0.001: β = 2, (0.146575 + 2·0.177245)/400 = 1.25262e-3,
        // over δ = 0.177245 squared: 4.9945e-5, times the strain 0.01 and 1.5: 7.4918e-7.
        let e = finite_volume_error(
            400,
            Some(2.0),
            0.01 * PI,
            a_priori_layer(0.5, 0.001, 0.01 * PI),
        );
        assert!((e - 7.4918e-7).abs() < 1e-10, "{e}");
        assert_eq!(
            default_finite_volume_grid(None, 0.5, 0.001, 0.01 * PI),
            Grid::FiniteVolumeClustered(400, 2.0)
        );
        // T = 1e-4π, φ0 = 0.5, A = 0.001: β = 3 needs (0.029750 + 3·0.017725)/0.017725 =
        // 4.6784 → n ≥ 4.6784·√(1.5·0.1/1e-6) = 1811.9: 1900 cells.
        assert_eq!(
            default_finite_volume_grid(None, 0.5, 0.001, 1e-4 * PI),
            Grid::FiniteVolumeClustered(1900, 3.0)
        );
        // Stability-map case 98 (φ0 = 0.5, A = 0.01, T = 1e-4π, piston strain 1): 5731 > MAX_N.
        assert_eq!(
            default_finite_volume_grid(None, 0.5, 0.01, 1e-4 * PI),
            Grid::FiniteVolumeClustered(MAX_N, 3.0)
        );
        // A given number of cells keeps it and only picks the clustering.
        assert_eq!(
            default_finite_volume_grid(Some(100), 0.5, 0.001, 1e-4 * PI),
            Grid::FiniteVolumeClustered(100, 3.0)
        );
        assert_eq!(
            default_finite_volume_grid(Some(1000), 0.75, 0.2, 0.3 * PI),
            Grid::FiniteVolume(1000)
        );
        // A posteriori: quick-map case 39 (φ0 = 0.25, A = 0.1, T = π, Hencky/Kozeny–Carman)
        // compacts the piston to φ = 0.0806 with D(φ0)/D(φ) = 30.39: layer 63.87, estimate at
        // 600 uniform cells 1.5·63.87/(600² π) = 8.47e-5; uniform cells need 5522 > MAX_N
        // (clustering is worse at T = π), so 4096 uniform cells.
        let layer = observed_layer(0.25, [(0.3, 1.0), (0.0806, 1.0 / 30.39)]);
        assert!((layer - 63.87).abs() < 0.01, "{layer}");
        // Compaction that raises D (log-neo-Hookean/constant, φ0 = 0.9, A = 0.05, T = 1e-4π:
        // φ = 0.6889 at the piston, D = 2.725) counts with D(φ0) = 1: 0.2111/0.6889 = 0.3064,
        // not 0.1125 (which measured 1.5× below the error of 400 … 1600 cells).
        let raised = observed_layer(0.9, [(0.6889, 2.725)]);
        assert!((raised - 0.30643).abs() < 1e-4, "{raised}");
        let e = finite_volume_error(600, None, PI, layer);
        assert!((e - 8.471e-5).abs() < 1e-8, "{e}");
        assert_eq!(
            refined_finite_volume_grid(&Grid::FiniteVolume(600), PI, layer),
            Some(Grid::FiniteVolume(MAX_N))
        );
        // Nothing to refine: the estimate is met, the grid is already the finest, or Chebyshev.
        assert_eq!(
            refined_finite_volume_grid(&Grid::FiniteVolume(600), PI, 0.01),
            None
        );
        assert_eq!(
            refined_finite_volume_grid(&Grid::FiniteVolume(MAX_N), PI, layer),
            None
        );
        assert_eq!(
            refined_finite_volume_grid(&Grid::Chebyshev(48), PI, layer),
            None
        );
        // β = 2 piston cell relative to uniform: x'(0) = β sech²β / tanh β = 0.146575, plus the
        // curvature term x''(0)/(2N) = 2β² sech²β/(2N) = 0.56521/2000 = 2.83e-4 at N = 1000;
        // the next term is O(1/N²) ≈ 1e-6.
        let grid = Grid::FiniteVolumeClustered(1000, 2.0).build().unwrap();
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
