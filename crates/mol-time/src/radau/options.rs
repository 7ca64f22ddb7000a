//! Knobs specific to [`Radau5`](super::Radau5); the tolerances and step limits shared by every
//! integrator live in [`crate::Options`]. Defaults are those of Hairer & Wanner's RADAU5.

use crate::{SolverError, Tolerance};

/// Options of the Radau IIA integrator (defaults from RADAU5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadauOptions {
    /// Simplified Newton iterations allowed per step (RADAU5's `NIT`). Default 7.
    pub max_newton_iterations: usize,
    /// Newton stopping threshold `κ` (RADAU5's `FNEWT`): iterate until `η‖ΔW‖ ≤ κ`, with `η`
    /// the contraction estimate `θ/(1 − θ)` and `‖·‖` the weighted RMS norm. `None` (default)
    /// selects RADAU5's `max(10ε/rtol, min(0.03, √rtol))`.
    pub newton_tolerance: Option<f64>,
    /// Jacobian reuse threshold `θ̄` (RADAU5's `THET`, default `0.001`): after an accepted step
    /// whose Newton iteration contracted with rate `θ ≤ θ̄`, the Jacobian is kept for the next
    /// step. A negative value is not allowed; `0` re-evaluates it after every step that needed
    /// more than one iteration.
    pub jacobian_reuse_threshold: f64,
    /// Lower end `quot1` of the step-keeping band (default 1): if the Jacobian is kept and the
    /// proposed ratio `h_new/h` lies in `[quot1, quot2]`, the step size and the LU
    /// factorisations are kept too.
    pub keep_step_lower: f64,
    /// Upper end `quot2` of the step-keeping band (default 1.2).
    pub keep_step_upper: f64,
    /// Gustafsson's predictive step-size control (RADAU5's `IWORK(8) = 1`, default `true`);
    /// `false` selects the classical controller.
    pub predictive_control: bool,
    /// Safety factor (RADAU5's `SAFE`, default 0.9). It is further reduced when Newton needed
    /// many iterations: `fac = min(safety, safety·(1 + 2 k_max)/(k + 2 k_max))`.
    pub safety: f64,
    /// Smallest ratio `h_new/h` (RADAU5's `1/FACL`, default 0.2).
    pub fac_min: f64,
    /// Largest ratio `h_new/h` (RADAU5's `1/FACR`, default 8).
    pub fac_max: f64,
    /// RADAU5's tolerance transformation (default `false`): the error test and the Newton
    /// threshold use `rtol' = 0.1·rtol^{2/3}` and `atol' = atol·rtol'/rtol` instead of the given
    /// tolerances. RADAU5 always applies it, so that the *global* error of the order-5 method
    /// controlled by an `O(h⁴)` local estimate comes out near `rtol`; without it (the default,
    /// consistent with the other integrators) the global error is typically far below the
    /// tolerance at the price of more steps at tight tolerances.
    pub radau5_tolerances: bool,
}

impl Default for RadauOptions {
    fn default() -> Self {
        Self {
            max_newton_iterations: 7,
            newton_tolerance: None,
            jacobian_reuse_threshold: 0.001,
            keep_step_lower: 1.0,
            keep_step_upper: 1.2,
            predictive_control: true,
            safety: 0.9,
            fac_min: 0.2,
            fac_max: 8.0,
            radau5_tolerances: false,
        }
    }
}

impl RadauOptions {
    /// Checks every field against its allowed range.
    pub fn validate(&self) -> Result<(), SolverError> {
        let invalid = |name, value, allowed| SolverError::InvalidOption {
            name,
            value,
            allowed,
        };
        if self.max_newton_iterations == 0 {
            return Err(invalid("max_newton_iterations", 0.0, ">= 1"));
        }
        if let Some(k) = self.newton_tolerance {
            if !(k > 0.0 && k < 1.0) {
                return Err(invalid("newton_tolerance", k, "in (0, 1)"));
            }
        }
        let thet = self.jacobian_reuse_threshold;
        if !(0.0..1.0).contains(&thet) {
            return Err(invalid("jacobian_reuse_threshold", thet, "in [0, 1)"));
        }
        if !(self.keep_step_lower > 0.0 && self.keep_step_lower <= 1.0) {
            return Err(invalid(
                "keep_step_lower",
                self.keep_step_lower,
                "in (0, 1]",
            ));
        }
        if !(self.keep_step_upper >= 1.0 && self.keep_step_upper.is_finite()) {
            return Err(invalid(
                "keep_step_upper",
                self.keep_step_upper,
                "finite and >= 1",
            ));
        }
        if !(self.safety > 0.0 && self.safety < 1.0) {
            return Err(invalid("safety", self.safety, "in (0, 1)"));
        }
        if !(self.fac_min > 0.0 && self.fac_min <= 1.0) {
            return Err(invalid("fac_min", self.fac_min, "in (0, 1]"));
        }
        if !(self.fac_max >= 1.0 && self.fac_max.is_finite()) {
            return Err(invalid("fac_max", self.fac_max, "finite and >= 1"));
        }
        Ok(())
    }

    /// The tolerances `(rtol, atol)` the error test uses (see
    /// [`radau5_tolerances`](Self::radau5_tolerances)).
    pub fn effective_tolerances(&self, rtol: f64, atol: &Tolerance) -> (f64, Tolerance) {
        if !self.radau5_tolerances {
            return (rtol, atol.clone());
        }
        let r = 0.1 * rtol.powf(2.0 / 3.0);
        let scale = |a: f64| a * r / rtol;
        let a = match atol {
            Tolerance::Scalar(a) => Tolerance::Scalar(scale(*a)),
            Tolerance::Vector(v) => Tolerance::Vector(v.iter().map(|&a| scale(a)).collect()),
        };
        (r, a)
    }

    /// The Newton threshold `κ` for the (effective) relative tolerance `rtol`.
    pub fn newton_tolerance_for(&self, rtol: f64) -> f64 {
        self.newton_tolerance
            .unwrap_or_else(|| (10.0 * f64::EPSILON / rtol).max(0.03f64.min(rtol.sqrt())))
    }
}
