//! A second integrator's opinion on a breakdown the first one cannot explain.
//!
//! When the layer at the piston is well resolved and the step size still collapses without a
//! refused state (or Newton fails), [`failure_advice`] can only say that the
//! pores most likely close: as φ(a) → 0 the diffusivity degenerates, the layer steepens without bound
//! and the error test rejects every step before any iterate crosses φ = 0. That is what SDIRK
//! does on the stability map (`docs/stability.md`): its stage predictors stay on the positive
//! side, while BDF's polynomial predictor (and Radau IIA's collocation extrapolation) steps past
//! the closure, and the model refuses the state, naming the porosity. On all ten such cases
//! of the map BDF and Radau IIA fail at the same time as SDIRK to nine digits, refusing
//! φ ≈ −1e-14.
//!
//! [`explain_failure`] therefore reruns such a failure under the same settings with a second
//! integrator (BDF, or Radau IIA when the first was BDF), within the wall-clock budget that is
//! left, and says what the rerun found:
//! - it refused a state: its own advice (pores close, solid vanishes, layer stretched), now
//!   confirmed, with the refused porosity and its time;
//! - it succeeded: the breakdown belongs to the first integrator, and the change is to use the
//!   second;
//! - anything else (its own unexplained breakdown, the budget): the first advice, unchanged.
//!
//! Every other failure gets [`failure_advice`] without a rerun.
//!
//! A run that completes can still mean nothing physically: [`warnings`] checks its outputs
//! against the admissible range of the laws and the regime of the linearised formulation.

mod advice;
pub mod warnings;

pub use advice::{
    failure_advice, not_periodic_advice, unexplained_breakdown, well_resolved_breakdown,
    WELL_RESOLVED_LAYER_POINTS,
};

use crate::constitutive::{Constitutive, Elasticity, Permeability};
use crate::simulation::{run, RunSettings};
use crate::{Loading, PoroError};
use mol_time::Method;

/// The integrator that gives the second opinion on a failure of `method`, and its name.
fn second_integrator(method: &Method) -> (Method, &'static str) {
    match method {
        Method::Bdf(_) => (Method::Radau5(Default::default()), "radau5"),
        _ => (Method::Bdf(Default::default()), "bdf"),
    }
}

/// `error` (which ended the run of `settings` with `loading`) and what to change, in one
/// message: `"{error}; {advice}"`, or the error alone when there is no advice. An unexplained
/// breakdown of a well-resolved layer ([`unexplained_breakdown`]) is rerun
/// with a second integrator first (module documentation); `seconds_left` bounds that rerun (`None`:
/// no bound; zero or less: no rerun).
pub fn explain_failure<E, K, L>(
    constitutive: Constitutive<E, K>,
    loading: L,
    settings: &RunSettings,
    error: &PoroError,
    seconds_left: Option<f64>,
) -> String
where
    E: Elasticity,
    K: Permeability,
    L: Loading + Clone,
{
    let joined = |advice: String| {
        if advice.is_empty() {
            error.to_string()
        } else {
            format!("{error}; {advice}")
        }
    };
    let first_advice = failure_advice(settings, error);
    let Some(time) = unexplained_breakdown(settings, error) else {
        return joined(first_advice);
    };
    if seconds_left.is_some_and(|s| !(s > 0.0)) {
        return joined(first_advice);
    }
    let (method, name) = second_integrator(&settings.method);
    let rerun = RunSettings {
        method,
        max_seconds: seconds_left,
        ..settings.clone()
    };
    let breakdown = well_resolved_breakdown(settings, time);
    match run(constitutive, loading, &rerun) {
        Ok(_) => joined(format!(
            "{breakdown}, but the {name} integrator completes the same run: use integrator = \
             {name}"
        )),
        Err(second) if refused(&second) => {
            let advice = failure_advice(&rerun, &second);
            joined(format!(
                "{breakdown}; the {name} integrator, rerun with the same settings, refuses the \
                 state there: {advice}"
            ))
        }
        Err(_) => joined(first_advice),
    }
}

/// Whether `error` ends in a refused state (the advice then names the porosity).
fn refused(error: &PoroError) -> bool {
    use mol_time::SolverError::{PersistentRefusal, StepSizeTooSmall};
    matches!(
        error,
        PoroError::Integration(
            StepSizeTooSmall {
                last_refusal: Some(_),
                ..
            } | PersistentRefusal { .. }
        )
    )
}
