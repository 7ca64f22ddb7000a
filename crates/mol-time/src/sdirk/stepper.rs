//! The SDIRK integrator: its state, one step attempt for the driver ([`crate::driver`]), and the
//! step-size control.
//!
//! Each attempt of size `h` solves the stages ([`super::stages`]) with the single iteration
//! matrix `E = M/(hγ) − J` (the driver has the Jacobian and the factorisation brought up to date
//! by the one Jacobian policy of [`crate::jacobian_policy`]: `J` re-evaluated after a step whose
//! slowest stage contracted at `θ > max_rate`, after a failure or a rejection with a stale `J`),
//! estimates the error, and is accepted with `y_{n+1} = Z_s` when `err ≤ 1`; a rejection
//! retries with the controller's smaller `h`.
//!
//! **Step control.** `h_new = h·fac(err)` by the standard or Gustafsson's predictive controller
//! ([`crate::ControllerKind`]) with the embedded order `p̂` (local error `O(h^{p̂+1})`), clamped
//! to `[fac_min, fac_max]·h`, then as every one-step method of the driver: never growing right
//! after a failed attempt, held while `J` and the factorisation are kept and the ratio lies in
//! the hold band, and after a step clipped to the stop time at least the step planned before.
//!
//! **Fixed-step mode** (`Options::fixed_step`): steps of exactly that size (the last clipped to
//! the stop time), no error estimate; a Newton failure is retried once with a fresh Jacobian
//! and then reported, a refused state is reported at once (the step cannot shrink).

use super::dense::hermite;
use super::stages::{error_estimate, run_stages, Attempt, Solver, StageWork, StepStart};
use super::{SdirkOptions, SdirkTableau};
use crate::controller::{GustafssonController, StandardController, StepController};
use crate::driver::{self, Core, Failure, FailureRatios, Outcome, Plan, StepMethod};
use crate::initial_slope::initial_slope;
use crate::jacobian::JacobianCache;
use crate::newton::{NewtonLimits, NewtonWork};
use crate::norm::ErrorWeights;
use crate::stepper::check_state;
use crate::{ControllerKind, Options, SolverError};
use mol_core::{OdeSystem, StateRefused};
use mol_linalg::{IterationMatrix, LinalgError};

enum Controller {
    Standard(StandardController),
    Predictive(GustafssonController),
}

impl Controller {
    fn propose(&mut self, h: f64, err: f64) -> f64 {
        match self {
            Controller::Standard(c) => c.propose(h, err),
            Controller::Predictive(c) => c.propose(h, err),
        }
    }
    fn reset(&mut self) {
        match self {
            Controller::Standard(c) => c.reset(),
            Controller::Predictive(c) => c.reset(),
        }
    }
}

/// A singly diagonally implicit Runge–Kutta integrator driven by an [`SdirkTableau`].
pub struct Sdirk {
    core: Core,
    /// The options, the tableau among them.
    settings: SdirkOptions,
    newton_limits: NewtonLimits,
    y: Vec<f64>,
    slope: Vec<f64>,
    y_prev: Vec<f64>,
    slope_prev: Vec<f64>,
    /// `f(t_n, y_n)` for an explicit first stage.
    fsal: Vec<f64>,
    /// `f(t_n, y_n)` evaluated exactly at `y_n` (a finite-difference Jacobian needs it),
    /// valid while `f_exact_valid`.
    f_exact: Vec<f64>,
    f_exact_valid: bool,
    work: StageWork,
    jacobian: JacobianCache,
    lu: IterationMatrix<f64>,
    weights: ErrorWeights,
    controller: Controller,
    newton: NewtonWork,
}

