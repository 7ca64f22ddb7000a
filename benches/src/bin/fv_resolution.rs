//! Measures the error of finite-volume grids at short periods, where the piston layer (width
//! ~√T, thinner still when the piston strain A√(π/T) is large) decides the resolution, and
//! (`--long`) of uniform cells at long periods near pore closure (A close to φ0), where the
//! low permeability of the compacted layer at the piston does.
//!
//! For each case (φ0, A, T, elasticity/permeability) the reference is a Chebyshev collocation
//! of 1.5 × the default degree max(48, ⌈3.5/√T⌉), at least 128, with rtol 1e-10; each
//! finite-volume grid (N cells, tanh clustering β toward the piston) runs with `poro run`'s
//! defaults (BDF, rtol 1e-8, periodic by shooting where the transient is long). Printed: the
//! RMS relative difference of φ(a, t) over the last cycle (101 samples), the lowest piston
//! porosity and the run time, or the typed error (the grids run also where the reference ends
//! in one: a grid must then end in an error too, not return a result); the reference row also
//! gives the diffusivity contrast D(φ0)/D(φ_min). `poroelastic::defaults::finite_volume_error`
//! and its constant are fitted to these tables (`docs/stability.md`, "Finite-volume
//! resolution"; the measured tables are in `benches/results/fv-resolution/`).
//!
//! Each finite-volume row also gives the a posteriori estimate of its error
//! (`defaults::finite_volume_error` with the layer `defaults::observed_layer` of its own piston
//! porosities, as `poro run` evaluates it) and the ratio of the measured error to it, which the
//! estimate must keep below 1; then the a priori estimate (`defaults::a_priori_layer`) and
//! whether the default rule, given that number of cells, picks this clustering
//! (`rule_picks`: `defaults::default_finite_volume_grid(Some(n), …)` is this grid).
//!
//! ```text
//! cargo run --release -p mol-benches --bin fv-resolution [-- --quick | --long] [--laws E/K,...]
//! ```
//!
//! `--laws` replaces the default law pairs (Hencky/Kozeny–Carman, linear/constant,
//! neo-Hookean/Kozeny–Carman), e.g. `--laws log-neo-hookean/power-law,linear/power-law`.

use mol_core::metrics::rms_relative;
use poroelastic::defaults::{
    a_priori_layer, default_chebyshev_degree, default_finite_volume_grid, finite_volume_error,
    observed_layer,
};
use poroelastic::simulation::{run, Grid, PeriodicMethod, RunResult, RunSettings};
use poroelastic::{Parameters, PoroError, StandardConstitutive};
use std::f64::consts::PI;

fn settings(phi0: f64, a: f64, t: f64, grid: Grid, rtol: f64) -> Result<RunSettings, PoroError> {
    let mut s = RunSettings::recommended(Parameters::new(phi0, a, t)?);
    s.grid = grid;
    s.periodic = PeriodicMethod::Auto;
    s.options.rtol = rtol;
    s.stop = mol_time::cycles::CycleStop::Periodic {
        tolerance: poroelastic::defaults::default_periodic_tolerance(rtol, t),
        max_cycles: 10_000,
    };
    s.max_seconds = Some(300.0);
    Ok(s)
}

fn piston(r: &RunResult) -> Vec<f64> {
    r.samples.iter().map(|s| s.piston.phi).collect()
}

fn solve(
    phi0: f64,
    a: f64,
    t: f64,
    laws: (&str, &str),
    grid: Grid,
    rtol: f64,
) -> Result<RunResult, PoroError> {
    let s = settings(phi0, a, t, grid, rtol)?;
    let c = StandardConstitutive::from_names(laws.0, laws.1, phi0)?;
    run(c, s.parameters.loading(), &s)
}

/// What to measure: periods T/π, (φ0, A) pairs and finite-volume grids (cells, β; 0 uniform).
struct Plan {
    periods: Vec<f64>,
    pairs: Vec<(f64, f64)>,
    grids: Vec<Grid>,
}

