//! `poro.run` and `poro.analytic`: the library's run request (`poro_cli::request`) and
//! analytical solutions (`poro_cli::commands::analytic`), their tables returned as NumPy
//! arrays named by the columns of the files `poro run` writes (`poro_cli::output`), so that an
//! array holds exactly the numbers of its column.
//!
//! The result is a dict that `poro/_result.py` wraps: `summary` (the `summary.json` of the
//! run, `None` for an analytical solution), `tables` (`cycle`; `profiles` when they were
//! computed; `history` when a history was computed; `probes` when probes were asked for: one
//! 1-D array per column, the rows in file order), `shapes` (the profiles as snapshots ×
//! points, the probes as samples × probes) and `profile_times` (the time of each profile). A
//! history run (a non-periodic protocol) has `history` and `probes` only.

use crate::console::PyConsole;
use crate::convert::{from_json, to_table};
use crate::errors::raise;
use crate::interrupt::interruptible;
use numpy::PyArray1;
use poro_cli::commands::analytic::{compute, Solution};
use poro_cli::history_output::{
    history_rows, probe_rows as history_probe_rows, protocol_summary, HISTORY_HEADER,
};
use poro_cli::outcome::Outcome;
use poro_cli::output::{
    cycle_rows, probe_rows, profile_rows, summary_json, CYCLE_HEADER, PROBES_HEADER,
    PROFILES_HEADER,
};
use poro_cli::protocol_run::ProtocolRun;
use poro_cli::request::RunRequest;
use poro_cli::run::RunResult;
use poro_cli::scenario::{ScenarioError, ScenarioFile};
use poro_cli::CliError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// The columns of `rows` under the names of `header`, each a 1-D array.
fn table<'py, const N: usize>(
    py: Python<'py>,
    header: &str,
    rows: impl Iterator<Item = [f64; N]>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut columns = vec![Vec::new(); N];
    for row in rows {
        for (column, x) in columns.iter_mut().zip(row) {
            column.push(x);
        }
    }
    let dict = PyDict::new(py);
    for (name, column) in header.split(',').zip(columns) {
        dict.set_item(name, PyArray1::from_vec(py, column))?;
    }
    Ok(dict)
}

/// The partial scenario of `options`, a dict of scenario keys (`None` values unset).
pub fn options_file(options: &Bound<'_, PyDict>, what: &str) -> PyResult<ScenarioFile> {
    ScenarioFile::from_table(to_table(options, what)?).map_err(|e| raise(CliError::Scenario(e)))
}

/// The scenario file of `scenario`: none, a dict of its keys, or the path of a TOML file.
fn scenario_file(py: Python<'_>, scenario: Option<&Bound<'_, PyAny>>) -> PyResult<ScenarioFile> {
    match scenario {
        None => Ok(ScenarioFile::default()),
        Some(value) => match value.cast::<PyDict>() {
            Ok(dict) => options_file(dict, "scenario"),
            Err(_) => {
                let path: PathBuf = py
                    .import("os")?
                    .call_method1("fspath", (value,))?
                    .extract()?;
                ScenarioFile::read(&path).map_err(|e: ScenarioError| raise(e.into()))
            }
        },
    }
}

/// The dict of a finished run to the periodic regime (see the module documentation), with the
/// table `history` of its history from rest when one was computed.
fn run_dict<'py>(
    py: Python<'py>,
    run: &RunResult,
    history: Option<&ProtocolRun>,
) -> PyResult<Bound<'py, PyDict>> {
    let model = &run.model;
    let tables = PyDict::new(py);
    tables.set_item("cycle", table(py, CYCLE_HEADER, cycle_rows(model))?)?;
    if !model.profiles.is_empty() {
        tables.set_item("profiles", table(py, PROFILES_HEADER, profile_rows(model))?)?;
    }
    if let Some(history) = history {
        let rows = history_rows(&history.result.samples);
        tables.set_item("history", table(py, HISTORY_HEADER, rows)?)?;
    }
    let shapes = PyDict::new(py);
    let points = model.profiles.first().map_or(0, |p| p.points.len());
    shapes.set_item("profiles", (model.profiles.len(), points))?;
    if !run.scenario.probes.is_empty() {
        tables.set_item("probes", table(py, PROBES_HEADER, probe_rows(model))?)?;
        shapes.set_item("probes", (model.samples.len(), run.scenario.probes.len()))?;
    }
    let times: Vec<f64> = model.profiles.iter().map(|p| p.t).collect();
    let dict = PyDict::new(py);
    dict.set_item("summary", from_json(py, &summary_json(run))?)?;
    dict.set_item("tables", tables)?;
    dict.set_item("shapes", shapes)?;
    dict.set_item("profile_times", PyArray1::from_vec(py, times))?;
    Ok(dict)
}

