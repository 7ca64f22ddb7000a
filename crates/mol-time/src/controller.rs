//! Step-size controllers for one-step methods with an embedded error estimate of order `q`
//! (local error `O(h^{q+1})`).
//!
//! * [`StandardController`]: `h_new = h · min(fac_max, max(fac_min, safety · err^{−1/(q+1)}))`
//!   (Hairer, Nørsett & Wanner, *Solving ODEs I*, eq. II.4.13).
//! * Gustafsson's predictive controller (Gustafsson 1994; Hairer & Wanner, *Solving ODEs II*,
//!   eq. IV.8.25), used by RADAU5: after an accepted step that followed an accepted step,
//!
//!   ```text
//!       h_new = h · safety · err^{−1/(q+1)} · (h / h_old) · (err_old / err)^{1/(q+1)} ,
//!   ```
//!
//!   taking the smaller of this and the standard proposal; after a rejection the standard
//!   formula is used. It avoids the step-size oscillations of the standard controller on stiff
//!   problems.

use crate::error::invalid;
use crate::SolverError;

/// Which step-size controller drives a Runge–Kutta method's adaptive mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ControllerKind {
    /// The elementary controller `h·safety·err^{−1/(q+1)}`.
    Standard,
    /// Gustafsson's predictive controller, as in RADAU5; it damps the step-size oscillations
    /// the standard controller shows on stiff problems. The default.
    #[default]
    Predictive,
}

/// The step-size ratios every method uses: the safety factor and the clamps of its proposals,
/// and the ratios after failed attempts. Defaults: safety 0.9, `h_new/h ∈ [0.2, 8]`, 0.5 after
/// a Newton failure, 0.25 after a refused state; each method documents its own.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerSettings {
    /// Safety factor of the proposals, in `(0, 1]` (default 0.9).
    pub safety: f64,
    /// Smallest ratio `h_new / h` after a failed error test, in `(0, 1)` (default 0.2).
    pub fac_min: f64,
    /// Largest ratio `h_new / h`, finite and `> 1` (default 8, as in RADAU5).
    pub fac_max: f64,
    /// Ratio after a Newton failure that shrinks the step, in `(0, 1)` (default 0.5).
    pub newton_failure_factor: f64,
    /// Ratio after a state refused by the right-hand side, in `(0, 1)` (default 0.25).
    pub refusal_factor: f64,
}

impl Default for ControllerSettings {
    fn default() -> Self {
        Self {
            safety: 0.9,
            fac_min: 0.2,
            fac_max: 8.0,
            newton_failure_factor: 0.5,
            refusal_factor: 0.25,
        }
    }
}

impl ControllerSettings {
    /// Checks every field; the error names it as `controller_settings.<field>`.
    pub fn validate(&self) -> Result<(), SolverError> {
        if !(self.safety > 0.0 && self.safety <= 1.0) {
            return invalid("controller_settings.safety", self.safety, "in (0, 1]");
        }
        if !(self.fac_max > 1.0 && self.fac_max.is_finite()) {
            return invalid(
                "controller_settings.fac_max",
                self.fac_max,
                "finite and > 1",
            );
        }
        for (name, value) in [
            ("controller_settings.fac_min", self.fac_min),
            (
                "controller_settings.newton_failure_factor",
                self.newton_failure_factor,
            ),
            ("controller_settings.refusal_factor", self.refusal_factor),
        ] {
            if !(value > 0.0 && value < 1.0) {
                return invalid(name, value, "in (0, 1)");
            }
        }
        Ok(())
    }
}

/// Controller interface: `propose(h, err, accepted)` returns the next step size.
pub trait StepController {
    /// New step size after a step of size `h` whose scaled error is `err`; `err ≤ 1` means the
    /// step is accepted.
    fn propose(&mut self, h: f64, err: f64) -> f64;
    /// Forget the history (after a restart).
    fn reset(&mut self);
}

/// The standard (elementary) controller.
#[derive(Debug, Clone, Copy)]
pub struct StandardController {
    settings: ControllerSettings,
    exponent: f64,
}

impl StandardController {
    /// Controller for an error estimate of order `q`.
    pub fn new(q: usize, settings: ControllerSettings) -> Self {
        Self {
            settings,
            exponent: 1.0 / (q as f64 + 1.0),
        }
    }

    fn factor(&self, err: f64) -> f64 {
        let s = &self.settings;
        let raw = if err <= 0.0 {
            s.fac_max
        } else {
            s.safety * err.powf(-self.exponent)
        };
        raw.clamp(s.fac_min, s.fac_max)
    }
}

impl StepController for StandardController {
    fn propose(&mut self, h: f64, err: f64) -> f64 {
        let f = self.factor(err);
        // After a rejection never grow the step.
        if err > 1.0 {
            h * f.min(1.0)
        } else {
            h * f
        }
    }
    fn reset(&mut self) {}
}

/// Gustafsson's predictive controller (see the module documentation).
#[derive(Debug, Clone, Copy)]
pub struct GustafssonController {
    standard: StandardController,
    previous: Option<(f64, f64)>,
}

impl GustafssonController {
    /// Controller for an error estimate of order `q`.
    pub fn new(q: usize, settings: ControllerSettings) -> Self {
        Self {
            standard: StandardController::new(q, settings),
            previous: None,
        }
    }
}

impl StepController for GustafssonController {
    fn propose(&mut self, h: f64, err: f64) -> f64 {
        let standard = self.standard.propose(h, err);
        if err > 1.0 {
            return standard;
        }
        let err = err.max(1e-2);
        let proposal = match self.previous {
            Some((h_old, err_old)) => {
                let s = &self.standard.settings;
                let e = self.standard.exponent;
                let fac = s.safety * (h / h_old) * (err_old / err).powf(e) * err.powf(-e);
                let predictive = h * fac.clamp(s.fac_min, s.fac_max);
                predictive.min(standard)
            }
            None => standard,
        };
        self.previous = Some((h, err));
        proposal
    }
    fn reset(&mut self) {
        self.previous = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn standard_controller_follows_the_formula() {
        let mut c = StandardController::new(4, ControllerSettings::default());
        // err = 0.9^5 · 2^-5 gives factor exactly 2.
        let err = (0.9f64 / 2.0).powi(5);
        assert_abs_diff_eq!(c.propose(1.0, err), 2.0, epsilon = 1e-12);
        // Huge error clamps at fac_min; a rejection never grows the step.
        assert_abs_diff_eq!(c.propose(1.0, 1e12), 0.2, epsilon = 1e-12);
        assert!(c.propose(1.0, 1.0001) <= 1.0);
    }

    #[test]
    fn gustafsson_damps_after_error_growth() {
        let settings = ControllerSettings::default();
        let mut g = GustafssonController::new(3, settings);
        let mut s = StandardController::new(3, settings);
        let h1 = g.propose(1.0, 0.1);
        assert_eq!(h1, StandardController::new(3, settings).propose(1.0, 0.1));
        // Same step size, error grew fivefold: the predictive factor
        // 0.9 · (0.1/0.5)^{1/4} · 0.5^{-1/4} = 0.716 undercuts the standard 0.9 · 0.5^{-1/4} = 1.07.
        let h2 = g.propose(1.0, 0.5);
        assert_abs_diff_eq!(
            h2,
            0.9 * 0.2f64.powf(0.25) * 0.5f64.powf(-0.25),
            epsilon = 1e-12
        );
        assert!(h2 < s.propose(1.0, 0.5));
    }
}