fn plan(mode: &str) -> Plan {
    let clustered = vec![
        Grid::FiniteVolumeClustered(400, 2.0),
        Grid::FiniteVolumeClustered(400, 3.0),
        Grid::FiniteVolumeClustered(800, 3.0),
        Grid::FiniteVolumeClustered(1600, 3.0),
    ];
    match mode {
        "--quick" => Plan {
            periods: vec![1e-4],
            pairs: vec![(0.5, 0.01)],
            grids: clustered,
        },
        // Long periods near pore closure (A close to φ0): uniform cells.
        "--long" => Plan {
            periods: vec![0.1, 1.0, 10.0, 100.0],
            pairs: vec![
                (0.1, 0.05),
                (0.25, 0.1),
                (0.25, 0.2),
                (0.5, 0.2),
                (0.5, 0.45),
                (0.75, 0.2),
                (0.9, 0.2),
            ],
            grids: vec![
                Grid::FiniteVolume(400),
                Grid::FiniteVolume(800),
                Grid::FiniteVolume(1600),
            ],
        },
        _ => Plan {
            periods: vec![1e-4, 1e-3, 0.01],
            pairs: vec![
                (0.25, 0.001),
                (0.5, 0.001),
                (0.9, 0.001),
                (0.25, 0.01),
                (0.5, 0.01),
                (0.75, 0.01),
                (0.9, 0.01),
                (0.5, 0.05),
                (0.9, 0.05),
                (0.9, 0.1),
            ],
            grids: clustered,
        },
    }
}

/// The a posteriori estimate of the error of `result` on `grid` (what `poro run` evaluates).
fn estimate(result: &RunResult, laws: (&str, &str), phi0: f64, t: f64, grid: Grid) -> f64 {
    let Ok(c) = StandardConstitutive::from_names(laws.0, laws.1, phi0) else {
        return f64::NAN;
    };
    let layer = observed_layer(
        phi0,
        result
            .samples
            .iter()
            .filter_map(|s| Some((s.piston.phi, c.diffusivity(s.piston.phi).ok()?))),
    );
    let beta = match grid {
        Grid::FiniteVolumeClustered(_, b) => Some(b),
        _ => None,
    };
    finite_volume_error(grid.resolution(), beta, t, layer)
}

/// The a priori estimate of `grid`'s error, and whether the default rule picks its clustering
/// for its number of cells.
fn a_priori(grid: Grid, phi0: f64, a: f64, t: f64) -> (f64, bool) {
    let beta = match grid {
        Grid::FiniteVolumeClustered(_, b) => Some(b),
        _ => None,
    };
    let n = grid.resolution();
    (
        finite_volume_error(n, beta, t, a_priori_layer(phi0, a, t)),
        default_finite_volume_grid(Some(n), phi0, a, t) == grid,
    )
}

/// The law pairs of `--laws E/K,...` (`None` without the option).
fn law_pairs(args: &[String]) -> Result<Option<Vec<(String, String)>>, String> {
    let Some(i) = args.iter().position(|a| a == "--laws") else {
        return Ok(None);
    };
    let list = args
        .get(i + 1)
        .ok_or("--laws needs a list: elasticity/permeability,...")?;
    list.split(',')
        .map(|pair| {
            let (e, k) = pair
                .split_once('/')
                .ok_or(format!("--laws: `{pair}` is not elasticity/permeability"))?;
            StandardConstitutive::from_names(e, k, 0.5).map_err(|err| err.to_string())?;
            Ok((e.to_string(), k.to_string()))
        })
        .collect::<Result<Vec<_>, String>>()
        .map(Some)
}

