//! Errors of the time integrators. Statistics are not errors: they live in
//! [`Stats`](crate::Stats).

use mol_core::{StateRefused, StructureError};
use mol_linalg::LinalgError;
use thiserror::Error;

/// Why an integration stopped before reaching its end time.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SolverError {
    /// An option outside its allowed range.
    #[error("invalid option `{name}` = {value}: must be {allowed}")]
    InvalidOption {
        /// The option, e.g. `rtol` or `jacobian.max_age`.
        name: &'static str,
        /// Its value (a count or a length as a number).
        value: f64,
        /// The allowed range.
        allowed: &'static str,
    },
    /// The SDIRK engine was given a tableau that is not stiffly accurate (it takes
    /// `y_{n+1}` as the last stage, so the last row of `A` must equal `b`).
    #[error(
        "tableau `{tableau}` is not stiffly accurate: the SDIRK engine takes y_(n+1) as the last \
         stage, so the last row of A must equal b"
    )]
    TableauNotStifflyAccurate {
        /// The tableau's name.
        tableau: &'static str,
    },
    /// The initial state has the wrong length or is not finite.
    #[error("invalid initial state: {reason} (component {index})")]
    InvalidInitialState {
        /// The offending component (for a wrong length: the length given).
        index: usize,
        /// What is wrong.
        reason: &'static str,
    },
    /// The step size fell below the floor `h_min` (or below round-off relative to `t`).
    /// `last_refusal` is the state refusal of the latest failed attempt, when the steps were
    /// being shrunk because the right-hand side refused the trial states (e.g. a porosity
    /// leaving (0, 1)): then it is the reason.
    #[error("step size {h:e} below the floor {h_min:e} at t = {t}{}", match last_refusal {
        Some(r) => format!(" while the right-hand side kept refusing the state: {r}"),
        None => String::new(),
    })]
    StepSizeTooSmall {
        /// Time of the accepted state the step started from.
        t: f64,
        /// The step size that would have been attempted.
        h: f64,
        /// The floor, `max(min_step, 16 ε |t|)`.
        h_min: f64,
        /// The refusal of the latest refused attempt of the step, if any.
        last_refusal: Option<StateRefused>,
    },
    /// Newton's iteration failed repeatedly, even with a fresh Jacobian and smaller steps.
    #[error("Newton iteration failed {failures} times in a row at t = {t} (last step h = {h:e})")]
    NewtonFailure {
        /// Time of the accepted state the step started from.
        t: f64,
        /// The step size of the last attempt.
        h: f64,
        /// Failed attempts in a row.
        failures: usize,
    },
    /// The state or the right-hand side became NaN or infinite.
    #[error("non-finite value in component {index} at t = {t}")]
    NonFinite {
        /// Time of the accepted state the step started from.
        t: f64,
        /// The first non-finite component.
        index: usize,
    },
    /// The right-hand side refused every retried state.
    #[error(
        "the right-hand side refused the state {refusals} times in a row at t = {t}: {refusal}"
    )]
    PersistentRefusal {
        /// Time of the accepted state the step started from.
        t: f64,
        /// Refused attempts in a row.
        refusals: usize,
        /// The last refusal.
        refusal: StateRefused,
    },
    /// The step budget ran out before the end time.
    #[error("step budget of {max_steps} steps exhausted at t = {t}")]
    TooManySteps {
        /// Time reached.
        t: f64,
        /// The budget, `Options::max_steps` (step attempts).
        max_steps: usize,
    },
    /// Dense output requested into a slice whose length is not the system dimension.
    #[error("dense output into a slice of length {found}: the system has dimension {expected}")]
    DenseOutputLength {
        /// The system dimension.
        expected: usize,
        /// The length of the slice given.
        found: usize,
    },
    /// Dense output requested outside the last step.
    #[error("dense output at t = {t} requested outside the last step [{t_start}, {t_end}]")]
    OutsideStep {
        /// The time requested.
        t: f64,
        /// Start of the last step.
        t_start: f64,
        /// End of the last step.
        t_end: f64,
    },
    /// The iteration matrix could not be factorised even after shrinking the step.
    #[error("linear algebra failure at t = {t}: {source}")]
    Linalg {
        /// Time of the accepted state the step started from.
        t: f64,
        /// The failure.
        source: LinalgError,
    },
    /// The right-hand side refused a state of an accepted trajectory when it was evaluated
    /// again (to linearise a cycle for shooting).
    #[error("the right-hand side refused the state of the computed cycle at t = {t}: {refusal}")]
    TrajectoryRefused {
        /// Time of the refused state.
        t: f64,
        /// The refusal.
        refusal: StateRefused,
    },
    /// The wall-clock budget (`Options::wall_clock`, or the cycle runner's) ran out.
    #[error("wall-clock budget of {seconds} s exhausted at t = {t}")]
    WallClock {
        /// Time reached.
        t: f64,
        /// The budget.
        seconds: f64,
    },
    /// The run was cancelled (`Options::cancel`, raised by another thread).
    #[error("cancelled at t = {t}")]
    Cancelled {
        /// Time reached.
        t: f64,
    },
    /// The problem's structure or mass matrix is inconsistent.
    #[error(transparent)]
    Structure(#[from] StructureError),
}

impl SolverError {
    /// The time the integration had reached when it stopped (`None` for an error raised
    /// before it started or about a request rather than a step).
    pub fn time(&self) -> Option<f64> {
        match self {
            Self::StepSizeTooSmall { t, .. }
            | Self::NewtonFailure { t, .. }
            | Self::NonFinite { t, .. }
            | Self::PersistentRefusal { t, .. }
            | Self::TooManySteps { t, .. }
            | Self::Linalg { t, .. }
            | Self::TrajectoryRefused { t, .. }
            | Self::WallClock { t, .. }
            | Self::Cancelled { t } => Some(*t),
            Self::InvalidOption { .. }
            | Self::TableauNotStifflyAccurate { .. }
            | Self::InvalidInitialState { .. }
            | Self::DenseOutputLength { .. }
            | Self::OutsideStep { .. }
            | Self::Structure(_) => None,
        }
    }
}

/// `Err(InvalidOption { name, value, allowed })`, the answer of every options check.
pub(crate) fn invalid<T>(
    name: &'static str,
    value: f64,
    allowed: &'static str,
) -> Result<T, SolverError> {
    Err(SolverError::InvalidOption {
        name,
        value,
        allowed,
    })
}
