//! Work off the Python thread, so that the interpreter is free while the library computes and
//! Ctrl-C is heard.
//!
//! [`interruptible`] releases the GIL, runs the work on a new thread and, on the calling
//! thread, waits for it in slices of [`POLL`]; after each slice it asks the interpreter for
//! pending signals (`PyErr_CheckSignals`, which only the main thread answers). On Ctrl-C it
//! raises the work's cancellation flag (`mol_time::Cancel`, checked before every step attempt
//! of the integrators), waits for the work to stop and raises `KeyboardInterrupt`, so a run
//! stops within a slice plus one integrator step. Work that writes files writes them only after
//! the run succeeded, so an interrupted run leaves nothing half-written.

use mol_time::Cancel;
use pyo3::prelude::*;
use std::sync::mpsc::{channel, RecvTimeoutError};
use std::time::Duration;

/// How often pending signals are checked while the work runs.
pub const POLL: Duration = Duration::from_millis(50);

/// Runs `work` with the GIL released on another thread (see the module documentation); the
/// error of a signal handler (`KeyboardInterrupt`) once the work stopped, or its result.
pub fn interruptible<T, F>(py: Python<'_>, work: F) -> PyResult<T>
where
    T: Send,
    F: FnOnce(&Cancel) -> T + Send,
{
    let cancel = Cancel::new();
    py.detach(|| {
        std::thread::scope(|scope| {
            let (done, finished) = channel::<()>();
            let cancel = &cancel;
            let worker = scope.spawn(move || {
                let value = work(cancel);
                // The receiver waits as long as the work runs.
                let _ = done.send(());
                value
            });
            let joined = |worker: std::thread::ScopedJoinHandle<'_, T>| {
                worker
                    .join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
            };
            loop {
                match finished.recv_timeout(POLL) {
                    // Done, or the worker panicked (its sender dropped): join it.
                    Ok(()) | Err(RecvTimeoutError::Disconnected) => return Ok(joined(worker)),
                    Err(RecvTimeoutError::Timeout) => {
                        if let Err(signal) = Python::attach(|py| py.check_signals()) {
                            cancel.cancel();
                            joined(worker);
                            return Err(signal);
                        }
                    }
                }
            }
        })
    })
}
