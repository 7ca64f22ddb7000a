//! Continuation in the amplitude: the periodic state at an amplitude A that a start from rest
//! cannot reach.
//!
//! Started from rest at full amplitude, the first compression is harsher than the periodic
//! regime (linear poroelasticity: piston strain 0.949 A √(π/T) in the first cycle against
//! (½ + 0.707 √(π/T)) A periodic), so at large A and short T the porosity at the piston can
//! reach 0 during the first compression although a periodic state with φ > 0 everywhere
//! exists. Shooting (`mol_time::periodic::shoot`) from rest meets the same first compression.
//! The continuation avoids it: it solves for the periodic state at an amplitude a start from
//! rest reaches, then steps the amplitude up, each time shooting from the periodic state just
//! found,
//!
//! ```text
//!     A_{k+1} = min(A, A_k (1 + s_k)),
//! ```
//!
//! where the start `z_{k+1}^{(0)}` is the secant predictor
//! `z_k + (A_{k+1} − A_k)/(A_k − A_{k−1}) (z_k − z_{k−1})` once two states are known (the
//! periodic state bends steeply near the largest amplitude, where the plain previous state
//! starts a transient that closes the pores), and `z_k` before. The relative step `s` is grown by [`GROWTH`] after a success and halved (down to
//! `min_step`) after a failure, the previous state kept. It ends at the target, or when a step
//! of `min_step` fails: the largest amplitude solved is then known to that relative
//! resolution, the
//! amplitude beyond which the continuation cannot follow the periodic state (its piston
//! porosity approaches 0). The periodic state of one amplitude is a valid start for another:
//! both are taken at a cycle boundary, where a = 0 and the integrated state's shift
//! (`super::shifted`) is the same, and the invariants of the shooting keep their values.

use super::run::{run_from, RunResult};
use super::settings::RunSettings;
use super::PeriodicMethod;
use crate::constitutive::{Constitutive, Elasticity, Permeability};
use crate::{Parameters, PoroError};
use mol_time::cycles::CycleStop;
use mol_time::SolverError;
use std::time::Instant;

/// Factor on the relative step after a successful step.
pub const GROWTH: f64 = 1.5;

/// Settings of [`continue_in_amplitude`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContinuationSettings {
    /// The first amplitude, solved from rest (halved, up to [`Self::max_halvings`] times,
    /// while a start from rest fails there).
    pub first: f64,
    /// The first relative step `s_0`. Default 0.25.
    pub initial_step: f64,
    /// The largest relative step. Default 0.5.
    pub max_step: f64,
    /// The smallest relative step: below it the continuation stops, and the largest
    /// amplitude solved is known to this relative resolution. Default 0.01.
    pub min_step: f64,
    /// Halvings of the first amplitude at most. Default 8.
    pub max_halvings: usize,
}

impl ContinuationSettings {
    /// The defaults, starting from rest at amplitude `first`.
    pub fn starting_at(first: f64) -> Self {
        Self {
            first,
            initial_step: 0.25,
            max_step: 0.5,
            min_step: 0.01,
            max_halvings: 8,
        }
    }

    fn check(&self) -> Result<(), PoroError> {
        let invalid = |name, value, allowed| PoroError::InvalidSetting {
            name,
            value,
            allowed,
        };
        if !(self.min_step > 0.0 && self.min_step <= self.initial_step) {
            return Err(invalid(
                "continuation min_step",
                self.min_step,
                "(0, initial_step]",
            ));
        }
        if !(self.initial_step <= self.max_step && self.max_step.is_finite()) {
            return Err(invalid(
                "continuation max_step",
                self.max_step,
                "[initial_step, inf)",
            ));
        }
        if !(self.first > 0.0) {
            return Err(invalid(
                "continuation first amplitude",
                self.first,
                "(0, A]",
            ));
        }
        Ok(())
    }
}

/// One amplitude the continuation tried.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContinuationStep {
    /// The amplitude.
    pub amplitude: f64,
    /// The lowest piston porosity of the periodic cycle found (`None`: no periodic state was
    /// found from this start).
    pub phi_min: Option<f64>,
}

/// What [`continue_in_amplitude`] found.
#[derive(Debug, Clone)]
pub struct Continuation {
    /// Every amplitude tried, in order.
    pub steps: Vec<ContinuationStep>,
    /// The largest amplitude solved (the target when it was reached).
    pub reached: f64,
    /// The run at [`Self::reached`]: its periodic cycle, extremes and statistics; its
    /// `cycles` and `periodic` count the final solve only.
    pub result: RunResult,
    /// Cycles integrated over all steps (failed ones included).
    pub period_integrations: usize,
    /// The last failed amplitude above `reached` (`None` when the target was reached).
    pub failed_above: Option<f64>,
}

impl Continuation {
    /// Whether the target amplitude was reached.
    pub fn reached_target(&self) -> bool {
        self.failed_above.is_none()
    }
}

