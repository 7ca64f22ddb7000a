//! SDIRK-specific options; the common ones (tolerances, step bounds, budgets, fixed-step
//! mode) are in [`crate::Options`].

use super::tableaus::esdirk436l2sa_data;
use super::{esdirk436l2sa, SdirkTableau};
use crate::{ControllerKind, ControllerSettings, JacobianReuse, NewtonSettings, SolverError};

/// Options of [`Sdirk`](super::Sdirk).
#[derive(Debug, Clone, PartialEq)]
pub struct SdirkOptions {
    /// The method. Default [`esdirk436l2sa`] (Kennedy & Carpenter's ESDIRK4(3)6L\[2\]SA): its
    /// stage order 2 avoids the order reduction of Hairer & Wanner's SDIRK4 (stage order 1) on
    /// stiff problems (measured in `docs/benchmarks.md`). Must be stiffly accurate.
    pub tableau: SdirkTableau,
    /// Simplified Newton iteration of each stage. Default 10 iterations, `κ = 0.03`: with a
    /// reused Jacobian, RADAU5's budget of 7 makes the divergence prediction give up on stages
    /// that would converge (measured in `docs/integrators.md`).
    pub newton: NewtonSettings,
    /// Step-size controller. Default [`ControllerKind::Predictive`].
    pub controller: ControllerKind,
    /// Step-size ratios. Default [`ControllerSettings::default`]: safety 0.9, `h_new/h` in
    /// `[0.2, 8]`, 0.5 after a Newton failure with a fresh Jacobian, 0.25 after a refused state
    /// (or a non-finite error estimate).
    pub controller_settings: ControllerSettings,
    /// Reuse of the Jacobian and of the factorisation. Default RADAU5's policy
    /// ([`JacobianReuse::radau5`]) with `max_rate = 0.1`: `J` re-evaluated after an accepted step
    /// whose slowest stage contracted at `θ > 0.1`, and after a failure or a rejection with a
    /// stale `J`; `h` held while the proposed ratio lies in `[1, 1.2]`, so that the LU of
    /// `E = M/(hγ) − J` is reused. The rate also guards the error estimate, which is filtered
    /// through `E` built from this Jacobian: a looser one lets a stale Jacobian under-estimate
    /// the error (measured in `docs/integrators.md`).
    pub jacobian: JacobianReuse,
    /// Filter the error estimate through `E = M/(hγ) − J` (Hairer's SDIRK4 and RADAU5 codes).
    /// Default `true`. `false` uses the raw `h Σ (b_j − b̂_j) K_j`, which also sees errors of
    /// components slaved to stiff directions (see `stages`), at the price of more steps (measured
    /// in `docs/integrators.md`). It does not control algebraic rows of a singular `M` (they
    /// are zero in the raw difference).
    pub error_filter: bool,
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
                kappa: Some(0.03),
            },
            controller: ControllerKind::default(),
            controller_settings: ControllerSettings::default(),
            jacobian: JacobianReuse {
                max_rate: Some(0.1),
                ..JacobianReuse::radau5()
            },
            error_filter: true,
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
        if !self.tableau.stiffly_accurate() {
            return Err(SolverError::TableauNotStifflyAccurate {
                tableau: self.tableau.name(),
            });
        }
        self.newton
            .validate(["newton.max_iterations", "newton.kappa"])?;
        self.controller_settings.validate()?;
        self.jacobian.validate()
    }
}
