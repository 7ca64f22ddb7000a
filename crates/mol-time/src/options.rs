//! Options shared by every integrator.
//!
//! Local errors are measured in the weighted RMS norm of [`crate::norm`] with weights
//! `w_i = atol_i + rtol·|y_i|`; a step is accepted when that norm is ≤ 1.

use crate::error::invalid;
use crate::wall_clock::WallClock;
use crate::SolverError;

/// Absolute tolerance: one value for all components, or one per component.
#[derive(Debug, Clone, PartialEq)]
pub enum Tolerance {
    /// The same `atol` for every component.
    Scalar(f64),
    /// `atol_i` for component `i`.
    Vector(Vec<f64>),
}

impl Tolerance {
    /// `atol` for component `i`.
    pub fn get(&self, i: usize) -> f64 {
        match self {
            Tolerance::Scalar(a) => *a,
            Tolerance::Vector(v) => v[i],
        }
    }
}

/// Options common to BDF, Radau IIA and SDIRK. Method-specific knobs live in each method's own
/// options.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// Relative tolerance `rtol` of the weights `atol_i + rtol·|y_i|`. Default `1e-6`; must lie
    /// in `(0, 1)`.
    pub rtol: f64,
    /// Absolute tolerance `atol` (scalar or per component). Default `1e-8`; must be `≥ 0`, and
    /// `> 0` wherever a component can vanish.
    pub atol: Tolerance,
    /// First step size; `None` (default) selects it by Hairer's algorithm `HINIT` (Hairer,
    /// Nørsett & Wanner, *Solving ODEs I*, §II.4), at least `min_step`.
    pub initial_step: Option<f64>,
    /// Largest step size. Default `∞`.
    pub max_step: f64,
    /// Smallest step size before [`SolverError::StepSizeTooSmall`]. Default `0`, in which case
    /// the floor is round-off: `16 ε |t|`.
    pub min_step: f64,
    /// Budget of step attempts: accepted, rejected by the error test, or failed (Newton,
    /// refusal). Default `1_000_000`.
    pub max_steps: usize,
    /// Consecutive refused states tolerated before [`SolverError::PersistentRefusal`].
    /// Default `20`.
    pub max_refusals: usize,
    /// Consecutive Newton failures tolerated before [`SolverError::NewtonFailure`]. Default
    /// `20`.
    pub max_newton_failures: usize,
    /// Fixed-step mode: take steps of exactly this size (the last one clipped to the end time),
    /// with no error control; Newton is iterated to convergence. At most `max_step`. Default
    /// `None` (adaptive).
    pub fixed_step: Option<f64>,
    /// Wall-clock budget, checked before every step attempt; past it the step ends with
    /// [`SolverError::WallClock`]. Default `None` (unlimited).
    pub wall_clock: Option<WallClock>,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: Tolerance::Scalar(1e-8),
            initial_step: None,
            max_step: f64::INFINITY,
            min_step: 0.0,
            max_steps: 1_000_000,
            max_refusals: 20,
            max_newton_failures: 20,
            fixed_step: None,
            wall_clock: None,
        }
    }
}

impl Options {
    /// Default options with the given scalar tolerances.
    pub fn with_tolerances(rtol: f64, atol: f64) -> Self {
        Self {
            rtol,
            atol: Tolerance::Scalar(atol),
            ..Self::default()
        }
    }

    /// Fixed-step options (no error control).
    pub fn fixed(h: f64) -> Self {
        Self {
            fixed_step: Some(h),
            rtol: 1e-12,
            atol: Tolerance::Scalar(1e-12),
            ..Self::default()
        }
    }

    /// Checks every field against its allowed range for a system of dimension `n`.
    pub fn validate(&self, n: usize) -> Result<(), SolverError> {
        if !(self.rtol > 0.0 && self.rtol < 1.0) {
            return invalid("rtol", self.rtol, "in (0, 1)");
        }
        match &self.atol {
            Tolerance::Scalar(a) => {
                if !(*a >= 0.0 && a.is_finite()) {
                    return invalid("atol", *a, "finite and >= 0");
                }
            }
            Tolerance::Vector(v) => {
                if v.len() != n {
                    return invalid(
                        "atol (length)",
                        v.len() as f64,
                        "equal to the system dimension",
                    );
                }
                if let Some(a) = v.iter().find(|a| !(**a >= 0.0 && a.is_finite())) {
                    return invalid("atol", *a, "finite and >= 0 in every component");
                }
            }
        }
        if let Some(h) = self.initial_step {
            if !(h > 0.0 && h.is_finite()) {
                return invalid("initial_step", h, "finite and > 0");
            }
        }
        if !(self.max_step > 0.0) {
            return invalid("max_step", self.max_step, "> 0");
        }
        if !(self.min_step >= 0.0 && self.min_step < self.max_step) {
            return invalid("min_step", self.min_step, ">= 0 and < max_step");
        }
        if self.max_steps == 0 {
            return invalid("max_steps", 0.0, ">= 1");
        }
        if let Some(h) = self.fixed_step {
            if !(h > 0.0 && h.is_finite()) {
                return invalid("fixed_step", h, "finite and > 0");
            }
            if h > self.max_step {
                return invalid("fixed_step", h, "<= max_step");
            }
        }
        if let Some(w) = &self.wall_clock {
            if !(w.seconds > 0.0 && w.seconds.is_finite()) {
                return invalid("wall_clock (seconds)", w.seconds, "finite and > 0");
            }
        }
        Ok(())
    }

    /// The wall-clock check of a step attempt at time `t`: [`SolverError::WallClock`] once
    /// [`Options::wall_clock`] has run out.
    pub(crate) fn check_wall_clock(&self, t: f64) -> Result<(), SolverError> {
        crate::wall_clock::check_budget(self.wall_clock.as_ref(), t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn invalid_options_name_the_field() {
        let bad = Options::with_tolerances(0.0, 1e-8);
        match bad.validate(3) {
            Err(SolverError::InvalidOption { name, value, .. }) => {
                assert_eq!(name, "rtol");
                assert_eq!(value, 0.0);
            }
            other => panic!("expected InvalidOption, got {other:?}"),
        }
        let bad = Options {
            atol: Tolerance::Vector(vec![1e-8; 2]),
            ..Options::default()
        };
        assert!(matches!(
            bad.validate(3),
            Err(SolverError::InvalidOption {
                name: "atol (length)",
                ..
            })
        ));
        let bad = Options {
            fixed_step: Some(-1.0),
            ..Options::default()
        };
        assert!(bad.validate(3).is_err());
        assert!(Options::default().validate(3).is_ok());
    }
}