/// The dict of a history run: `summary` its summary.json, `tables` `history` (and `probes`,
/// samples × probes in `shapes`), no profiles.
fn history_dict<'py>(py: Python<'py>, run: &ProtocolRun) -> PyResult<Bound<'py, PyDict>> {
    let samples = &run.result.samples;
    let tables = PyDict::new(py);
    tables.set_item("history", table(py, HISTORY_HEADER, history_rows(samples))?)?;
    let shapes = PyDict::new(py);
    if !run.scenario.probes.is_empty() {
        let rows = history_probe_rows(samples);
        tables.set_item("probes", table(py, PROBES_HEADER, rows)?)?;
        shapes.set_item("probes", (samples.len(), run.scenario.probes.len()))?;
    }
    let dict = PyDict::new(py);
    dict.set_item("summary", from_json(py, &protocol_summary(run))?)?;
    dict.set_item("tables", tables)?;
    dict.set_item("shapes", shapes)?;
    dict.set_item("profile_times", PyArray1::from_vec(py, Vec::<f64>::new()))?;
    Ok(dict)
}

/// Runs a scenario as `poro run` does: `scenario` (a dict of scenario keys or the path of a
/// TOML file) with `options` (a dict of scenario keys, the command line's options) over it,
/// `--target-error`, `--max-seconds`, and, with `out`, the files of `poro run` written there.
/// Returns the dict of the module documentation. The GIL is released while it runs; Ctrl-C
/// stops it between integrator steps.
#[pyfunction]
#[pyo3(signature = (scenario, options, target_error=None, max_seconds=None, out=None))]
pub fn run<'py>(
    py: Python<'py>,
    scenario: Option<Bound<'py, PyAny>>,
    options: Bound<'py, PyDict>,
    target_error: Option<f64>,
    max_seconds: Option<f64>,
    out: Option<PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let request = RunRequest {
        file: scenario_file(py, scenario.as_ref())?,
        options: options_file(&options, "keyword")?,
        target_error,
        max_seconds,
        cancel: None,
    };
    let console = PyConsole { progress: None };
    let outcome = interruptible(py, |cancel| {
        let request = RunRequest {
            cancel: Some(cancel.clone()),
            ..request
        };
        let outcome = request.execute(&console)?;
        if let Some(dir) = &out {
            outcome.write(dir)?;
        }
        Ok::<_, CliError>(outcome)
    })?;
    match outcome.map_err(raise)? {
        Outcome::Periodic { run, history } => run_dict(py, &run, history.as_ref()),
        Outcome::History(run) => history_dict(py, &run),
    }
}

/// Evaluates the analytical solution `kind` (`lpe`, `et`, `vf`, `qs`) for the scenario keys in
/// `options` (φ0, A, T, the elasticity law of `qs`, samples), as `poro analytic` does; the
/// dict of the module documentation with `summary` None.
#[pyfunction]
pub fn analytic<'py>(
    py: Python<'py>,
    kind: &str,
    options: Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyDict>> {
    let solution = Solution::from_name(kind).map_err(raise)?;
    let options = options_file(&options, "keyword")?;
    let computed = py.detach(|| compute(solution, &options)).map_err(raise)?;
    let tables = PyDict::new(py);
    tables.set_item(
        "cycle",
        table(py, CYCLE_HEADER, computed.cycle.iter().copied())?,
    )?;
    tables.set_item(
        "profiles",
        table(py, PROFILES_HEADER, computed.profiles.iter().copied())?,
    )?;
    let snapshots = computed.profile_times.len();
    let shapes = PyDict::new(py);
    shapes.set_item(
        "profiles",
        (snapshots, computed.profiles.len() / snapshots.max(1)),
    )?;
    let dict = PyDict::new(py);
    dict.set_item("summary", py.None())?;
    dict.set_item("tables", tables)?;
    dict.set_item("shapes", shapes)?;
    dict.set_item(
        "profile_times",
        PyArray1::from_vec(py, computed.profile_times),
    )?;
    Ok(dict)
}
