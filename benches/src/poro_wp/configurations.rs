//! The configurations of the study and how the grid of them is sampled.
//!
//! A configuration is a discretisation and resolution, an integrator and a tolerance pair.
//! The full grid: Chebyshev degree N ∈ {16, 24, 32, 48, 64, 96, 128, 200, 300};
//! finite volumes with N ∈ {50, 100, 200, 400, 800, 1600} cells, uniform and clustered towards
//! the piston (tanh map, β = [`CLUSTER_BETA`]); every integrator of
//! [`crate::methods`] (BDF, Radau IIA, each SDIRK tableau); `rtol = 1e-3 … 1e-11` with
//! `atol = ATOL_FACTOR·rtol` (the ratio of the model's defaults, 1e-10/1e-8: the state is φ-like,
//! O(0.1–1), so the control stays relative).
//!
//! Sampling: for each (case, discretisation, N, integrator) the tolerances are walked from loose
//! to tight and the walk stops (the last point is kept) when
//! * one run took longer than the time cap of the mode (tighter tolerances only cost more), or
//! * the error improved by less than [`FLOOR_GAIN`] over the previous tolerance twice in a row
//!   (the spatial error floor of this N is reached; the tighter tolerances would only add time
//!   at the same error, so they cannot be on the Pareto front), or
//! * the run failed (recorded on standard error, not in the CSV).

use mol_time::Method;
use poroelastic::simulation::Grid;

/// Clustering strength of the clustered finite-volume grids (cell size ratio ≈ 14).
pub const CLUSTER_BETA: f64 = 2.0;
/// `atol = ATOL_FACTOR·rtol`.
pub const ATOL_FACTOR: f64 = 1e-2;
/// Error gain below which a tighter tolerance counts as "no improvement".
pub const FLOOR_GAIN: f64 = 2.0;

/// Spatial discretisation family.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Discretisation {
    /// Chebyshev collocation.
    Chebyshev,
    /// Uniform finite volumes.
    FiniteVolume,
    /// Finite volumes clustered towards the piston.
    FiniteVolumeClustered,
}

impl Discretisation {
    /// Name in the CSV.
    pub fn name(&self) -> &'static str {
        match self {
            Discretisation::Chebyshev => "chebyshev",
            Discretisation::FiniteVolume => "finite-volume",
            Discretisation::FiniteVolumeClustered => "finite-volume-clustered",
        }
    }

    /// The model's grid at resolution `n`.
    pub fn grid(&self, n: usize) -> Grid {
        match self {
            Discretisation::Chebyshev => Grid::Chebyshev(n),
            Discretisation::FiniteVolume => Grid::FiniteVolume(n),
            Discretisation::FiniteVolumeClustered => Grid::FiniteVolumeClustered(n, CLUSTER_BETA),
        }
    }
}

/// How the time integrator gets its Jacobian.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JacobianKind {
    /// The model's analytic Jacobian with its declared structure (dense for Chebyshev,
    /// banded for finite volumes).
    Analytic,
    /// Finite differences on a dense structure (the paper's ode15s set-up).
    FiniteDifferenceDense,
}

/// One configuration.
#[derive(Debug, Clone)]
pub struct Configuration {
    /// Discretisation family.
    pub discretisation: Discretisation,
    /// Resolution.
    pub n: usize,
    /// Integrator label (CSV `method`).
    pub label: String,
    /// Integrator.
    pub method: Method,
    /// Jacobian.
    pub jacobian: JacobianKind,
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
}

/// `rtol = 10^−k` for each exponent `k`, with `atol = ATOL_FACTOR·rtol`.
pub fn tolerances(exponents: &[i32]) -> Vec<(f64, f64)> {
    exponents
        .iter()
        .map(|&k| {
            let rtol = 10f64.powi(-k);
            (rtol, ATOL_FACTOR * rtol)
        })
        .collect()
}

/// The sampled grid of one mode.
#[derive(Debug, Clone)]
pub struct Plan {
    /// (discretisation, resolutions).
    pub grids: Vec<(Discretisation, Vec<usize>)>,
    /// Integrator labels to include (`None`: all of [`crate::methods`]).
    pub methods: Option<Vec<String>>,
    /// Exponents k of rtol = 10^−k, loose to tight.
    pub rtol_exponents: Vec<i32>,
    /// A run longer than this (seconds) ends the walk over tolerances.
    pub time_cap: f64,
    /// Timed runs per point (median reported).
    pub runs: usize,
}

impl Plan {
    /// The full grid (see the module documentation).
    pub fn full() -> Self {
        Self {
            grids: vec![
                (
                    Discretisation::Chebyshev,
                    vec![16, 24, 32, 48, 64, 96, 128, 200, 300],
                ),
                (
                    Discretisation::FiniteVolume,
                    vec![50, 100, 200, 400, 800, 1600],
                ),
                (
                    Discretisation::FiniteVolumeClustered,
                    vec![50, 100, 200, 400, 800, 1600],
                ),
            ],
            methods: None,
            rtol_exponents: (3..=11).collect(),
            time_cap: 0.5,
            runs: 5,
        }
    }

    /// `--quick`: a thinned grid for a run of a few minutes.
    pub fn quick() -> Self {
        Self {
            grids: vec![
                (Discretisation::Chebyshev, vec![16, 32]),
                (Discretisation::FiniteVolume, vec![100, 400]),
                (Discretisation::FiniteVolumeClustered, vec![400]),
            ],
            methods: Some(vec![
                "bdf".to_string(),
                "radau5".to_string(),
                "sdirk:esdirk436l2sa".to_string(),
            ]),
            rtol_exponents: vec![3, 5, 7, 9, 11],
            time_cap: 0.15,
            runs: 5,
        }
    }

    /// The integrators of the plan.
    pub fn methods(&self) -> Vec<(String, Method)> {
        crate::methods()
            .into_iter()
            .filter(|(label, _)| match &self.methods {
                Some(list) => list.contains(label),
                None => true,
            })
            .collect()
    }
}
