//! `poro.units` and `poro.figure`: the library's `poro units` conversion
//! (`poro_cli::commands::units`) and `poro figure` (`poro_cli::commands::figure`).

use crate::console::PyConsole;
use crate::errors::raise;
use poro_cli::commands::figure::{execute, FigureArgs};
use poro_cli::commands::units::{convert, UnitsArgs};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// The poroelastic time scale and the dimensionless loading of SI inputs (`poro units`).
///
/// length: relaxed length L of the layer (m); permeability: reference permeability k0 (m²);
/// modulus: oedometric modulus M (Pa); frequency: loading frequency f (Hz); amplitude: peak
/// piston compression (m); porosity: relaxed porosity φ0; viscosity: fluid viscosity μ (Pa s,
/// default water, 1e-3).
///
/// Returns {"T_pe": μL²/(k0 M) in s, "A": amplitude/L, "T": (1/f)/T_pe}.
#[pyfunction]
#[pyo3(signature = (*, length, permeability, modulus, frequency, amplitude, porosity, viscosity=1e-3))]
#[allow(clippy::too_many_arguments)]
pub fn units<'py>(
    py: Python<'py>,
    length: f64,
    permeability: f64,
    modulus: f64,
    frequency: f64,
    amplitude: f64,
    porosity: f64,
    viscosity: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let units = convert(&UnitsArgs {
        length,
        permeability,
        modulus,
        viscosity,
        frequency,
        amplitude,
        porosity,
    })
    .map_err(raise)?;
    let dict = PyDict::new(py);
    dict.set_item("T_pe", units.t_pe)?;
    dict.set_item("A", units.amplitude)?;
    dict.set_item("T", units.period)?;
    Ok(dict)
}

/// Recomputes a figure of the paper (or Table 1), or `all` of them, as `poro figure` does:
/// NAME.png, NAME.svg, NAME.csv and NAME-measurements.csv in `out`; `quick` uses coarser
/// cases. Progress lines go to `sys.stdout`. A figure is finished once started (Ctrl-C is
/// heard when the call returns).
#[pyfunction]
#[pyo3(signature = (name, out=PathBuf::from("poro-figures"), quick=false))]
pub fn figure(py: Python<'_>, name: String, out: PathBuf, quick: bool) -> PyResult<()> {
    let args = FigureArgs { name, out, quick };
    let console = PyConsole { progress: None };
    py.detach(|| execute(&args, &console)).map_err(raise)
}

/// The names `figure` takes (besides `all`), in the paper's order.
#[pyfunction]
pub fn figure_names() -> Vec<&'static str> {
    poro_figures::figures::FIGURES
        .iter()
        .map(|(name, _)| *name)
        .collect()
}
