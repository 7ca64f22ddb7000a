//! `poro.units` and `poro.figure`: the library's `poro units` conversion
//! (`poro_cli::commands::units`) and `poro figure` (`poro_cli::commands::figure`).

use crate::console::PyConsole;
use crate::errors::raise;
use poro_cli::commands::figure::{execute, FigureArgs};
use poro_cli::commands::units::{convert, UnitsArgs};
use poro_cli::quantity::Quantity;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::path::PathBuf;

/// The poroelastic time scale and the dimensionless loading of SI inputs (`poro units`).
///
/// length: relaxed length L of the layer (m); permeability: intrinsic permeability k0 (m²),
/// or hydraulic_permeability: k0/μ (m⁴/(N·s)), exactly one of the two; modulus: aggregate
/// (oedometric) modulus H_A = M (Pa); frequency: loading frequency f (Hz); amplitude: peak
/// piston compression (m); porosity: relaxed porosity φ0; viscosity: fluid viscosity μ (Pa s,
/// default water, 1e-3), with permeability.
///
/// Returns {"T_pe": μL²/(k0 M) in s, "A": amplitude/L, "T": (1/f)/T_pe,
/// "hydraulic_permeability": k0/μ, "run": the `poro run` line of the dimensionless case,
/// "notes": warnings about the inputs (an implausible intrinsic permeability)}.
#[pyfunction]
#[pyo3(signature = (*, length, modulus, frequency, amplitude, porosity, permeability=None, hydraulic_permeability=None, viscosity=1e-3))]
#[allow(clippy::too_many_arguments)]
pub fn units<'py>(
    py: Python<'py>,
    length: f64,
    modulus: f64,
    frequency: f64,
    amplitude: f64,
    porosity: f64,
    permeability: Option<f64>,
    hydraulic_permeability: Option<f64>,
    viscosity: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let units = convert(&UnitsArgs {
        length,
        // A number from Python is in SI units, stated by the keyword's name.
        permeability: permeability.map(|si| Quantity {
            si,
            unit_given: true,
        }),
        hydraulic_permeability,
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
    dict.set_item("hydraulic_permeability", units.hydraulic_permeability)?;
    dict.set_item("run", units.run_line)?;
    dict.set_item("notes", units.notes)?;
    Ok(dict)
}

/// Recomputes a figure of the paper (or Table 1), or `all` of them, as `poro figure` does:
/// NAME.png, NAME.svg, NAME.csv and NAME-measurements.csv in `out`; `quick` uses coarser
/// cases; `dpi` is the PNG's density (`--dpi`, 50 to 1200, default 100). Progress lines go to `sys.stdout`. A figure is finished once started (Ctrl-C is
/// heard when the call returns).
#[pyfunction]
#[pyo3(signature = (name, out=PathBuf::from("poro-figures"), quick=false, dpi=poro_figures::render::DEFAULT_DPI))]
pub fn figure(py: Python<'_>, name: String, out: PathBuf, quick: bool, dpi: u32) -> PyResult<()> {
    let args = FigureArgs {
        name,
        out,
        quick,
        dpi,
    };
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
