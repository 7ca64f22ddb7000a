//! Periodically forced problems, integrated cycle by cycle until the periodic regime.
//!
//! For a system forced with period `T`, cycle `c` covers `[t0 + cT, t0 + (c+1)T]`. The state is
//! sampled (by dense output, never by forcing steps) at fixed phases `θ_k ∈ [0, 1]` of every
//! cycle, and the cycle-to-cycle difference
//!
//! ```text
//!     δ_c = sqrt( mean_{k, i} ((y_i(θ_k, c) − y_i(θ_k, c−1)) / y_i(θ_k, c−1))² )
//! ```
//!
//! (the RMS relative difference between a state at `t` and at `t + T`; Fiori, Pramanik &
//! MacMinn, appendix C) is compared with a tolerance. Only two cycles of samples are kept, so
//! memory does not grow with the number of cycles. A user-supplied measure can replace the
//! plain relative difference (e.g. to compare derived fields instead of the raw state).
//!
//! **Noise floor.** An adaptive integrator's step sequence may differ from cycle to cycle, so
//! `δ_c` need not fall below the level of the local error the tolerances allow (measured in
//! `docs/stability.md`, "Noise floor"). A transient decays geometrically, `δ_c ≈ δ_{c−1} e^{−λT}`, so `δ` never fails to fall
//! over [`NOISE_WINDOW`] cycles while a transient remains; noise does. The run therefore also
//! stops when the last [`NOISE_WINDOW`] + 1 differences all lie below
//! [`NOISE_FACTOR`] × tolerance and the last is not below the one [`NOISE_WINDOW`] cycles
//! earlier: `converged` and `noise_floor` are then both set, so callers can report that the
//! periodic state is known only to the integrator's cycle-to-cycle noise.
//!
//! **Wall-clock budget.** [`run_cycles_within`] also takes an optional [`WallClock`] budget,
//! checked before every output phase; when it has run out the run ends with
//! [`SolverError::WallClock`], naming the time reached. Within a phase interval the stepper's
//! own budget bounds the run: `Options::wall_clock` (checked before every step attempt) and
//! `Options::max_steps`.

use crate::error::invalid;
use crate::{SolverError, Stepper, WallClock};
use mol_core::metrics::rms_relative;
use mol_core::OdeSystem;

/// Cycles over which a difference that stopped falling counts as the noise floor.
pub const NOISE_WINDOW: usize = 5;
/// Largest multiple of the periodic tolerance accepted as the noise floor.
pub const NOISE_FACTOR: f64 = 10.0;

/// Whether `history` (cycle-to-cycle differences, oldest first) ends at a noise floor below
/// `NOISE_FACTOR · tolerance` (module documentation).
pub fn at_noise_floor(history: &[f64], tolerance: f64) -> bool {
    if history.len() <= NOISE_WINDOW {
        return false;
    }
    let recent = &history[history.len() - NOISE_WINDOW - 1..];
    recent.iter().all(|&d| d < NOISE_FACTOR * tolerance) && recent[NOISE_WINDOW] >= recent[0]
}

/// When to stop integrating cycles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CycleStop {
    /// Exactly this many cycles.
    Fixed(usize),
    /// Until `δ_c < tolerance` (or the noise floor), at most `max_cycles`.
    Periodic {
        /// The periodic tolerance on `δ_c`.
        tolerance: f64,
        /// The cycle budget.
        max_cycles: usize,
    },
}

/// What [`run_cycles`] reports.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleReport {
    /// Number of cycles integrated.
    pub cycles: usize,
    /// `δ_c` of the last cycle (`NaN` after a single cycle: nothing to compare with).
    pub periodic_rms: f64,
    /// `δ_c` of every cycle from the second on.
    pub history: Vec<f64>,
    /// Whether the periodic criterion was met (always `false` for [`CycleStop::Fixed`]).
    pub converged: bool,
    /// Whether it was met at the integrator's noise floor rather than below the tolerance
    /// (see the module documentation); implies `converged`.
    pub noise_floor: bool,
    /// Times of the samples of the last cycle.
    pub times: Vec<f64>,
    /// States at those times.
    pub states: Vec<Vec<f64>>,
}

/// RMS relative difference between two lists of states (see the module documentation):
/// [`mol_core::metrics::rms_relative`] of the concatenated states, components whose reference
/// is zero compared absolutely. Lists that cannot be compared (different lengths, no value, a
/// value that is not finite) are infinitely far apart: never periodic.
pub fn rms_relative_difference(current: &[Vec<f64>], previous: &[Vec<f64>]) -> f64 {
    let flatten = |states: &[Vec<f64>]| states.iter().flatten().copied().collect::<Vec<f64>>();
    rms_relative(&flatten(current), &flatten(previous)).unwrap_or(f64::INFINITY)
}

/// Integrates cycle after cycle from the stepper's current time, sampling at `phases`
/// (fractions of the period in `[0, 1]`, increasing) and stopping by `stop`. `measure` gives the
/// cycle-to-cycle difference of two sample lists ([`rms_relative_difference`] by default).
pub fn run_cycles<St, S, M>(
    stepper: &mut St,
    sys: &S,
    period: f64,
    phases: &[f64],
    stop: CycleStop,
    measure: M,
) -> Result<CycleReport, SolverError>
where
    St: Stepper,
    S: OdeSystem + ?Sized,
    M: Fn(&[Vec<f64>], &[Vec<f64>]) -> f64,
{
    run_cycles_within(stepper, sys, period, phases, stop, measure, None)
}

