//! Knobs specific to [`Radau5`](super::Radau5); the tolerances and step limits shared by every
//! integrator live in [`crate::Options`]. Defaults are those of Hairer & Wanner's RADAU5.

use crate::Tolerance;
use crate::{ControllerKind, ControllerSettings, JacobianReuse, NewtonSettings, SolverError};

/// Options of the Radau IIA integrator (defaults from RADAU5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadauOptions {
    /// The simplified Newton iteration: `max_iterations` per step (RADAU5's `NIT`, default 7)
    /// and the stopping threshold `κ` (RADAU5's `FNEWT`): iterate until `η‖ΔW‖ ≤ κ`, with `η`
    /// the contraction estimate `θ/(1 − θ)` and `‖·‖` the weighted RMS norm. Default `None`,
    /// RADAU5's `max(10ε/rtol, min(0.03, √rtol))`.
    pub newton: NewtonSettings,
    /// Gustafsson's predictive step-size control (RADAU5's `IWORK(8) = 1`, the default) or the
    /// classical controller.
    pub controller: ControllerKind,
    /// Step-size ratios: `safety` (RADAU5's `SAFE`, 0.9), reduced further when Newton needed
    /// many iterations, `fac = min(safety, safety·(1 + 2 k_max)/(k + 2 k_max))`; `fac_min`,
    /// `fac_max` (RADAU5's `1/FACL` = 0.2, `1/FACR` = 8); 0.5 after a Newton failure, a
    /// singular iteration matrix or (here) a refused state (RADAU5's halving).
    pub controller_settings: ControllerSettings,
    /// Reuse of the Jacobian and of the factorisations. Default [`JacobianReuse::radau5`]:
    /// `J` kept after an accepted step whose Newton iteration contracted with rate
    /// `θ ≤ max_rate = 0.001` (RADAU5's `THET`; raise it, e.g. to 0.1, when the Jacobian is
    /// expensive), and then `h` and both factorisations kept while the proposed `h_new/h` lies
    /// in `[hold_lower, hold_upper] = [1, 1.2]` (RADAU5's `QUOT1`, `QUOT2`).
    pub jacobian: JacobianReuse,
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
            newton: NewtonSettings::default(),
            controller: ControllerKind::Predictive,
            controller_settings: ControllerSettings {
                refusal_factor: 0.5,
                ..ControllerSettings::default()
            },
            jacobian: JacobianReuse::radau5(),
            radau5_tolerances: false,
        }
    }
}

impl RadauOptions {
    /// Checks every field against its allowed range.
    pub fn validate(&self) -> Result<(), SolverError> {
        self.newton
            .validate(["newton.max_iterations", "newton.kappa"])?;
        self.controller_settings.validate()?;
        self.jacobian.validate()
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
}
