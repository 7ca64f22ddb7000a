//! Method-specific options of the BDF integrator.

use super::coefficients::MAX_ORDER;
use crate::error::invalid;
use crate::{ControllerSettings, JacobianReuse, NewtonSettings, SolverError};

/// Knobs of [`Bdf`](super::Bdf). The defaults follow scipy's `BDF` / MATLAB's `ode15s` for the
/// step-size factors and CVODE for the reuse of the Jacobian and the factorisation.
#[derive(Debug, Clone, PartialEq)]
pub struct BdfOptions {
    /// Highest order, `1..=5`. Default `5`.
    pub max_order: usize,
    /// Use the numerical differentiation formulas (NDF) of Shampine & Reichelt (1997), as
    /// `ode15s` does, instead of plain BDF. Default `false` (plain BDF, as CVODE and DASSL):
    /// the NDFs trade some stability angle (orders 3–5) for error constants up to 26 % smaller.
    pub ndf: bool,
    /// Hold the order at `q` (`1..=max_order`) once reached: the order ramps `1, 2, …, q` and
    /// then stays. For order verification. Default `None` (order selected adaptively).
    pub fixed_order: Option<usize>,
    /// Newton settings of the adaptive mode. Default: 4 iterations (scipy's and CVODE's
    /// budget is 3–4 for BDF), `κ = 0.03`.
    pub newton: NewtonSettings,
    /// Newton settings of the fixed-step mode (`Options::fixed_step`), where there is no error
    /// test to absorb an inexact corrector: default 30 iterations, `κ = 1e-4`.
    pub fixed_step_newton: NewtonSettings,
    /// Step sizes are chosen to make the predicted error `1/error_bias` of the tolerance:
    /// every proposal `h·s·(bias·err_q)^{−1/(q+1)}` (after accepted and rejected steps) uses
    /// the error estimate times this bias, as CVODE does (its `BIAS2 = 6`). Default `6`; `1`
    /// gives scipy's / ode15s' choice (the safety factor `s` alone). Must be `≥ 1`. The
    /// effect on the global error is measured in `docs/integrators.md`.
    pub error_bias: f64,
    /// Step-size ratios. `safety` (default 0.9) enters scipy's iteration-dependent safety
    /// `s = safety·(2K + 1)/(2K + m)` (`K` the Newton budget, `m` the iterations used); `fac_max`
    /// (default 10) bounds the ratio after an accepted step, `fac_min` (0.2) after a failed
    /// error test; `newton_failure_factor` (0.5) applies after a Newton failure with a fresh
    /// Jacobian, `refusal_factor` (0.25) after a refused state.
    pub controller_settings: ControllerSettings,
    /// Reuse of the Jacobian and of the factorisation. Default [`JacobianReuse::cvode`]:
    /// `J` re-evaluated after 50 accepted steps (CVODE's `MSBJ`; `max_age = None` is scipy's
    /// policy, only after a Newton failure with a stale `J`), `E = c·M − J` refactorised when
    /// `c = α_k/h` moved by more than 30 % (CVODE's `DGMAX`).
    pub jacobian: JacobianReuse,
}

impl Default for BdfOptions {
    fn default() -> Self {
        Self {
            max_order: MAX_ORDER,
            ndf: false,
            fixed_order: None,
            newton: NewtonSettings {
                max_iterations: 4,
                kappa: Some(0.03),
            },
            fixed_step_newton: NewtonSettings {
                max_iterations: 30,
                kappa: Some(1e-4),
            },
            error_bias: 6.0,
            controller_settings: ControllerSettings {
                fac_max: 10.0,
                ..ControllerSettings::default()
            },
            jacobian: JacobianReuse::cvode(),
        }
    }
}

impl BdfOptions {
    /// Checks every field; the error names the offending field.
    pub fn validate(&self) -> Result<(), SolverError> {
        if !(1..=MAX_ORDER).contains(&self.max_order) {
            return invalid("max_order", self.max_order as f64, "in 1..=5");
        }
        if let Some(q) = self.fixed_order {
            if !(1..=self.max_order).contains(&q) {
                return invalid("fixed_order", q as f64, "in 1..=max_order");
            }
        }
        self.newton
            .validate(["newton.max_iterations", "newton.kappa"])?;
        self.fixed_step_newton.validate([
            "fixed_step_newton.max_iterations",
            "fixed_step_newton.kappa",
        ])?;
        if !(self.error_bias >= 1.0 && self.error_bias.is_finite()) {
            return invalid("error_bias", self.error_bias, "finite and >= 1");
        }
        self.controller_settings.validate()?;
        self.jacobian.validate()
    }
}
