//! The SDIRK integrator: step loop, step-size control, Jacobian and LU reuse, failures.
//!
//! Each attempt of size `h` (clipped so as not to pass the stop time):
//!
//! 1. re-evaluates the Jacobian at `(t_n, y_n)` if it is due (see below);
//! 2. factorises `E = M/(hγ) − J` unless the LU for this `h` and this `J` is still held;
//! 3. solves the stages ([`super::stages`]); a Newton failure with a Jacobian older than `y_n`
//!    re-evaluates it and retries the same `h`, otherwise `h` is halved; a refused state quarters
//!    `h`; after `max_newton_failures` (or `max_refusals`) consecutive failures the step fails
//!    with [`SolverError::NewtonFailure`] (or [`SolverError::PersistentRefusal`]);
//! 4. estimates the error; `err ≤ 1` accepts `y_{n+1} = Z_s`, otherwise the step is rejected and
//!    retried with the controller's smaller `h` (and a fresh Jacobian if the one used was stale,
//!    as RADAU5 does).
//!
//! **Jacobian policy.** The Jacobian is evaluated before the first step and then kept across
//! steps; it is re-evaluated before the next attempt when the slowest stage of an accepted step
//! contracted at a rate `θ > jacobian_rate` (default 0.1), after a Newton failure with a stale
//! Jacobian, and after an error-test rejection with a stale Jacobian. The LU is kept as long as
//! `h` and `J` are; an increase of `h` by less than `hold_ratio` (1.2) is not taken, to keep it.
//!
//! **Step control.** `h_new = h·fac(err)` by the standard or Gustafsson's predictive controller
//! ([`crate::controller`]) with the embedded order `p̂` (local error `O(h^{p̂+1})`), clamped to
//! `[0.2, 8]·h`, never growing right after a rejection, and capped by `max_step`. A step below
//! [`crate::step_floor`] fails with [`SolverError::StepSizeTooSmall`].
//!
//! **Fixed-step mode** (`Options::fixed_step`): steps of exactly that size (the last clipped to the
//! stop time), no error estimate; a Newton failure is retried once with a fresh Jacobian and then
//! reported, a refused state is reported at once (the step cannot shrink).

use super::dense::{hermite, initial_slope};
use super::stages::{error_estimate, run_stages, Attempt, Solver, StageWork, StepStart};
use super::{ControllerKind, SdirkOptions, SdirkTableau};
use crate::controller::{GustafssonController, StandardController, StepController};
use crate::initial_step::initial_step;
use crate::jacobian::JacobianCache;
use crate::newton::NewtonWork;
use crate::norm::ErrorWeights;
use crate::stepper::check_dense_output;
use crate::{check_state, step_floor, Options, SolverError, Stats, Stepper};
use mol_core::{OdeSystem, StateRefused};
use mol_linalg::IterationMatrix;

/// Factor applied to `h` after a Newton failure with a fresh Jacobian.
const NEWTON_SHRINK: f64 = 0.5;
/// Factor applied to `h` after a refused state or a non-finite iterate.
const REFUSAL_SHRINK: f64 = 0.25;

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
    /// The options, the tableau among them.
    settings: SdirkOptions,
    options: Options,
    t: f64,
    y: Vec<f64>,
    slope: Vec<f64>,
    t_prev: f64,
    y_prev: Vec<f64>,
    slope_prev: Vec<f64>,
    /// `f(t_n, y_n)` for an explicit first stage.
    fsal: Vec<f64>,
    /// `f(t_n, y_n)` evaluated exactly at `y_n` (a finite-difference Jacobian needs it).
    f_exact: Option<Vec<f64>>,
    h: f64,
    work: StageWork,
    jacobian: JacobianCache,
    jacobian_version: u64,
    jacobian_current: bool,
    jacobian_due: bool,
    lu: IterationMatrix<f64>,
    lu_key: Option<(f64, u64)>,
    weights: ErrorWeights,
    controller: Controller,
    newton: NewtonWork,
    stats: Stats,
    last_rejected: bool,
    /// Set by [`Stepper::reset`]: `f`, the slope and `h` are recomputed at the next step.
    pending_start: bool,
}