/// [`run_cycles`] with an optional wall-clock budget, checked before every output phase.
pub fn run_cycles_within<St, S, M>(
    stepper: &mut St,
    sys: &S,
    period: f64,
    phases: &[f64],
    stop: CycleStop,
    measure: M,
    budget: Option<WallClock>,
) -> Result<CycleReport, SolverError>
where
    St: Stepper,
    S: OdeSystem + ?Sized,
    M: Fn(&[Vec<f64>], &[Vec<f64>]) -> f64,
{
    if !(period > 0.0 && period.is_finite()) {
        return invalid("period", period, "finite and > 0");
    }
    if phases.is_empty() {
        return invalid("phases", 0.0, "at least one phase in [0, 1]");
    }
    if let Some(&bad) = phases.iter().find(|&&p| !(0.0..=1.0).contains(&p)) {
        return invalid("phase", bad, "in [0, 1]");
    }
    if phases.windows(2).any(|w| w[1] < w[0]) {
        return invalid("phases", f64::NAN, "increasing");
    }
    let (max_cycles, tolerance) = match stop {
        CycleStop::Fixed(n) => (n, None),
        CycleStop::Periodic {
            tolerance,
            max_cycles,
        } => (max_cycles, Some(tolerance)),
    };
    if max_cycles == 0 {
        return invalid("cycles", 0.0, ">= 1");
    }
    let n = stepper.y().len();
    let t0 = stepper.t();
    let mut previous: Vec<Vec<f64>> = Vec::new();
    let mut current: Vec<Vec<f64>> = vec![vec![0.0; n]; phases.len()];
    let mut times = vec![0.0; phases.len()];
    let mut history = Vec::new();
    let mut converged = false;
    let mut noise_floor = false;
    let mut cycles = 0;
    while cycles < max_cycles {
        let start = t0 + cycles as f64 * period;
        let end = t0 + (cycles + 1) as f64 * period;
        for (k, &phase) in phases.iter().enumerate() {
            // The last phase of a cycle is computed from the cycle's own start so that
            // t = end exactly at phase 1.
            let t = if phase == 1.0 {
                end
            } else {
                start + phase * period
            };
            times[k] = t;
            if let Some(b) = &budget {
                b.check(stepper.t())?;
            }
            while stepper.t() < t {
                stepper.step(sys, end)?;
            }
            if t == stepper.t() {
                current[k].copy_from_slice(stepper.y());
            } else {
                stepper.interpolate(t, &mut current[k])?;
            }
        }
        while stepper.t() < end {
            stepper.step(sys, end)?;
        }
        cycles += 1;
        if cycles > 1 {
            let delta = measure(&current, &previous);
            history.push(delta);
            if let Some(tol) = tolerance {
                if delta < tol {
                    converged = true;
                    break;
                }
                if at_noise_floor(&history, tol) {
                    converged = true;
                    noise_floor = true;
                    break;
                }
            }
        }
        std::mem::swap(&mut previous, &mut current);
        if current.is_empty() {
            current = vec![vec![0.0; n]; phases.len()];
        }
    }
    // After the loop `current` holds the last cycle unless it was swapped away.
    let states = if converged { current } else { previous };
    Ok(CycleReport {
        cycles,
        periodic_rms: history.last().copied().unwrap_or(f64::NAN),
        history,
        converged,
        noise_floor,
        times,
        states,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_decaying_transient_is_never_a_noise_floor() {
        // δ_c = e^{−λTc}: the slowest decay of the stability map, T = 1e-4π (per-cycle factor
        // e^{−π²T} = 0.9969), falls by 1.5 % over the window, still a decrease.
        let slow: Vec<f64> = (0..2000)
            .map(|c| 1e-7 * (-std::f64::consts::PI.powi(3) * 1e-4 * c as f64).exp())
            .collect();
        for end in NOISE_WINDOW + 1..=slow.len() {
            assert!(!at_noise_floor(&slow[..end], 1e-8), "cycle {end}");
        }
    }

    #[test]
    fn a_stalled_difference_below_ten_tolerances_is_a_noise_floor() {
        // A difference fluctuating about 3e-8 at tolerance 1e-8.
        let noise = [3.1e-8, 2.9e-8, 3.0e-8, 3.2e-8, 2.8e-8, 3.1e-8];
        assert!(at_noise_floor(&noise, 1e-8));
        // Too few cycles to tell, or above 10 × tolerance: not accepted.
        assert!(!at_noise_floor(&noise[1..], 1e-8));
        assert!(!at_noise_floor(&noise, 2e-9));
        // Still falling over the window (last below first): not a floor.
        let falling = [3.1e-8, 3.3e-8, 3.0e-8, 3.2e-8, 2.8e-8, 3.0e-8];
        assert!(!at_noise_floor(&falling, 1e-8));
    }
}
