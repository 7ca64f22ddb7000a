//! A cancellation flag: another thread (a front end that heard Ctrl-C) asks a run to stop, and
//! the run stops before its next step attempt with [`SolverError::Cancelled`], naming the time
//! reached, exactly where a spent wall-clock budget stops it ([`crate::wall_clock`]).
//!
//! Carried in [`crate::Options::cancel`] and checked by the step driver (`driver/core.rs`)
//! next to the wall-clock budget: before every step attempt of every integrator, and so in
//! everything built on the steppers (the cycle runner, the shooting method's period
//! integrations and its GMRES products). A check is one relaxed atomic load. The flag is
//! shared: clones are the same flag.

use crate::SolverError;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// A shared flag that asks the runs carrying it to stop.
#[derive(Debug, Clone, Default)]
pub struct Cancel(Arc<AtomicBool>);

impl Cancel {
    /// A flag not raised yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks every run carrying this flag (or a clone of it) to stop.
    pub fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether the flag is raised.
    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }

    /// [`SolverError::Cancelled`] at time `t` once the flag is raised.
    pub fn check(&self, t: f64) -> Result<(), SolverError> {
        if self.is_cancelled() {
            Err(SolverError::Cancelled { t })
        } else {
            Ok(())
        }
    }
}

impl PartialEq for Cancel {
    /// Two flags are equal when they are the same flag.
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_raised_flag_stops_every_clone_at_the_time_reached() {
        let flag = Cancel::new();
        let clone = flag.clone();
        assert_eq!(clone.check(1.0), Ok(()));
        flag.cancel();
        assert_eq!(clone.check(2.5), Err(SolverError::Cancelled { t: 2.5 }));
        assert_eq!(flag, clone);
        assert_ne!(flag, Cancel::new());
    }
}