/// Whether `error` says that the integration broke down at these parameters (the porosity
/// leaving (0, 1), the diffusivity its positive range, or the step size or Newton collapsing
/// as it does so) rather than that the input or the budget is wrong.
pub fn is_breakdown(error: &PoroError) -> bool {
    match error {
        PoroError::PorosityOutOfDomain { .. }
        | PoroError::VolumeRatioOutOfDomain { .. }
        | PoroError::NonPositiveDiffusivity { .. } => true,
        PoroError::Integration(e) => matches!(
            e,
            SolverError::StepSizeTooSmall { .. }
                | SolverError::NewtonFailure { .. }
                | SolverError::NonFinite { .. }
                | SolverError::PersistentRefusal { .. }
        ),
        _ => false,
    }
}

/// The periodic state at amplitude `target` (with the φ0, period and numerics of
/// `settings`, by shooting), reached by continuation from `cont.first` (module
/// documentation). A breakdown at a step is a failed step; any other error ends the
/// continuation. The wall-clock budget `settings.max_seconds` covers all steps.
pub fn continue_in_amplitude<E, K>(
    constitutive: Constitutive<E, K>,
    settings: &RunSettings,
    target: f64,
    cont: &ContinuationSettings,
) -> Result<Continuation, PoroError>
where
    E: Elasticity + Clone,
    K: Permeability + Clone,
{
    cont.check()?;
    let tolerance = match settings.stop {
        CycleStop::Periodic { tolerance, .. } => tolerance,
        CycleStop::Fixed(cycles) => return Err(PoroError::ShootingWithFixedCycles { cycles }),
    };
    let started = Instant::now();
    let (phi0, period) = (settings.parameters.phi0(), settings.parameters.period());
    // Validates the target as an amplitude of this φ0.
    Parameters::new(phi0, target, period)?;
    let mut steps = Vec::new();
    let mut integrations = 0;
    let solve = |amplitude: f64, initial: Option<&[f64]>, integrations: &mut usize| {
        let parameters = Parameters::new(phi0, amplitude, period)?;
        let step_settings = RunSettings {
            parameters,
            periodic: PeriodicMethod::Shooting,
            max_seconds: settings
                .max_seconds
                .map(|s| s - started.elapsed().as_secs_f64()),
            ..settings.clone()
        };
        if step_settings.max_seconds.is_some_and(|s| !(s > 0.0)) {
            return Err(PoroError::Integration(SolverError::WallClock {
                t: 0.0,
                seconds: settings.max_seconds.unwrap_or(0.0),
            }));
        }
        match run_from(
            constitutive.clone(),
            parameters.loading(),
            &step_settings,
            initial,
        ) {
            Ok(r) => {
                *integrations += r.periodic.period_integrations;
                if r.converged {
                    Ok(Some(r))
                } else {
                    Ok(None)
                }
            }
            Err(e) if is_breakdown(&e) => Ok(None),
            Err(e) => Err(e),
        }
    };
    let phi_min = |r: &RunResult| {
        r.samples
            .iter()
            .map(|s| s.piston.phi)
            .fold(f64::INFINITY, f64::min)
    };

    // The first amplitude, from rest.
    let mut amplitude = cont.first.min(target);
    let mut halvings = 0;
    let mut current = loop {
        match solve(amplitude, None, &mut integrations)? {
            Some(r) => {
                steps.push(ContinuationStep {
                    amplitude,
                    phi_min: Some(phi_min(&r)),
                });
                break r;
            }
            None => {
                steps.push(ContinuationStep {
                    amplitude,
                    phi_min: None,
                });
                if halvings == cont.max_halvings {
                    return Err(PoroError::NotConverged {
                        what: "continuation in the amplitude: a periodic state from rest",
                        tolerance,
                        limit: cont.max_halvings,
                        unit: "halvings of the first amplitude",
                    });
                }
                halvings += 1;
                amplitude *= 0.5;
            }
        }
    };
    let mut reached = amplitude;
    let mut previous: Option<(f64, Vec<f64>)> = None;
    let mut step = cont.initial_step;
    let mut failed_above = None;
    while reached < target {
        let next = (reached * (1.0 + step)).min(target);
        let guess = match &previous {
            Some((a_prev, z_prev)) => {
                let f = (next - reached) / (reached - a_prev);
                current
                    .start_state
                    .iter()
                    .zip(z_prev)
                    .map(|(z, zp)| z + f * (z - zp))
                    .collect()
            }
            None => current.start_state.clone(),
        };
        match solve(next, Some(&guess), &mut integrations)? {
            Some(r) => {
                previous = Some((reached, std::mem::take(&mut current.start_state)));
                steps.push(ContinuationStep {
                    amplitude: next,
                    phi_min: Some(phi_min(&r)),
                });
                reached = next;
                current = r;
                failed_above = None;
                step = (step * GROWTH).min(cont.max_step);
            }
            None => {
                steps.push(ContinuationStep {
                    amplitude: next,
                    phi_min: None,
                });
                failed_above = Some(next);
                if step <= cont.min_step {
                    break;
                }
                step = (step * 0.5).max(cont.min_step);
            }
        }
    }
    Ok(Continuation {
        steps,
        reached,
        result: current,
        period_integrations: integrations,
        failed_above,
    })
}