impl Sdirk {
    /// The integrator at `(t0, y0)` for `sys`; evaluates `f(t0, y0)` and, unless given, the
    /// initial step size ([`crate::initial_step`]).
    pub fn new<S: OdeSystem + ?Sized>(
        sys: &S,
        t0: f64,
        y0: &[f64],
        options: &Options,
        sdirk: SdirkOptions,
    ) -> Result<Self, SolverError> {
        let n = sys.dim();
        options.validate(n)?;
        sdirk.validate()?;
        sys.mass().validate(n)?;
        let structure = sys.jacobian_structure();
        structure.validate(n)?;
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
            work: StageWork::new(sdirk.tableau.stages(), n),
            settings: sdirk,
            options: options.clone(),
            t: t0,
            y: vec![0.0; n],
            slope: vec![0.0; n],
            t_prev: t0,
            y_prev: vec![0.0; n],
            slope_prev: vec![0.0; n],
            fsal: vec![0.0; n],
            f_exact: None,
            h: 0.0,
            jacobian: JacobianCache::new(sys),
            jacobian_version: 0,
            jacobian_current: false,
            jacobian_due: true,
            lu: IterationMatrix::new(n, &structure),
            lu_key: None,
            weights: ErrorWeights::new(options.rtol, options.atol.clone(), n),
            controller,
            newton: NewtonWork::new(n),
            stats: Stats::default(),
            last_rejected: false,
            pending_start: true,
        };
        stepper.set_state(t0, y0)?;
        stepper.start(sys)?;
        Ok(stepper)
    }

    /// The tableau in use.
    pub fn tableau(&self) -> &SdirkTableau {
        &self.settings.tableau
    }

    /// Sets the state `(t0, y0)` and forgets the step history; the start proper (which needs
    /// the system) follows in [`start`](Self::start).
    fn set_state(&mut self, t0: f64, y0: &[f64]) -> Result<(), SolverError> {
        check_state("t0", self.y.len(), t0, y0)?;
        self.t = t0;
        self.t_prev = t0;
        self.y.copy_from_slice(y0);
        self.y_prev.copy_from_slice(y0);
        self.f_exact = None;
        self.controller.reset();
        self.last_rejected = false;
        self.jacobian_current = false;
        self.pending_start = true;
        Ok(())
    }

    /// Starts at the current state: `f(t0, y0)`, the initial slope and step size.
    fn start<S: OdeSystem + ?Sized>(&mut self, sys: &S) -> Result<(), SolverError> {
        let (t0, n) = (self.t, self.y.len());
        let y0 = self.y.clone();
        let mut f0 = vec![0.0; n];
        self.stats.rhs_evals += 1;
        if let Err(refusal) = sys.rhs(t0, &y0, &mut f0) {
            self.stats.refusals += 1;
            return Err(persistent(t0, 1, refusal));
        }
        if let Some(index) = f0.iter().position(|v| !v.is_finite()) {
            return Err(SolverError::NonFinite { t: t0, index });
        }
        self.slope = initial_slope(sys.mass(), self.jacobian.structure(), &f0, &mut self.stats);
        self.slope_prev.copy_from_slice(&self.slope);
        // The explicit first stage sees the constraint residual of the algebraic rows as zero.
        self.fsal.copy_from_slice(&f0);
        for i in sys.mass().algebraic_rows() {
            self.fsal[i] = 0.0;
        }
        self.weights.update(&y0);
        self.h = match (self.options.fixed_step, self.options.initial_step) {
            (Some(h), _) | (None, Some(h)) => h,
            (None, None) => initial_step(
                sys,
                t0,
                &y0,
                &f0,
                self.settings.tableau.order(),
                &self.weights,
                f64::INFINITY,
                self.options.max_step,
                &mut self.stats,
            )?,
        }
        .min(self.options.max_step);
        self.f_exact = Some(f0);
        self.pending_start = false;
        Ok(())
    }

    /// Evaluates `J(t_n, y_n)`.
    fn refresh_jacobian<S: OdeSystem + ?Sized>(&mut self, sys: &S) -> Result<(), SolverError> {
        let n = self.y.len();
        let f0 = match self.f_exact.take() {
            Some(f) => Some(f),
            // An analytic Jacobian reads no `f(t_n, y_n)`: nothing to evaluate or allocate.
            None if self.jacobian.is_analytic() == Some(true) => None,
            None => {
                let mut f = vec![0.0; n];
                self.stats.jacobian_rhs_evals += 1;
                if let Err(refusal) = sys.rhs(self.t, &self.y, &mut f) {
                    self.stats.refusals += 1;
                    return Err(persistent(self.t, 1, refusal));
                }
                Some(f)
            }
        };
        self.weights.update(&self.y);
        let result = self.jacobian.evaluate(
            sys,
            self.t,
            &self.y,
            f0.as_deref().unwrap_or(&[]),
            &self.weights,
            &mut self.stats,
        );
        self.f_exact = f0.filter(|_| self.jacobian.is_analytic() == Some(false));
        if let Err(refusal) = result {
            self.stats.refusals += 1;
            return Err(persistent(self.t, 1, refusal));
        }
        self.jacobian_version += 1;
        self.jacobian_current = true;
        self.jacobian_due = false;
        Ok(())
    }

    /// The step size of the next attempt and whether it lands on `t_stop`.
    fn clipped_step(&self, t_stop: f64) -> (f64, bool) {
        let h = self
            .options
            .fixed_step
            .unwrap_or(self.h)
            .min(self.options.max_step);
        let remaining = t_stop - self.t;
        // Land exactly on t_stop rather than leave a sliver of less than 1% of a step.
        if h >= remaining || remaining - h < 0.01 * h {
            (remaining, true)
        } else {
            (h, false)
        }
    }

    fn accept(&mut self, h: f64, lands: bool, t_stop: f64, max_rate: f64, err: f64) {
        let s = self.settings.tableau.stages();
        std::mem::swap(&mut self.y_prev, &mut self.y);
        std::mem::swap(&mut self.slope_prev, &mut self.slope);
        self.y.copy_from_slice(&self.work.z[s - 1]);
        self.slope.copy_from_slice(&self.work.v[s - 1]);
        self.fsal.copy_from_slice(&self.work.k[s - 1]);
        self.t_prev = self.t;
        self.t = if lands { t_stop } else { self.t + h };
        self.stats.accepted_steps += 1;
        self.f_exact = None;
        self.jacobian_current = false;
        if max_rate > self.settings.jacobian_rate {
            self.jacobian_due = true;
        }
        if self.options.fixed_step.is_none() {
            let mut h_new = self.controller.propose(h, err);
            if self.last_rejected {
                h_new = h_new.min(h);
            }
            if !self.jacobian_due && h_new >= h && h_new <= self.settings.hold_ratio * h {
                h_new = h;
            }
            // A step clipped to the stop time says nothing against the step planned before.
            if lands {
                h_new = h_new.max(self.h);
            }
            self.h = h_new.min(self.options.max_step);
        }
        self.last_rejected = false;
    }
}

