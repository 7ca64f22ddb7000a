//! Method-specific options of the BDF integrator.

use super::coefficients::MAX_ORDER;
use crate::newton::NewtonSettings;
use crate::SolverError;

/// Knobs of [`Bdf`](super::Bdf). The defaults follow scipy's `BDF` / MATLAB's `ode15s` for the
/// step-size factors and CVODE for the Jacobian age.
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
    /// The LU factorisation of `E = c·M − J` is recomputed when `c = α_k/h` has moved by more
    /// than this fraction since it was factorised, `|c/c_LU − 1| > lu_refresh_ratio`
    /// (CVODE's `DGMAX = 0.3`); in between, the simplified Newton iteration runs with the
    /// slightly wrong `c`. Must be `≥ 0`; `0` refactorises on every change of `h` or order.
    /// Default `0.3`.
    pub lu_refresh_ratio: f64,
    /// Re-evaluate the Jacobian at the start of a step once it is this many accepted steps old
    /// (CVODE's `MSBJ = 50`). `None`: only after a Newton failure with a stale Jacobian (scipy's
    /// policy). Default `Some(50)`.
    pub max_jacobian_age: Option<usize>,
    /// Step sizes are chosen to make the predicted error `1/error_bias` of the tolerance:
    /// every proposal `h·s·(bias·err_q)^{−1/(q+1)}` (after accepted and rejected steps) uses
    /// the error estimate times this bias, as CVODE does (its `BIAS2 = 6`). Default `6`; `1`
    /// gives scipy's / ode15s' choice (the safety factor `s` alone). Measured on Robertson,
    /// HIRES and van der Pol at `rtol = 1e-4 … 1e-10`: with bias `1` the global error reached
    /// 5–16 times the tolerance, with `6` at most ~4 times, for 10–25 % more steps and about the
    /// same number of `f` evaluations (fewer rejected steps and Newton failures). Must be `≥ 1`.
    pub error_bias: f64,
    /// Largest step-size ratio `h_new/h` after a successful step. Default `10`.
    pub max_factor: f64,
    /// Smallest ratio after a failed error test. Default `0.2`.
    pub min_factor: f64,
    /// Step ratio after a Newton failure with a fresh Jacobian. Default `0.5`.
    pub newton_failure_factor: f64,
    /// Step ratio after a refused state. Default `0.25`.
    pub refusal_factor: f64,
}

impl Default for BdfOptions {
    fn default() -> Self {
        Self {
            max_order: MAX_ORDER,
            ndf: false,
            fixed_order: None,
            newton: NewtonSettings {
                max_iterations: 4,
                kappa: 0.03,
            },
            fixed_step_newton: NewtonSettings {
                max_iterations: 30,
                kappa: 1e-4,
            },
            lu_refresh_ratio: 0.3,
            max_jacobian_age: Some(50),
            error_bias: 6.0,
            max_factor: 10.0,
            min_factor: 0.2,
            newton_failure_factor: 0.5,
            refusal_factor: 0.25,
        }
    }
}

impl BdfOptions {
    /// Checks every field; the error names the offending field.
    pub fn validate(&self) -> Result<(), SolverError> {
        let invalid = |name, value, allowed| {
            Err(SolverError::InvalidOption {
                name,
                value,
                allowed,
            })
        };
        if !(1..=MAX_ORDER).contains(&self.max_order) {
            return invalid("max_order", self.max_order as f64, "in 1..=5");
        }
        if let Some(q) = self.fixed_order {
            if !(1..=self.max_order).contains(&q) {
                return invalid("fixed_order", q as f64, "in 1..=max_order");
            }
        }
        for (name_it, name_kappa, s) in [
            ("newton.max_iterations", "newton.kappa", &self.newton),
            (
                "fixed_step_newton.max_iterations",
                "fixed_step_newton.kappa",
                &self.fixed_step_newton,
            ),
        ] {
            if s.max_iterations == 0 {
                return invalid(name_it, 0.0, ">= 1");
            }
            if !(s.kappa > 0.0 && s.kappa < 1.0) {
                return invalid(name_kappa, s.kappa, "in (0, 1)");
            }
        }
        if !(self.lu_refresh_ratio >= 0.0 && self.lu_refresh_ratio.is_finite()) {
            return invalid("lu_refresh_ratio", self.lu_refresh_ratio, "finite and >= 0");
        }
        if self.max_jacobian_age == Some(0) {
            return invalid("max_jacobian_age", 0.0, "None or >= 1");
        }
        if !(self.error_bias >= 1.0 && self.error_bias.is_finite()) {
            return invalid("error_bias", self.error_bias, "finite and >= 1");
        }
        if !(self.max_factor > 1.0 && self.max_factor.is_finite()) {
            return invalid("max_factor", self.max_factor, "finite and > 1");
        }
        for (name, v) in [
            ("min_factor", self.min_factor),
            ("newton_failure_factor", self.newton_failure_factor),
            ("refusal_factor", self.refusal_factor),
        ] {
            if !(v > 0.0 && v < 1.0) {
                return invalid(name, v, "in (0, 1)");
            }
        }
        Ok(())
    }
}
