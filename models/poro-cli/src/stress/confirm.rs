//! A second integrator's run of every case whose error says that the pores close.
//!
//! "The pores close at the piston" is a statement about the solution, not about the method:
//! the porosity φ(a, t) of the exact solution of the semi-discrete system reaches 0 at a time
//! t*, where the diffusivity degenerates and no integrator can continue. A method-specific
//! breakdown (a step-size collapse of one integrator's error test, a Newton failure) could be
//! misreported as one. So every such error of the map is rerun on the same grid with a
//! second integrator (Radau IIA after BDF, BDF after Radau IIA or SDIRK; column
//! `confirmation`): the closure is **confirmed** when the second run also ends where the pores
//! close, at a time t₂ with |t₂ − t₁| ≤ [`CLOSURE_TIME_TOL`] · t₁. Both integrators follow the
//! same trajectory to their tolerance, and they stop where φ crosses 0 (the model refuses the
//! state) or where the step size collapses just before it, so the two times agree to the
//! time-integration error of the crossing. An error that the second integrator does not
//! repeat (it runs to the end, or fails otherwise, or elsewhere) is **unverified**.

use super::case::{Budget, Class, Outcome};
use super::design::Case;
use crate::scenario::Integrator;
use poroelastic::simulation::Grid;
use poroelastic::PoroError;
use std::path::Path;

/// The agreement of two integrators' closure times, relative to the first: the crossing time
/// of φ = 0 moves by about the relative tolerance of the integration (`rtol` = 1e-8 by
/// default) over the porosity's relative rate of change there (measured on the map: at most
/// 6.5e-7, `docs/stability.md`).
pub const CLOSURE_TIME_TOL: f64 = 1e-5;

/// Where a typed error says that the pores close: when, and on which grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Closure {
    /// The time the integration stopped.
    pub t: f64,
    /// The grid it ran on.
    pub grid: Grid,
}

impl Closure {
    /// The closure of `error`, whose explanation is `message`, on `grid` (`None` unless the
    /// explanation says that the pores close and the error has a time).
    pub fn of(error: &PoroError, message: &str, grid: Grid) -> Option<Self> {
        let PoroError::Integration(solver) = error else {
            return None;
        };
        if !message.contains("the pores close") {
            return None;
        }
        solver.time().map(|t| Self { t, grid })
    }
}

/// How the second integrator's run ended.
#[derive(Debug, Clone)]
pub enum Rerun {
    /// It ran to the end.
    Completed,
    /// Its error says that the pores close.
    Closed(Closure),
    /// It ended otherwise (the message).
    Failed(String),
}

/// The integrator that gives the second opinion on a closure found by `integrator`.
pub fn second_integrator(integrator: Integrator) -> Integrator {
    match integrator {
        Integrator::Bdf => Integrator::Radau5,
        Integrator::Radau5 | Integrator::Sdirk => Integrator::Bdf,
    }
}

/// `outcome` with its closure (if any) rerun by the second integrator: `confirmation` names
/// what that run found, and a closure it does not repeat makes the case unverified.
pub fn confirm(mut outcome: Outcome, tables: &Path, budget: &Budget) -> Outcome {
    let Some(first) = outcome.closure.filter(|_| outcome.class == Class::Error) else {
        return outcome;
    };
    let case = Case {
        integrator: second_integrator(outcome.case.integrator),
        ..outcome.case.clone()
    };
    let second = if case.is_periodic() {
        super::case::rerun(&case, first.grid, budget)
    } else {
        super::history::rerun(&case, tables, first.grid, budget)
    };
    let name = case.integrator;
    match second {
        Rerun::Closed(second) => {
            let dt = (second.t - first.t).abs() / first.t;
            outcome.confirmation = format!(
                "{name}: the pores close at t = {:.6e} (relative difference {dt:.1e})",
                second.t
            );
            if !(dt <= CLOSURE_TIME_TOL) {
                outcome.class = Class::Unverified;
                outcome.message = format!(
                    "{}; {name} finds the closure at t = {:.6e}, {dt:.1e} relative from \
                     t = {:.6e} (tolerance {CLOSURE_TIME_TOL:e})",
                    outcome.message, second.t, first.t
                );
            }
        }
        Rerun::Failed(other) => {
            outcome.confirmation = format!("{name}: {other}");
            outcome.class = Class::Unverified;
            outcome.message = format!(
                "{}; not confirmed: {name} ends otherwise ({other})",
                outcome.message
            );
        }
        Rerun::Completed => {
            outcome.confirmation = format!("{name}: ran to the end");
            outcome.class = Class::Unverified;
            outcome.message = format!(
                "{}; not confirmed: {name} runs to the end on the same grid",
                outcome.message
            );
        }
    }
    outcome
}
