//! # poro-python: the extension module `poro._poro`
//!
//! The Python package `poro` (`python/poro/`) over the library `poro_cli`, the one the `poro`
//! command line is a thin binary over: every computation, check and message is the library's
//! ([`run`], [`sweep`], [`commands`]); this crate converts values ([`convert`]), turns the
//! library's errors into Python exceptions ([`errors`]), sends its lines to Python's streams
//! ([`console`]) and runs it with the GIL released, stoppable by Ctrl-C ([`interrupt`]).
//! The Python side (`poro/__init__.py` and its modules) only gathers keyword arguments and
//! wraps the results (NumPy arrays, pandas frames, plots, Dask tasks).

pub mod commands;
pub mod console;
pub mod convert;
pub mod errors;
pub mod interrupt;
pub mod run;
pub mod sweep;

use pyo3::prelude::*;

/// The scenario keys (of a scenario file and of `poro.run`'s keywords), in their documented
/// order.
#[pyfunction]
fn scenario_keys() -> Vec<&'static str> {
    poro_cli::scenario::keys::scenario_keys().to_vec()
}

/// The names of the analytical solutions `analytic` takes.
#[pyfunction]
fn analytic_names() -> Vec<String> {
    poro_cli::commands::analytic::Solution::names()
}

/// The extension module of `poro`: the library `poro_cli` for Python. Use the package `poro`.
#[pymodule]
mod _poro {
    #[pymodule_export]
    use super::errors::{InputError, NumericalError};

    #[pymodule_export]
    use super::run::{analytic, run};

    #[pymodule_export]
    use super::sweep::{sweep_case, sweep_columns, sweep_row, SweepPlan};

    #[pymodule_export]
    use super::commands::{figure, figure_names, units};

    #[pymodule_export]
    use super::{analytic_names, scenario_keys};

    #[pymodule_init]
    fn init(m: &pyo3::Bound<'_, pyo3::types::PyModule>) -> pyo3::PyResult<()> {
        use pyo3::types::PyModuleMethods;
        m.add("__version__", env!("CARGO_PKG_VERSION"))
    }
}
