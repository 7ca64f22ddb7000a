//! The files a run writes (names and columns are documented in `docs/cli.md` and are a contract):
//!
//! * `summary.json`: parameters as run (with the outputs asked for), the number of profile
//!   snapshots computed (0 without `profiles`), the grid (description, n, clustering, and the grid
//!   of the first run when the a posteriori check refined it), cycles, periodic_rms, periodic
//!   (method, Newton and Krylov iterations, period integrations), stats, extremes,
//!   error_estimate (`--target-error`, `crate::error_estimate`), mass_error, energy, warnings
//!   (`poroelastic::diagnosis::warnings`: kind, quantity, value, bound, X, t, file, message);
//! * `cycle.csv` (output `cycle`): `t,a,phi_piston,sigma_piston,qf_piston,qf_mid`, one row per
//!   sample of the last cycle;
//! * `profiles.csv` (output `profiles`): `t_frac,X,x,phi,dphi,u_s,v_s,v_f,q_f,sigma,p` at
//!   t_frac = 0, 0.1, …, 1;
//! * `run.png`, `run.svg` (output `plots`): the run's picture (`crate::plots`);
//! * `probes.csv` (only with probes): `t,X,x,phi,dphi,u_s,v_s,v_f,q_f,sigma,p`, every sample at
//!   every probe;
//! * a dimensional scenario adds SI columns after these (`crate::si_columns`).
//!
//! The rows of each table ([`cycle_rows`], [`profile_rows`], [`probe_rows`]) are numbers, so a
//! front end that returns arrays instead of files (the Python bindings) gets exactly the
//! values the files hold.
//!
//! The files of a run are written as one set ([`FileSet`], [`mol_io::write_set`]): each is
//! staged under a temporary name and flushed before any is renamed over its final name, so a
//! killed run leaves every file complete (the earlier one or the new one) and a failure while
//! writing (a full disk, a read-only directory) replaces none. The CSV files are made by the `csv`
//! crate, numbers as the shortest decimal that reads back to the same `f64` (Rust's `Display`).
//!
//! In `summary.json` the integrator's LU factorisations are `stats.lu_factorisations`, the name
//! of `mol_time::Stats`; `stats.factorizations`, the key of earlier versions, is kept beside it
//! with the same value for scripts that read it.

use crate::error::CliError;
use crate::plots;
use crate::refine::describe;
use crate::run::RunResult;
use crate::si_columns::{cycle_csv_si, probes_csv_si, profiles_csv_si};
use poroelastic::simulation::{self, Grid};
use serde_json::json;
use std::io;
use std::path::{Path, PathBuf};

/// Header of `cycle.csv`.
pub const CYCLE_HEADER: &str = "t,a,phi_piston,sigma_piston,qf_piston,qf_mid";
/// Header of `profiles.csv`.
pub const PROFILES_HEADER: &str = "t_frac,X,x,phi,dphi,u_s,v_s,v_f,q_f,sigma,p";

/// Header of `probes.csv`.
pub const PROBES_HEADER: &str = "t,X,x,phi,dphi,u_s,v_s,v_f,q_f,sigma,p";

/// A CSV document of `header` and `rows`, each row of fields written with `Display`.
pub fn csv_document<R, F>(header: &str, rows: R) -> io::Result<String>
where
    R: IntoIterator<Item = F>,
    F: IntoIterator<Item = String>,
{
    let mut writer = csv::Writer::from_writer(Vec::new());
    writer.write_record(header.split(','))?;
    for row in rows {
        writer.write_record(row)?;
    }
    let bytes = writer
        .into_inner()
        .map_err(|e| io::Error::other(e.to_string()))?;
    String::from_utf8(bytes).map_err(io::Error::other)
}

/// The fields of one point of a profile or probe after its first column: X, x, φ, Δφ, u_s,
/// v_s, v_f, q_f, σ', p.
fn point_fields(p: &poroelastic::simulation::PointFields) -> [f64; 10] {
    [
        p.lagrangian,
        p.x,
        p.phi,
        p.dphi,
        p.u_s,
        p.v_s,
        p.v_f,
        p.q_f,
        p.sigma,
        p.p,
    ]
}

/// `first` followed by the ten fields of a point: a row of `profiles.csv` or `probes.csv`.
pub fn point_row(first: f64, p: &poroelastic::simulation::PointFields) -> [f64; 11] {
    let mut row = [first; 11];
    row[1..].copy_from_slice(&point_fields(p));
    row
}