impl Sdirk {
    /// The integrator at `(t0, y0)` for `sys`; evaluates `f(t0, y0)` and, unless given, the
    /// initial step size (Hairer's `HINIT`).
    pub fn new<S: OdeSystem + ?Sized>(
        sys: &S,
        t0: f64,
        y0: &[f64],
        options: &Options,
        sdirk: SdirkOptions,
    ) -> Result<Self, SolverError> {
        let n = sys.dim();
        let core = Core::new(n, t0, options, sdirk.jacobian)?;
        sdirk.validate()?;
        sys.mass().validate(n)?;
        let structure = sys.jacobian_structure();
        structure.validate(n)?;
        check_state("t0", n, t0, y0)?;
        let q = sdirk.tableau.embedded_order();
        let controller = match sdirk.controller {
            ControllerKind::Standard => {
                Controller::Standard(StandardController::new(q, sdirk.controller_settings))
            }
            ControllerKind::Predictive => {
                Controller::Predictive(GustafssonController::new(q, sdirk.controller_settings))
            }
        };
        let mut stepper = Self {
            core,
            work: StageWork::new(sdirk.tableau.stages(), n),
            newton_limits: sdirk.newton.limits(options.rtol),
            settings: sdirk,
            y: y0.to_vec(),
            slope: vec![0.0; n],
            y_prev: y0.to_vec(),
            slope_prev: vec![0.0; n],
            fsal: vec![0.0; n],
            f_exact: vec![0.0; n],
            f_exact_valid: false,
            jacobian: JacobianCache::new(sys),
            lu: IterationMatrix::new(n, &structure),
            weights: ErrorWeights::new(options.rtol, options.atol.clone(), n),
            controller,
            newton: NewtonWork::new(n),
        };
        stepper.start(sys, f64::INFINITY)?;
        Ok(stepper)
    }

    /// The tableau in use.
    pub fn tableau(&self) -> &SdirkTableau {
        &self.settings.tableau
    }
}

impl StepMethod for Sdirk {
    /// A Newton failure with a stale Jacobian is retried at the same step with a fresh one.
    const SHRINKS_AFTER_STALE_FAILURE: bool = false;

    fn core(&self) -> &Core {
        &self.core
    }

    fn core_mut(&mut self) -> &mut Core {
        &mut self.core
    }

    /// `f(t0, y0)`, the initial slope and step size (Hairer's `HINIT` with the method's order).
    fn start<S: OdeSystem + ?Sized>(&mut self, sys: &S, span: f64) -> Result<(), SolverError> {
        let order = self.settings.tableau.order();
        self.core.start(
            sys,
            &self.y,
            &mut self.f_exact,
            &mut self.weights,
            order,
            span,
        )?;
        self.f_exact_valid = true;
        initial_slope(
            sys.mass(),
            self.jacobian.structure(),
            &self.f_exact,
            &mut self.lu,
            &mut self.core,
            &mut self.slope,
        );
        self.slope_prev.copy_from_slice(&self.slope);
        // The explicit first stage sees the constraint residual of the algebraic rows as zero.
        self.fsal.copy_from_slice(&self.f_exact);
        for i in sys.mass().algebraic_rows() {
            self.fsal[i] = 0.0;
        }
        Ok(())
    }

    /// `J(t_n, y_n)`, with `f(t_n, y_n)` for the differences (kept from the start or evaluated
    /// here; an analytic Jacobian needs none).
    fn evaluate_jacobian<S: OdeSystem + ?Sized>(&mut self, sys: &S) -> Result<(), StateRefused> {
        let (t, stats) = (self.core.t, &mut self.core.stats);
        if !self.f_exact_valid && self.jacobian.is_analytic() != Some(true) {
            stats.jacobian_rhs_evals += 1;
            if let Err(refusal) = sys.rhs(t, &self.y, &mut self.f_exact) {
                stats.refusals += 1;
                return Err(refusal);
            }
            self.f_exact_valid = true;
        }
        self.weights.update(&self.y);
        let f0: &[f64] = if self.f_exact_valid {
            &self.f_exact
        } else {
            &[]
        };
        let result = self
            .jacobian
            .evaluate(sys, t, &self.y, f0, &self.weights, stats);
        if result.is_err() {
            stats.refusals += 1;
        }
        result
    }

    fn shift(&self, plan: &Plan) -> f64 {
        1.0 / (plan.h * self.settings.tableau.gamma())
    }

