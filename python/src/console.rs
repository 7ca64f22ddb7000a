//! The library's console ([`poro_cli::console::Console`]) for Python: lines go to Python's
//! `sys.stdout` and `sys.stderr` (so notebooks and redirections see them), progress to a
//! Python callable that is told of each finished item (a `tqdm` bar's `update`).

use poro_cli::console::{Console, Progress};
use pyo3::prelude::*;

/// Lines to `sys.stdout` / `sys.stderr`; progress to `progress(1)` per item when given.
pub struct PyConsole {
    /// Called with 1 for each finished item.
    pub progress: Option<Py<PyAny>>,
}

/// Writes `line` and a line break to `sys.<stream>`; a failure to write is reported as
/// unraisable, like a failed print of the command line is dropped.
fn write(stream: &str, line: &str) {
    Python::attach(|py| {
        let written = py
            .import("sys")
            .and_then(|sys| sys.getattr(stream))
            .and_then(|s| s.call_method1("write", (format!("{line}\n"),)));
        if let Err(e) = written {
            e.write_unraisable(py, None);
        }
    });
}

struct Callback<'a>(Option<&'a Py<PyAny>>);

impl Progress for Callback<'_> {
    fn advance(&self) {
        if let Some(update) = self.0 {
            Python::attach(|py| {
                if let Err(e) = update.call1(py, (1,)) {
                    e.write_unraisable(py, None);
                }
            });
        }
    }
    fn finish(&self) {}
}

impl Console for PyConsole {
    fn say(&self, line: &str) {
        write("stdout", line);
    }
    fn complain(&self, line: &str) {
        write("stderr", line);
    }
    fn progress(&self, _total: u64, _done: u64) -> Box<dyn Progress + '_> {
        Box::new(Callback(self.progress.as_ref()))
    }
}