/// The columns of the table written to standard output. Reference rows and failed runs stop
/// after `outcome`.
const COLUMNS: [&str; 17] = [
    "t_over_pi",
    "phi0",
    "amplitude",
    "strain",
    "elasticity",
    "permeability",
    "grid",
    "n",
    "beta",
    "error",
    "phi_min",
    "seconds",
    "outcome",
    "estimate",
    "ratio",
    "a_priori_estimate",
    "rule_picks",
];

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mode = args
        .iter()
        .find(|a| *a == "--quick" || *a == "--long")
        .cloned()
        .unwrap_or_default();
    let Plan {
        periods,
        pairs,
        grids,
    } = plan(&mode);
    let laws = match law_pairs(&args) {
        Ok(Some(pairs)) => pairs,
        Ok(None) => [
            ("hencky", "kozeny-carman"),
            ("linear", "constant"),
            ("neo-hookean", "kozeny-carman"),
        ]
        .map(|(e, k)| (e.to_string(), k.to_string()))
        .to_vec(),
        Err(message) => {
            eprintln!("fv-resolution: {message}");
            std::process::exit(2);
        }
    };
    let mut out = csv::WriterBuilder::new()
        .flexible(true)
        .from_writer(std::io::stdout());
    let mut emit = |cells: Vec<String>| {
        if let Err(e) = out.write_record(&cells).and_then(|()| Ok(out.flush()?)) {
            eprintln!("fv-resolution: cannot write the table: {e}");
            std::process::exit(1);
        }
    };
    emit(COLUMNS.iter().map(|c| c.to_string()).collect());
    for &tp in &periods {
        let t = tp * PI;
        for &(phi0, a) in &pairs {
            for (elasticity, permeability) in &laws {
                let law = (elasticity.as_str(), permeability.as_str());
                let strain = a * (PI / t).sqrt();
                let head = |rest: &[String]| -> Vec<String> {
                    [
                        format!("{tp:e}"),
                        phi0.to_string(),
                        a.to_string(),
                        format!("{strain:.3}"),
                        law.0.to_string(),
                        law.1.to_string(),
                    ]
                    .into_iter()
                    .chain(rest.iter().cloned())
                    .collect()
                };
                let degree = (default_chebyshev_degree(t) * 3 / 2).max(128);
                let reference = solve(phi0, a, t, law, Grid::Chebyshev(degree), 1e-10);
                let exact = match &reference {
                    Ok(r) => {
                        let exact = piston(r);
                        let phi_min = exact.iter().copied().fold(f64::INFINITY, f64::min);
                        // The diffusivity contrast between the relaxed and the most compacted
                        // piston state (the layer there is √(D T) wide).
                        let contrast = StandardConstitutive::from_names(law.0, law.1, phi0)
                            .and_then(|c| Ok(c.diffusivity(phi0)? / c.diffusivity(phi_min)?))
                            .unwrap_or(f64::NAN);
                        emit(head(&[
                            "chebyshev".into(),
                            degree.to_string(),
                            "0".into(),
                            "0".into(),
                            format!("{phi_min:.4}"),
                            format!("{:.2}", r.wall_seconds),
                            format!("reference D0/Dmin = {contrast:.4}"),
                        ]));
                        Some(exact)
                    }
                    Err(e) => {
                        emit(head(&[
                            "chebyshev".into(),
                            degree.to_string(),
                            "0".into(),
                            String::new(),
                            String::new(),
                            String::new(),
                            e.to_string(),
                        ]));
                        None
                    }
                };
                for &grid in &grids {
                    let (n, beta) = match grid {
                        Grid::FiniteVolumeClustered(n, b) => (n, b),
                        other => (other.resolution(), 0.0),
                    };
                    match solve(phi0, a, t, law, grid, 1e-8) {
                        Ok(r) => {
                            let p = piston(&r);
                            let error = exact.as_ref().and_then(|e| rms_relative(&p, e).ok());
                            let estimate = estimate(&r, law, phi0, t, grid);
                            let (prior, picks) = a_priori(grid, phi0, a, t);
                            emit(head(&[
                                "fv".into(),
                                n.to_string(),
                                beta.to_string(),
                                error.map_or(String::new(), |e| format!("{e:.3e}")),
                                format!("{:.4}", p.iter().copied().fold(f64::INFINITY, f64::min)),
                                format!("{:.2}", r.wall_seconds),
                                if error.is_some() {
                                    "ok"
                                } else {
                                    "result without reference"
                                }
                                .into(),
                                format!("{estimate:.3e}"),
                                error.map_or(String::new(), |e| format!("{:.3}", e / estimate)),
                                format!("{prior:.3e}"),
                                picks.to_string(),
                            ]));
                        }
                        Err(e) => emit(head(&[
                            "fv".into(),
                            n.to_string(),
                            beta.to_string(),
                            String::new(),
                            String::new(),
                            String::new(),
                            e.to_string(),
                        ])),
                    }
                }
            }
        }
    }
}