/// A CSV document of `header` and rows of numbers, each written as the shortest decimal that
/// reads back to the same `f64`.
pub fn numbers_document<const N: usize>(
    header: &str,
    rows: impl IntoIterator<Item = [f64; N]>,
) -> io::Result<String> {
    csv_document(
        header,
        rows.into_iter().map(|row| row.map(|x| x.to_string())),
    )
}

/// The rows of `cycle.csv` ([`CYCLE_HEADER`]): every sample of the last cycle.
pub fn cycle_rows(result: &simulation::RunResult) -> impl Iterator<Item = [f64; 6]> + '_ {
    result.samples.iter().map(|s| {
        [
            s.t,
            s.a,
            s.piston.phi,
            s.piston.sigma,
            s.piston.q_f,
            s.middle.q_f,
        ]
    })
}

/// The rows of `profiles.csv` ([`PROFILES_HEADER`]): snapshot after snapshot, each point in
/// order of X.
pub fn profile_rows(result: &simulation::RunResult) -> impl Iterator<Item = [f64; 11]> + '_ {
    result.profiles.iter().flat_map(|snapshot| {
        snapshot
            .points
            .iter()
            .map(|p| point_row(snapshot.t_frac, p))
    })
}

/// The rows of `probes.csv` ([`PROBES_HEADER`]): sample after sample, each probe in the order
/// given.
pub fn probe_rows(result: &simulation::RunResult) -> impl Iterator<Item = [f64; 11]> + '_ {
    result
        .samples
        .iter()
        .flat_map(|s| s.probes.iter().map(|p| point_row(s.t, p)))
}

/// `probes.csv` of a run: every sample of the last cycle at every probe.
pub fn probes_csv(result: &simulation::RunResult) -> io::Result<String> {
    numbers_document(PROBES_HEADER, probe_rows(result))
}

/// `summary.json` of a run.
pub fn summary_json(run: &RunResult) -> serde_json::Value {
    let result = &run.model;
    let grid = &run.grid;
    let s = &result.stats;
    let e = &result.extremes;
    json!({
        "parameters": run.scenario,
        "profile_snapshots": result.profiles.len(),
        "grid": {
            "description": describe(grid),
            "n": grid.resolution(),
            "clustering": match *grid {
                Grid::FiniteVolumeClustered(_, beta) => Some(beta),
                _ => None,
            },
            "refined_from": run.refinement.as_ref().map(|r| json!({
                "description": describe(&r.from),
                "n": r.from.resolution(),
                "estimated_error": r.estimate,
                "phi_min": r.phi_min,
            })),
        },
        "cycles": result.cycles,
        "converged": result.converged,
        "noise_floor": result.noise_floor,
        "periodic_rms": finite_or_null(result.periodic_rms),
        "periodic": {
            "method": result.periodic.method.name(),
            "newton_iterations": result.periodic.newton_iterations,
            "krylov_iterations": result.periodic.krylov_iterations,
            "period_integrations": result.periodic.period_integrations,
        },
        "stats": {
            "steps": s.accepted_steps,
            "rejected_steps": s.rejected_steps,
            "rhs_evals": s.total_rhs_evals(),
            "jacobian_evals": s.jacobian_evals,
            "lu_factorisations": s.lu_factorisations,
            "factorizations": s.lu_factorisations,
            "newton_iterations": s.newton_iterations,
            "wall_seconds": result.wall_seconds,
        },
        "extremes": {
            "dphi_piston_min": e.dphi_piston.min,
            "dphi_piston_max": e.dphi_piston.max,
            "qf_piston_min": e.qf_piston.min,
            "qf_piston_max": e.qf_piston.max,
            "sigma_piston_min": e.sigma_piston.min,
            "sigma_piston_max": e.sigma_piston.max,
            "dphi_right_min": e.dphi_right.min,
            "dphi_right_max": e.dphi_right.max,
            "qf_mid_min": e.qf_mid.min,
            "qf_mid_max": e.qf_mid.max,
            "sigma_right_min": e.sigma_right.min,
            "sigma_right_max": e.sigma_right.max,
        },
        "error_estimate": run.error_estimate,
        "warnings": run.warnings(),
        "mass_error": result.mass_error,
        "energy": {
            "work_per_cycle": result.energy.work_per_cycle,
            "dissipation_per_cycle": result.energy.dissipation_per_cycle,
            "discrete_dissipation_per_cycle": result.energy.discrete_dissipation_per_cycle,
        },
    })
}

