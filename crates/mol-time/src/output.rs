//! Driving a [`Stepper`] to an end time: the solution at requested output times from dense
//! output (the steps are never forced onto them), optionally every accepted step, and an
//! observer called after each accepted step that may stop the integration.

use crate::error::invalid;
use crate::{SolverError, Stats, Stepper};
use mol_core::OdeSystem;
use std::ops::ControlFlow;

/// What to record while integrating.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct OutputSpec {
    /// Output times, increasing, inside `[t0, t_end]`; evaluated by dense output.
    pub times: Vec<f64>,
    /// Also record the state after every accepted step (default `false`).
    pub every_step: bool,
}

impl OutputSpec {
    /// Output at the given times only.
    pub fn at(times: Vec<f64>) -> Self {
        Self {
            times,
            every_step: false,
        }
    }
}

/// Recorded states.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Solution {
    /// Times of the recorded states (output times, merged with steps if requested).
    pub t: Vec<f64>,
    /// States, one vector per time.
    pub y: Vec<Vec<f64>>,
    /// Statistics at the end of the integration.
    pub stats: Stats,
}

/// Integrates to `t_end`, recording `spec`, calling `observer` after every accepted step.
/// The observer returning `ControlFlow::Break(())` ends the integration early (the solution then
/// holds what was recorded so far).
pub fn integrate<St, S, O>(
    stepper: &mut St,
    sys: &S,
    t_end: f64,
    spec: &OutputSpec,
    mut observer: O,
) -> Result<Solution, SolverError>
where
    St: Stepper,
    S: OdeSystem + ?Sized,
    O: FnMut(&St) -> ControlFlow<()>,
{
    let t0 = stepper.t();
    if !(t_end > t0) {
        return invalid("t_end", t_end, "greater than the initial time");
    }
    if let Some(&bad) = spec
        .times
        .iter()
        .find(|&&t| !(t >= t0 && t <= t_end) || t.is_nan())
    {
        return invalid("output time", bad, "inside [t0, t_end]");
    }
    if spec.times.windows(2).any(|w| w[1] < w[0]) {
        return invalid("output times", f64::NAN, "sorted in increasing order");
    }
    let n = stepper.y().len();
    let mut solution = Solution::default();
    let mut next = 0;
    while next < spec.times.len() && spec.times[next] <= t0 {
        solution.t.push(spec.times[next]);
        solution.y.push(stepper.y().to_vec());
        next += 1;
    }
    while stepper.t() < t_end {
        stepper.step(sys, t_end)?;
        while next < spec.times.len() && spec.times[next] <= stepper.t() {
            let mut y = vec![0.0; n];
            stepper.interpolate(spec.times[next], &mut y)?;
            solution.t.push(spec.times[next]);
            solution.y.push(y);
            next += 1;
        }
        if spec.every_step {
            solution.t.push(stepper.t());
            solution.y.push(stepper.y().to_vec());
        }
        if observer(stepper).is_break() {
            break;
        }
    }
    solution.stats = *stepper.stats();
    Ok(solution)
}

/// [`integrate`] without an observer.
pub fn solve<St, S>(
    stepper: &mut St,
    sys: &S,
    t_end: f64,
    spec: &OutputSpec,
) -> Result<Solution, SolverError>
where
    St: Stepper,
    S: OdeSystem + ?Sized,
{
    integrate(stepper, sys, t_end, spec, |_| ControlFlow::Continue(()))
}
