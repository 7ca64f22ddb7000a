//! What to change after a run failed, from the physics of the failure (`docs/stability.md`).
//!
//! A refused porosity φ ≤ 0 means the pores close at the piston: started from rest, during the
//! first compression (which is harsher than the periodic regime, so a periodic state may still
//! exist: ramp the amplitude up), or later (reduce A or lengthen T); φ ≥ 1 means the solid fraction vanishes there; a refused porosity
//! in (φ0, 1) means the layer is stretched beyond where the law's diffusivity is positive. A
//! step-size or Newton failure without a refused state points at the piston boundary layer, of
//! width ~√T: the advice says how many grid points resolve it and which resolution gives
//! [`MIN_LAYER_POINTS`]; with at least [`WELL_RESOLVED_LAYER_POINTS`] points the failure is
//! not blamed on resolution ([`unexplained_breakdown`]), and [`super::explain_failure`] asks a
//! second integrator.

use crate::defaults::{
    boundary_layer_width, points_in_layer, resolution_for_layer, MIN_LAYER_POINTS,
};
use crate::simulation::{Formulation, RunSettings};
use crate::PoroError;
use mol_time::SolverError;

/// Grid points within `√T` of the piston from which a step-size or Newton failure is not
/// blamed on resolution (four times [`MIN_LAYER_POINTS`]; the default Chebyshev degree puts 17
/// there at T = 1e-4π, the default finite volumes hundreds): on the stability map every such
/// failure is at parameters where the pores close at the piston (`docs/stability.md`).
pub const WELL_RESOLVED_LAYER_POINTS: usize = 4 * MIN_LAYER_POINTS;

/// The time at which a step-size, Newton or finiteness failure happened.
fn failure_time(error: &SolverError) -> f64 {
    match *error {
        SolverError::StepSizeTooSmall { t, .. }
        | SolverError::NewtonFailure { t, .. }
        | SolverError::NonFinite { t, .. } => t,
        _ => f64::NAN,
    }
}

/// The time of a breakdown that resolution does not explain: a step-size collapse without a
/// refused state, a Newton or finiteness failure, with at least
/// [`WELL_RESOLVED_LAYER_POINTS`] nodes in the piston layer (`None` for every other error).
/// [`super::explain_failure`] asks a second integrator about such a failure.
pub fn unexplained_breakdown(settings: &RunSettings, error: &PoroError) -> Option<f64> {
    let PoroError::Integration(solver) = error else {
        return None;
    };
    let unrefused = matches!(
        solver,
        SolverError::StepSizeTooSmall {
            last_refusal: None,
            ..
        } | SolverError::NewtonFailure { .. }
            | SolverError::NonFinite { .. }
    );
    let points = points_in_layer(&settings.grid, settings.parameters.period()).unwrap_or(0);
    (unrefused && points >= WELL_RESOLVED_LAYER_POINTS).then(|| failure_time(solver))
}

/// The first half of the advice on an [`unexplained_breakdown`] at `time`: that the layer is
/// resolved, so a finer grid will not help, and when the solution broke down.
pub fn well_resolved_breakdown(settings: &RunSettings, time: f64) -> String {
    let t = settings.parameters.period();
    format!(
        "boundary layer of width ~√T = {:.3} is resolved by {} points, so a finer grid will not \
         help: the solution breaks down at t = {time:.4e} (cycle {:.2}) without a refused state",
        boundary_layer_width(t),
        points_in_layer(&settings.grid, t).unwrap_or(0),
        time / t
    )
}

