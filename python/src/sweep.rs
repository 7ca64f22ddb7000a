//! `poro.sweep`: the cases of a sweep (`poro_cli::sweep`: the same file format, case order,
//! validation and CSV rows as `poro sweep`), run on the library's rayon pool or one case at a
//! time (one Dask task per case, `poro/_sweep.py`).
//!
//! A sweep given as dicts is written as the TOML text of a sweep file (`[base]`, `[grid]`) and
//! read back by the library, so a case is defined by that text and its id wherever it runs:
//! a Dask worker gets the text, builds the one case (`poro_cli::sweep::cases::case`) and returns
//! its CSV row, which the client reads into typed values (`poro_cli::sweep::values`).

use crate::console::PyConsole;
use crate::convert::{from_row_value, to_table};
use crate::errors::raise;
use crate::interrupt::interruptible;
use poro_cli::scenario::ScenarioError;
use poro_cli::sweep::cases::{self, Case};
use poro_cli::sweep::{csv, runner, spec, values, SweepError};
use poro_cli::CliError;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;

/// What a sweep given as dicts is called in messages (where a file would be named).
pub const DICT_NAME: &str = "<grid>";

/// A sweep read and validated: its text, name and cases.
#[pyclass(frozen, module = "poro._poro")]
pub struct SweepPlan {
    name: String,
    text: String,
    cases: Vec<Case>,
    hash: String,
}

/// The text of a sweep file and its name: a path, or the dicts `grid` and `base`.
fn sweep_text(
    py: Python<'_>,
    grid: &Bound<'_, PyAny>,
    base: Option<&Bound<'_, PyDict>>,
) -> PyResult<(String, String)> {
    if let Ok(grid) = grid.cast::<PyDict>() {
        let mut top = toml::Table::new();
        let base = match base {
            Some(b) => to_table(b, "base")?,
            None => toml::Table::new(),
        };
        top.insert("base".into(), toml::Value::Table(base));
        top.insert("grid".into(), toml::Value::Table(to_table(grid, "grid")?));
        let text = toml::to_string(&top).map_err(|e| PyValueError::new_err(e.to_string()))?;
        return Ok((DICT_NAME.to_string(), text));
    }
    if base.is_some() {
        return Err(PyTypeError::new_err(
            "base is given with a sweep file: put it in the file's [base] table",
        ));
    }
    let path: PathBuf = py
        .import("os")?
        .call_method1("fspath", (grid,))?
        .extract()?;
    let name = path.display().to_string();
    let text = std::fs::read_to_string(&path).map_err(|source| {
        raise(
            SweepError::File(ScenarioError::Unreadable {
                what: "sweep file",
                path: name.clone(),
                source,
            })
            .into(),
        )
    })?;
    Ok((name, text))
}

#[pymethods]
impl SweepPlan {
    /// Reads the sweep `grid` (a dict of scenario keys → lists, with the dict `base` of keys
    /// shared by every case; or the path of a sweep file) and validates every case, as
    /// `poro sweep` does before anything runs (`InputError` naming the case and parameter).
    #[new]
    #[pyo3(signature = (grid, base=None))]
    fn new(
        py: Python<'_>,
        grid: &Bound<'_, PyAny>,
        base: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let (name, text) = sweep_text(py, grid, base)?;
        let (cases, hash) = py
            .detach(|| {
                let spec = spec::parse(&name, &text)?;
                let cases = cases::enumerate(&name, &spec)?;
                let hash = cases::sweep_hash(&cases);
                Ok::<_, CliError>((cases, hash))
            })
            .map_err(raise)?;
        Ok(SweepPlan {
            name,
            text,
            cases,
            hash,
        })
    }

    /// The file name, or `<grid>` for a sweep given as dicts.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The TOML text of the sweep file.
    #[getter]
    fn text(&self) -> &str {
        &self.text
    }

    /// The sweep hash of `sweep.json` (docs/sweep.md, "Identity of a sweep").
    #[getter]
    fn hash(&self) -> &str {
        &self.hash
    }

    /// The number of cases.
    fn __len__(&self) -> usize {
        self.cases.len()
    }

    /// Runs every case on `jobs` threads of the library's rayon pool (all cores if None),
    /// calling `progress(1)` as each finishes; the CSV rows of `sweep.csv` in case order.
    #[pyo3(signature = (jobs=None, progress=None))]
    fn run_local(
        &self,
        py: Python<'_>,
        jobs: Option<usize>,
        progress: Option<Py<PyAny>>,
    ) -> PyResult<Vec<String>> {
        let console = PyConsole { progress };
        let pending: Vec<&Case> = self.cases.iter().collect();
        let rows = interruptible(py, |cancel| {
            runner::run_cases(
                &pending,
                jobs,
                &|_, _| Ok(()),
                (0, pending.len()),
                &console,
                Some(cancel),
            )
        })?
        .map_err(raise)?;
        Ok(rows.into_values().collect())
    }
}

/// Runs case `case` of the sweep file `text` (named `name`): its CSV row of `sweep.csv`, with a
/// numerical failure as an `error` row like `poro sweep` writes. One Dask task.
#[pyfunction]
pub fn sweep_case(py: Python<'_>, text: &str, name: &str, case: usize) -> PyResult<String> {
    let spec = spec::parse(name, text).map_err(raise)?;
    let total = cases::count(name, &spec).map_err(raise)?;
    if case >= total {
        return Err(PyValueError::new_err(format!(
            "case {case} is not a case of sweep {name}: allowed 0 … {}",
            total.saturating_sub(1)
        )));
    }
    let case = cases::case(name, &spec, case).map_err(raise)?;
    interruptible(py, |cancel| runner::run_case(&case, Some(cancel)))
}

/// The column names of `sweep.csv`, in order.
#[pyfunction]
pub fn sweep_columns() -> Vec<String> {
    csv::header().split(',').map(str::to_string).collect()
}

/// The typed values of a `sweep.csv` row (int, float, bool, str; None for an empty field).
#[pyfunction]
pub fn sweep_row<'py>(py: Python<'py>, row: &str) -> PyResult<Bound<'py, PyList>> {
    let fields = values::values(row)
        .ok_or_else(|| PyValueError::new_err(format!("not a row of sweep.csv: {row}")))?;
    let items = fields
        .iter()
        .map(|v| from_row_value(py, v))
        .collect::<PyResult<Vec<_>>>()?;
    PyList::new(py, items)
}
