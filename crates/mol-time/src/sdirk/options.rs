//! SDIRK-specific options; the common ones (tolerances, step bounds, budgets, fixed-step
//! mode) are in [`crate::Options`].

use super::tableaus::esdirk436l2sa_data;
use super::{esdirk436l2sa, SdirkTableau};
use crate::controller::ControllerSettings;
use crate::newton::NewtonSettings;
use crate::SolverError;

/// Which step-size controller drives the adaptive mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ControllerKind {
    /// The elementary controller `h·safety·err^{−1/(p̂+1)}` ([`crate::controller::StandardController`]).
    Standard,
    /// Gustafsson's predictive controller ([`crate::controller::GustafssonController`]), as in
    /// RADAU5; it damps the step-size oscillations the
    /// standard controller shows on stiff problems. The default.
    #[default]
    Predictive,
}

/// Options of [`Sdirk`](super::Sdirk).
#[derive(Debug, Clone, PartialEq)]
pub struct SdirkOptions {
    /// The method. Default [`esdirk436l2sa`] (Kennedy & Carpenter's ESDIRK4(3)6L\[2\]SA): its
    /// stage order 2 avoids the order reduction of Hairer & Wanner's SDIRK4 (stage order 1) on
    /// stiff problems, which made SDIRK4 7–44× slower at errors of 1e-7 to 1e-9 on the Test Set
    /// problems (`docs/benchmarks.md`). Must be stiffly accurate.
    pub tableau: SdirkTableau,
    /// Simplified Newton iteration of each stage. Default 10 iterations, `κ = 0.03`: with a
    /// reused Jacobian, 7 iterations (RADAU5's budget) make the divergence prediction give up on
    /// stages that would converge (HIRES at rtol 1e-6 with ESDIRK4(3)6L\[2\]SA: 10 Newton
    /// failures with 7, 1 with 10; 37 and 30 Jacobians).
    pub newton: NewtonSettings,
    /// Step-size controller. Default [`ControllerKind::Predictive`].
    pub controller: ControllerKind,
    /// Safety factor and step-ratio clamps of the controller. Default
    /// [`ControllerSettings::default`] (0.9, 0.2, 8).
    pub controller_settings: ControllerSettings,
    /// Jacobian reuse threshold: after an accepted step whose slowest stage contracted at rate
    /// `θ > jacobian_rate` the Jacobian is re-evaluated before the next step; otherwise it is
    /// kept. Default `0.1`. The threshold also guards the error estimate, which is filtered
    /// through `E` built from this Jacobian: with `0.3` (half the Jacobian evaluations on HIRES,
    /// van der Pol and Robertson at rtol 1e-6, for 20–30% more `f` evaluations) a stale
    /// Jacobian from the slow phase of van der Pol (ε = 1e-6) under-estimated the error at the
    /// fast transition and ESDIRK3(2)4L\[2\]SA ended 850 tolerances off at rtol 1e-4; with `0.1`
    /// every registered tableau stays within 10 tolerances on every benchmark.
    pub jacobian_rate: f64,
    /// Filter the error estimate through `E = M/(hγ) − J` (Hairer's SDIRK4 and RADAU5 codes).
    /// Default `true`. `false` uses the raw `h Σ (b_j − b̂_j) K_j`, which also sees errors of
    /// components slaved to stiff directions (see `stages`), at the price of more steps: on van
    /// der Pol (ε = 1e-6) at rtol 1e-6, SDIRK4 takes 3485 steps instead of 1281,
    /// ESDIRK4(3)6L\[2\]SA 577 instead of 488. It does not control algebraic rows of a singular
    /// `M` (they are zero in the raw difference).
    pub error_filter: bool,
    /// Step-size hold: a proposed increase by a ratio in `[1, hold_ratio]` is not taken, so the
    /// LU of `E = M/(hγ) − J` is reused (RADAU5's `QUOT2`). Default `1.2`.
    pub hold_ratio: f64,
}

impl Default for SdirkOptions {
    fn default() -> Self {
        Self {
            // The registered data pass the checks (asserted by the registry test), so the
            // unchecked branch is never taken; it keeps `default` infallible without a panic.
            tableau: esdirk436l2sa()
                .unwrap_or_else(|_| SdirkTableau::unchecked(esdirk436l2sa_data())),
            newton: NewtonSettings {
                max_iterations: 10,
                kappa: 0.03,
            },
            controller: ControllerKind::default(),
            controller_settings: ControllerSettings::default(),
            jacobian_rate: 0.1,
            error_filter: true,
            hold_ratio: 1.2,
        }
    }
}

impl SdirkOptions {
    /// Default options with the given tableau.
    pub fn with_tableau(tableau: SdirkTableau) -> Self {
        Self {
            tableau,
            ..Self::default()
        }
    }

    /// Checks the ranges of the fields and that the tableau is stiffly accurate.
    pub fn validate(&self) -> Result<(), SolverError> {
        let invalid = |name, value, allowed| {
            Err(SolverError::InvalidOption {
                name,
                value,
                allowed,
            })
        };
        if !self.tableau.stiffly_accurate() {
            return Err(SolverError::TableauNotStifflyAccurate {
                tableau: self.tableau.name(),
            });
        }
        if self.newton.max_iterations == 0 {
            return invalid("newton.max_iterations", 0.0, ">= 1");
        }
        if !(self.newton.kappa > 0.0 && self.newton.kappa.is_finite()) {
            return invalid("newton.kappa", self.newton.kappa, "finite and > 0");
        }
        if !(self.jacobian_rate > 0.0 && self.jacobian_rate < 1.0) {
            return invalid("jacobian_rate", self.jacobian_rate, "in (0, 1)");
        }
        if !(self.hold_ratio >= 1.0 && self.hold_ratio.is_finite()) {
            return invalid("hold_ratio", self.hold_ratio, "finite and >= 1");
        }
        let s = &self.controller_settings;
        if !(s.safety > 0.0 && s.safety <= 1.0) {
            return invalid("controller_settings.safety", s.safety, "in (0, 1]");
        }
        if !(s.fac_min > 0.0 && s.fac_min < 1.0) {
            return invalid("controller_settings.fac_min", s.fac_min, "in (0, 1)");
        }
        if !(s.fac_max > 1.0 && s.fac_max.is_finite()) {
            return invalid("controller_settings.fac_max", s.fac_max, "finite and > 1");
        }
        Ok(())
    }
}
