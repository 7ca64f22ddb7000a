//! The exceptions of `poro`: a failure of the library ([`CliError`]) raised with the message
//! `poro` prints after `poro: `, its class chosen by the exit code of the command line
//! (`docs/cli.md`): 2 → [`InputError`] (a `ValueError`), 3 → [`NumericalError`] (a
//! `RuntimeError`), 1 → `OSError`.

use poro_cli::CliError;
use pyo3::create_exception;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::PyErr;

create_exception!(
    poro,
    InputError,
    PyValueError,
    "Bad input (exit code 2 of the `poro` command line): the message names the parameter, \
     its value and the allowed range; nothing was run or written."
);

create_exception!(
    poro,
    NumericalError,
    PyRuntimeError,
    "A numerical failure (exit code 3 of the `poro` command line): the typed error with the \
     time reached and what to change; nothing was written."
);

/// The Python exception of `error`.
pub fn raise(error: CliError) -> PyErr {
    let message = error.to_string();
    match error.exit_code() {
        2 => InputError::new_err(message),
        3 => NumericalError::new_err(message),
        _ => PyOSError::new_err(message),
    }
}