/// What to change after `error` ended the run of `settings`: one sentence naming the cause
/// and the change (empty when there is nothing to add to the error itself).
pub fn failure_advice(settings: &RunSettings, error: &PoroError) -> String {
    let p = &settings.parameters;
    let (phi0, a, t) = (p.phi0(), p.amplitude(), p.period());
    let solver = match error {
        PoroError::Integration(e) => e,
        _ => return String::new(),
    };
    let refused = match solver {
        SolverError::StepSizeTooSmall {
            last_refusal: Some(r),
            t,
            ..
        } => Some((r.value, *t)),
        SolverError::PersistentRefusal { refusal, t, .. } => Some((refusal.value, *t)),
        _ => None,
    };
    if let Some((value, time)) = refused {
        let phi = match settings.formulation {
            Formulation::Lagrangian => 1.0 - (1.0 - phi0) / value,
            _ => value,
        };
        let when = format!("at t = {time:.4e} (cycle {:.2})", time / t);
        return if phi < phi0 {
            let closure = if time < t {
                format!(
                    "started from rest, the porosity at the piston reaches 0 during the first \
                     compression (φ = {phi:.3e} refused {when}): the pores close at the piston. \
                     A periodic state with φ > 0 may still exist at A = {a}, T = {t:.4e}, since \
                     the first compression is harsher than the periodic regime: ramp the \
                     amplitude up (ramp_cycles), or reduce A or lengthen T"
                )
            } else {
                format!(
                    "the porosity at the piston reaches 0 (φ = {phi:.3e} refused {when}): the \
                     pores close at the piston; reduce A or lengthen T"
                )
            };
            format!("{closure} (`poro limits` maps the amplitudes these laws admit)")
        } else if phi >= 1.0 {
            format!(
                "the solid fraction vanishes at the piston (φ = {phi} refused {when}): the model \
                 has no solution for A = {a} at T = {t:.4e} with these laws; reduce A or \
                 lengthen T"
            )
        } else {
            format!(
                "the layer at the piston is stretched to φ = {phi:.4} {when}, beyond where the \
                 diffusivity of these laws is positive: reduce A, lengthen T or use another \
                 elasticity law"
            )
        };
    }
    match solver {
        SolverError::StepSizeTooSmall { .. }
        | SolverError::NewtonFailure { .. }
        | SolverError::NonFinite { .. } => {
            let width = boundary_layer_width(t);
            let points = points_in_layer(&settings.grid, t).unwrap_or(0);
            if let Some(time) = unexplained_breakdown(settings, error) {
                return format!(
                    "{}, as the layer steepens; at A = {a} and T = {t:.4e} the pores most likely \
                     close at the piston: reduce A or lengthen T (another integrator may report \
                     the refused porosity)",
                    well_resolved_breakdown(settings, time)
                );
            }
            let n = resolution_for_layer(&settings.grid, t);
            format!(
                "boundary layer of width ~√T = {width:.3} is resolved by {points} points; \
                 use n ≥ {n} or the clustered finite-volume grid (if a finer grid fails at the \
                 same time, the solution itself breaks down there: the pores close at the piston)"
            )
        }
        SolverError::WallClock { t: time, seconds } => format!(
            "the wall-clock budget ({seconds} s) ran out at t = {time:.4e} (cycle {:.2}); raise \
             max-seconds, use a coarser resolution, or the periodic shooting method for a long \
             transient",
            time / t
        ),
        SolverError::TooManySteps { max_steps, .. } => format!(
            "the step budget ({max_steps} steps) ran out: the run needs more cycles than the \
             budget allows; raise the budget or use the periodic shooting method"
        ),
        _ => String::new(),
    }
}

/// What to change when a run to the periodic regime ran out of cycles: `cycles` integrated,
/// the last cycle-to-cycle RMS difference `rms` above `tolerance`.
pub fn not_periodic_advice(cycles: usize, rms: f64, tolerance: f64, period: f64) -> String {
    let decay = (-std::f64::consts::PI.powi(2) * period).exp();
    format!(
        "not periodic after {cycles} cycles (cycle-to-cycle RMS {rms:.2e} > {tolerance:.2e}): the \
         transient decays by about e^(-π²T) = {decay:.3e} per cycle; raise max_cycles, use the \
         periodic shooting method, or (if the RMS has stopped decreasing) loosen periodic_tol \
         to above the integrator's cycle-to-cycle noise"
    )
}