    fn factorise<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        plan: &Plan,
    ) -> Result<(), LinalgError> {
        self.core.stats.lu_factorisations += 1;
        self.lu
            .factor(self.shift(plan), sys.mass(), self.jacobian.matrix())
    }

    fn attempt<S: OdeSystem + ?Sized>(
        &mut self,
        sys: &S,
        plan: &Plan,
    ) -> Result<Outcome, SolverError> {
        let (t, t_prev) = (self.core.t, self.core.t_previous);
        self.weights.update(&self.y);
        let start = StepStart {
            t,
            h: plan.h,
            y: &self.y,
            slope: &self.slope,
            fsal: &self.fsal,
            previous: (t > t_prev).then_some((
                t - t_prev,
                self.y_prev.as_slice(),
                self.slope_prev.as_slice(),
            )),
        };
        let solver = Solver {
            lu: &self.lu,
            weights: &self.weights,
            limits: self.newton_limits,
        };
        let attempt = run_stages(
            sys,
            &self.settings.tableau,
            &start,
            &solver,
            &mut self.newton,
            &mut self.work,
            &mut self.core.stats,
        )
        .map_err(|source| SolverError::Linalg { t, source })?;
        let rate = match attempt {
            Attempt::Converged { max_rate } => max_rate,
            Attempt::Diverged => return Ok(Outcome::Failed(Failure::DIVERGED)),
            Attempt::Refused(refusal) => return Ok(Outcome::Failed(Failure::Refused(refusal))),
            Attempt::NonFinite { index } => return Ok(Outcome::Failed(Failure::non_finite(index))),
        };
        if plan.fixed {
            return Ok(Outcome::Accepted { err: 0.0, rate });
        }
        let s = self.settings.tableau.stages();
        self.weights.update_max(&self.y, &self.work.z[s - 1]);
        let err = error_estimate(
            &self.settings.tableau,
            plan.h,
            self.settings.error_filter,
            &self.lu,
            &self.weights,
            &mut self.work,
        )
        .map_err(|source| SolverError::Linalg { t, source })?;
        Ok(if err <= 1.0 {
            Outcome::Accepted { err, rate }
        } else {
            Outcome::Rejected { err }
        })
    }

    fn commit<S: OdeSystem + ?Sized>(&mut self, _sys: &S, _plan: &Plan) -> Result<(), Failure> {
        let s = self.settings.tableau.stages();
        std::mem::swap(&mut self.y_prev, &mut self.y);
        std::mem::swap(&mut self.slope_prev, &mut self.slope);
        self.y.copy_from_slice(&self.work.z[s - 1]);
        self.slope.copy_from_slice(&self.work.v[s - 1]);
        self.fsal.copy_from_slice(&self.work.k[s - 1]);
        self.f_exact_valid = false;
        Ok(())
    }

    fn next_step_size(&mut self, plan: &Plan, err: f64) -> f64 {
        if plan.fixed {
            return self.core.h;
        }
        let proposal = self.controller.propose(plan.h, err);
        driver::one_step_next(&self.core, plan, proposal)
    }

    /// The controller's proposal; a quarter step (the refusal ratio) if the estimate is not
    /// finite.
    fn step_after_rejection(&mut self, plan: &Plan, err: f64, _rejections: usize) -> f64 {
        if err.is_finite() {
            self.controller.propose(plan.h, err)
        } else {
            plan.h * self.settings.controller_settings.refusal_factor
        }
    }

    fn failure_ratios(&self) -> FailureRatios {
        let settings = &self.settings.controller_settings;
        FailureRatios {
            newton: settings.newton_failure_factor,
            refusal: settings.refusal_factor,
        }
    }

    fn state(&self) -> &[f64] {
        &self.y
    }

    fn dense_output(&self, t: f64, out: &mut [f64]) {
        let (t_prev, t_end) = (self.core.t_previous, self.core.t);
        let h = t_end - t_prev;
        if h == 0.0 {
            out.copy_from_slice(&self.y);
            return;
        }
        hermite(
            (t - t_prev) / h,
            h,
            (&self.y_prev, &self.slope_prev),
            (&self.y, &self.slope),
            out,
        );
    }

    /// `f`, the slope and the first step are evaluated at the next step; the Jacobian and its
    /// factorisation are kept, as stale.
    fn install(&mut self, y: &[f64]) {
        self.y.copy_from_slice(y);
        self.y_prev.copy_from_slice(y);
        self.f_exact_valid = false;
        self.controller.reset();
    }

    fn method_name(&self) -> &'static str {
        self.settings.tableau.name()
    }
}
