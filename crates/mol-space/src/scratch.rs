//! Per-thread workspaces of the residual and Jacobian evaluations.
//!
//! The integrators evaluate `f(t, y)` and `∂f/∂y` through a shared reference, many thousand
//! times per run; the intermediate arrays (face fluxes, collocation fluxes, the scaled
//! differentiation matrix, the field `u = y/h`) live in thread-local buffers that grow to the
//! largest size used and are then reused, so a step loop allocates nothing after its first
//! evaluations. Thread-local rather than a field of the system: a `MethodOfLines` stays `Sync`
//! (several threads may evaluate one system at once), and each thread has its own buffers. A
//! re-entrant use (a law that evaluates another system of the same kind from inside its
//! callbacks) finds the buffer taken and gets a fresh one instead, so nesting stays correct.

use std::cell::RefCell;
use std::thread::LocalKey;

/// Runs `f` on the thread's buffer behind `key` (a fresh default value when it is in use).
pub(crate) fn with_scratch<T: Default + 'static, R>(
    key: &'static LocalKey<RefCell<T>>,
    f: impl FnOnce(&mut T) -> R,
) -> R {
    key.with(|cell| match cell.try_borrow_mut() {
        Ok(mut buffer) => f(&mut buffer),
        Err(_) => f(&mut T::default()),
    })
}
