//! A wall-clock budget: `seconds` from a start instant.
//!
//! Carried in [`crate::Options::wall_clock`], so every stepper checks it before each step
//! attempt (one `Instant::elapsed` call, tens of nanoseconds against the microseconds of a
//! step), and with it everything built on the steppers: the cycle runner
//! ([`crate::cycles`]), the shooting method ([`crate::periodic`]) and [`crate::integrate`].
//! When it has run out the run ends with [`SolverError::WallClock`], naming the time reached.

use crate::SolverError;
use std::time::Instant;

/// A wall-clock budget: `seconds` from `start`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallClock {
    /// When the budget started.
    pub start: Instant,
    /// Seconds allowed.
    pub seconds: f64,
}

impl WallClock {
    /// A budget of `seconds` starting now.
    pub fn from_now(seconds: f64) -> Self {
        Self {
            start: Instant::now(),
            seconds,
        }
    }

    /// The error at time `t` if the budget has run out.
    pub fn check(&self, t: f64) -> Result<(), SolverError> {
        if self.start.elapsed().as_secs_f64() > self.seconds {
            Err(SolverError::WallClock {
                t,
                seconds: self.seconds,
            })
        } else {
            Ok(())
        }
    }
}

/// Checks an optional budget at time `t` (no budget: always `Ok`).
pub fn check_budget(budget: Option<&WallClock>, t: f64) -> Result<(), SolverError> {
    budget.map_or(Ok(()), |b| b.check(t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_exhausted_budget_names_the_time_and_the_seconds() {
        let spent = WallClock {
            start: Instant::now() - std::time::Duration::from_millis(20),
            seconds: 0.01,
        };
        assert_eq!(
            spent.check(2.5),
            Err(SolverError::WallClock {
                t: 2.5,
                seconds: 0.01
            })
        );
        assert_eq!(WallClock::from_now(3600.0).check(0.0), Ok(()));
        assert_eq!(check_budget(None, 1.0), Ok(()));
        assert!(check_budget(Some(&spent), 1.0).is_err());
    }
}