fn finite_or_null(x: f64) -> serde_json::Value {
    if x.is_finite() {
        json!(x)
    } else {
        serde_json::Value::Null
    }
}

/// `cycle.csv` of a run.
pub fn cycle_csv(result: &simulation::RunResult) -> io::Result<String> {
    numbers_document(CYCLE_HEADER, cycle_rows(result))
}

/// `profiles.csv` of a run.
pub fn profiles_csv(result: &simulation::RunResult) -> io::Result<String> {
    numbers_document(PROFILES_HEADER, profile_rows(result))
}

/// The files of one result: what to write (name in the output directory, contents; the
/// last one, `summary.json`, marks the set complete) and what to remove (files of an earlier
/// run that this one does not have).
#[derive(Debug, Default)]
pub struct FileSet {
    /// Names and contents, in the order of their renames.
    pub writes: Vec<(&'static str, Vec<u8>)>,
    /// Names to remove if present.
    pub removes: Vec<&'static str>,
}

impl FileSet {
    /// Adds `name` with `contents`, or its removal when there are none.
    pub fn put(&mut self, name: &'static str, contents: Option<Vec<u8>>) {
        match contents {
            Some(bytes) => self.writes.push((name, bytes)),
            None => self.removes.push(name),
        }
    }

    /// Writes the set into `dir` (created if needed) with [`mol_io::write_set`]: every file
    /// is staged before the first is renamed, so a failure while writing (a full disk)
    /// replaces no file of an earlier run; the error names the path and the reason.
    pub fn write(&self, dir: &Path) -> Result<(), CliError> {
        mol_io::create_dir(dir)?;
        let paths: Vec<PathBuf> = self.writes.iter().map(|(n, _)| dir.join(n)).collect();
        let writes: Vec<(&Path, &[u8])> = paths
            .iter()
            .zip(&self.writes)
            .map(|(p, (_, bytes))| (p.as_path(), bytes.as_slice()))
            .collect();
        let removes: Vec<PathBuf> = self.removes.iter().map(|n| dir.join(n)).collect();
        let removes: Vec<&Path> = removes.iter().map(PathBuf::as_path).collect();
        mol_io::write_set(&writes, &removes)?;
        Ok(())
    }
}

/// The files of a periodic run ([`write_run`]), with `history.csv` when `history` holds its
/// text (a periodic run with the output `history`).
pub fn run_files(run: &RunResult, history: Option<String>) -> Result<FileSet, CliError> {
    let outputs = run.scenario.outputs;
    let picture = outputs
        .plots
        .then(|| plots::draw(&plots::periodic_figure(run)))
        .transpose()?;
    let summary = serde_json::to_string_pretty(&summary_json(run)).map_err(io::Error::other)?;
    // A dimensional scenario adds SI columns (`crate::si_columns`).
    let si = run.scenario.si.scales;
    let cycle = match (&si, outputs.cycle) {
        (_, false) => None,
        (Some(s), true) => Some(cycle_csv_si(&run.model, s)?),
        (None, true) => Some(cycle_csv(&run.model)?),
    };
    let profiles = match (&si, outputs.profiles) {
        (_, false) => None,
        (Some(s), true) => Some(profiles_csv_si(&run.model, s)?),
        (None, true) => Some(profiles_csv(&run.model)?),
    };
    let probes = match (&si, run.scenario.probes.is_empty()) {
        (_, true) => None,
        (Some(s), false) => Some(probes_csv_si(&run.model, s)?),
        (None, false) => Some(probes_csv(&run.model)?),
    };
    let mut set = FileSet::default();
    set.put("cycle.csv", cycle.map(String::into_bytes));
    set.put("profiles.csv", profiles.map(String::into_bytes));
    set.put("probes.csv", probes.map(String::into_bytes));
    plots::put_picture(&mut set, picture);
    set.put("history.csv", history.map(String::into_bytes));
    set.put("summary.json", Some(summary.into_bytes()));
    Ok(set)
}

/// Writes the files of a run into `dir` (created if needed): those of its outputs
/// (`run.scenario.outputs`: `cycle.csv`, `profiles.csv`, the picture `run.png` and `run.svg`,
/// drawn in memory before anything is written), `probes.csv` with probes, and `summary.json`
/// last, as one [`FileSet`]. A file of these that the run does not write, and a `history.csv`
/// (written by `crate::outcome` when the run asks for its history), is removed if an earlier
/// run left it in `dir`.
pub fn write_run(dir: &Path, run: &RunResult) -> Result<(), CliError> {
    run_files(run, None)?.write(dir)
}