fn persistent(t: f64, refusals: usize, refusal: StateRefused) -> SolverError {
    SolverError::PersistentRefusal {
        t,
        refusals,
        refusal,
    }
}

impl Stepper for Sdirk {
    fn t(&self) -> f64 {
        self.t
    }

    fn y(&self) -> &[f64] {
        &self.y
    }

    fn t_previous(&self) -> f64 {
        self.t_prev
    }

    fn next_step_size(&self) -> f64 {
        self.options
            .fixed_step
            .unwrap_or(self.h)
            .min(self.options.max_step)
    }

    fn step<S: OdeSystem + ?Sized>(&mut self, sys: &S, t_stop: f64) -> Result<(), SolverError> {
        crate::check_stop_time(self.t, t_stop)?;
        if self.pending_start {
            self.start(sys)?;
        }
        let fixed = self.options.fixed_step.is_some();
        let (mut newton_failures, mut refusals) = (0, 0);
        let mut last_refusal = None;
        loop {
            self.options.check_wall_clock(self.t)?;
            if self.stats.accepted_steps + self.stats.rejected_steps >= self.options.max_steps {
                return Err(SolverError::TooManySteps {
                    t: self.t,
                    max_steps: self.options.max_steps,
                });
            }
            let (h, lands) = self.clipped_step(t_stop);
            let floor = step_floor(self.options.min_step, self.t);
            if !lands && h < floor {
                return Err(SolverError::StepSizeTooSmall {
                    t: self.t,
                    h,
                    h_min: floor,
                    last_refusal,
                });
            }
            if self.jacobian_due {
                self.refresh_jacobian(sys)?;
            }
            let c = 1.0 / (h * self.settings.tableau.gamma());
            if self.lu_key != Some((c, self.jacobian_version)) {
                self.lu_key = None;
                self.stats.lu_factorisations += 1;
                if let Err(source) = self.lu.factor(c, sys.mass(), self.jacobian.matrix()) {
                    newton_failures += 1;
                    if fixed || newton_failures > self.options.max_newton_failures {
                        return Err(SolverError::Linalg { t: self.t, source });
                    }
                    self.h = h * NEWTON_SHRINK;
                    continue;
                }
                self.lu_key = Some((c, self.jacobian_version));
            }
            self.weights.update(&self.y);
            let start = StepStart {
                t: self.t,
                h,
                y: &self.y,
                slope: &self.slope,
                fsal: &self.fsal,
                previous: (self.t > self.t_prev).then_some((
                    self.t - self.t_prev,
                    self.y_prev.as_slice(),
                    self.slope_prev.as_slice(),
                )),
            };
            let solver = Solver {
                lu: &self.lu,
                weights: &self.weights,
                settings: self.settings.newton,
            };
            let attempt = run_stages(
                sys,
                &self.settings.tableau,
                &start,
                &solver,
                &mut self.newton,
                &mut self.work,
                &mut self.stats,
            )
            .map_err(|source| SolverError::Linalg { t: self.t, source })?;
            match attempt {
                Attempt::Converged { max_rate } => {
                    if fixed {
                        self.accept(h, lands, t_stop, max_rate, 0.0);
                        return Ok(());
                    }
                    let s = self.settings.tableau.stages();
                    self.weights.update_max(&self.y, &self.work.z[s - 1]);
                    let err = error_estimate(
                        &self.settings.tableau,
                        h,
                        self.settings.error_filter,
                        &self.lu,
                        &self.weights,
                        &mut self.work,
                    )
                    .map_err(|source| SolverError::Linalg { t: self.t, source })?;
                    if err <= 1.0 {
                        self.accept(h, lands, t_stop, max_rate, err);
                        return Ok(());
                    }
                    self.stats.rejected_steps += 1;
                    self.last_rejected = true;
                    self.h = if err.is_finite() {
                        self.controller.propose(h, err)
                    } else {
                        h * REFUSAL_SHRINK
                    };
                    if !self.jacobian_current {
                        self.jacobian_due = true;
                    }
                }
                Attempt::Diverged => {
                    self.stats.newton_failures += 1;
                    newton_failures += 1;
                    if newton_failures > self.options.max_newton_failures
                        || (fixed && self.jacobian_current)
                    {
                        return Err(SolverError::NewtonFailure {
                            t: self.t,
                            h,
                            failures: newton_failures,
                        });
                    }
                    self.last_rejected = true;
                    if self.jacobian_current {
                        self.h = h * NEWTON_SHRINK;
                    } else {
                        self.jacobian_due = true;
                    }
                }
                Attempt::Refused(refusal) => {
                    refusals += 1;
                    last_refusal = Some(refusal);
                    if fixed || refusals > self.options.max_refusals {
                        return Err(persistent(self.t, refusals, refusal));
                    }
                    self.last_rejected = true;
                    self.h = h * REFUSAL_SHRINK;
                }
                Attempt::NonFinite { index } => {
                    self.stats.newton_failures += 1;
                    newton_failures += 1;
                    if fixed || newton_failures > self.options.max_newton_failures {
                        return Err(SolverError::NonFinite { t: self.t, index });
                    }
                    self.last_rejected = true;
                    self.h = h * REFUSAL_SHRINK;
                }
            }
        }
    }

    fn interpolate(&self, t: f64, out: &mut [f64]) -> Result<(), SolverError> {
        check_dense_output(t, out, self.y.len(), self.t_prev, self.t)?;
        let h = self.t - self.t_prev;
        if h == 0.0 {
            out.copy_from_slice(&self.y);
            return Ok(());
        }
        let theta = (t - self.t_prev) / h;
        hermite(
            theta,
            h,
            (&self.y_prev, &self.slope_prev),
            (&self.y, &self.slope),
            out,
        );
        Ok(())
    }

    fn stats(&self) -> &Stats {
        &self.stats
    }

    fn reset(&mut self, t: f64, y: &[f64]) -> Result<(), SolverError> {
        // The Jacobian and the LU are kept (as stale): they are refreshed if Newton fails.
        self.set_state(t, y)
    }

    fn name(&self) -> &'static str {
        self.settings.tableau.name()
    }
}
