//! The [`Radau5`] integrator: its state, constructor and the [`Stepper`] interface. The step
//! itself is in `step.rs`.

use super::control::Controller;
use super::dense::Collocation;
use super::estimate::Estimator;
use super::newton::{Factorisations, Workspace};
use super::RadauOptions;
use crate::initial_step::initial_step;
use crate::jacobian::JacobianCache;
use crate::norm::ErrorWeights;
use crate::stepper::check_dense_output;
use crate::{check_initial_state, check_state, Options, SolverError, Stats, Stepper};
use mol_core::OdeSystem;

/// Radau IIA of order 5 (see the [module documentation](super)).
///
/// ```
/// use mol_core::{OdeSystem, StateRefused};
/// use mol_time::radau::{Radau5, RadauOptions};
/// use mol_time::{Options, Stepper};
///
/// /// y' = −1000 (y − cos t): stiff, y ≈ cos t after a transient.
/// struct Stiff;
/// impl OdeSystem for Stiff {
///     fn dim(&self) -> usize { 1 }
///     fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
///         f[0] = -1000.0 * (y[0] - t.cos());
///         Ok(())
///     }
/// }
/// let options = Options::with_tolerances(1e-6, 1e-8);
/// let mut radau = Radau5::new(&Stiff, 0.0, &[1.0], &options, RadauOptions::default())?;
/// while radau.t() < 1.0 {
///     radau.step(&Stiff, 1.0)?;
/// }
/// // Slow manifold y = cos t + sin t/1000 + O(10⁻⁶).
/// assert!((radau.y()[0] - (1f64.cos() + 1f64.sin() / 1000.0)).abs() < 1e-5);
/// # Ok::<(), mol_time::SolverError>(())
/// ```
pub struct Radau5 {
    pub(super) options: Options,
    pub(super) radau: RadauOptions,
    /// Newton threshold `κ`.
    pub(super) kappa: f64,
    pub(super) t: f64,
    pub(super) t_previous: f64,
    pub(super) y: Vec<f64>,
    /// `f(t, y)` at the current state.
    pub(super) f0: Vec<f64>,
    /// Step size the next step tries.
    pub(super) h: f64,
    /// Size of the last accepted step (for dense output and extrapolation).
    pub(super) h_last: f64,
    /// Weights `atol + rtol|y_n|` at the start of the step, used by the Newton norm, the
    /// error test and the difference increments (RADAU5's `SCAL`).
    pub(super) weights: ErrorWeights,
    pub(super) jacobian: JacobianCache,
    /// The Jacobian must be re-evaluated before the next factorisation.
    pub(super) need_jacobian: bool,
    /// The Jacobian was evaluated at the current `(t, y)` (RADAU5's `CALJAC`).
    pub(super) jacobian_fresh: bool,
    pub(super) lu: Factorisations,
    /// Step size the factorisations are valid for.
    pub(super) lu_h: Option<f64>,
    pub(super) newton: Workspace,
    pub(super) estimator: Estimator,
    pub(super) dense: Collocation,
    /// A step has been accepted since the (re)start: the collocation polynomial is valid.
    pub(super) has_step: bool,
    pub(super) controller: Controller,
    /// The last attempt was rejected (RADAU5's `REJECT`).
    pub(super) reject: bool,
    pub(super) y_new: Vec<f64>,
    pub(super) f_new: Vec<f64>,
    pub(super) attempts: usize,
    /// Newton iterations and contraction estimate of the last converged attempt.
    pub(super) last_iterations: usize,
    pub(super) last_theta: f64,
    /// `f0` and `h` are valid for the installed state (false after `reset`).
    pub(super) prepared: bool,
    pub(super) stats: Stats,
}

/// RADAU5 gives up after this many consecutive singular iteration matrices.
pub(super) const MAX_SINGULAR: usize = 5;

impl Radau5 {
    /// Sets up the integrator at `(t0, y0)`: validates the options and the problem, evaluates
    /// `f(t0, y0)` and selects the first step size (see the module documentation).
    pub fn new<S: OdeSystem + ?Sized>(
        sys: &S,
        t0: f64,
        y0: &[f64],
        options: &Options,
        radau: RadauOptions,
    ) -> Result<Self, SolverError> {
        let n = sys.dim();
        options.validate(n)?;
        radau.validate()?;
        sys.mass().validate(n)?;
        let structure = sys.jacobian_structure();
        structure.validate(n)?;
        check_initial_state(n, y0)?;
        let (rtol, atol) = radau.effective_tolerances(options.rtol, &options.atol);
        let mut solver = Self {
            options: options.clone(),
            radau,
            kappa: radau.newton_tolerance_for(rtol),
            t: t0,
            t_previous: t0,
            y: y0.to_vec(),
            f0: vec![0.0; n],
            h: 0.0,
            h_last: 0.0,
            weights: ErrorWeights::new(rtol, atol, n),
            jacobian: JacobianCache::new(sys),
            need_jacobian: true,
            jacobian_fresh: false,
            lu: Factorisations::new(n, &structure),
            lu_h: None,
            newton: Workspace::new(n),
            estimator: Estimator::new(n),
            dense: Collocation::new(n),
            has_step: false,
            controller: Controller::new(&radau),
            reject: false,
            y_new: vec![0.0; n],
            f_new: vec![0.0; n],
            attempts: 0,
            last_iterations: 0,
            last_theta: 0.0,
            prepared: false,
            stats: Stats::default(),
        };
        if options.fixed_step.is_some() {
            solver.kappa = solver.kappa.min(100.0 * f64::EPSILON / rtol);
        }
        solver.install(t0, y0)?;
        solver.prepare(sys)?;
        Ok(solver)
    }

    /// The Radau-specific options.
    pub fn radau_options(&self) -> &RadauOptions {
        &self.radau
    }

    /// Installs `(t, y)` and discards the step history; `f(t, y)` and the first step size are
    /// evaluated by [`prepare`](Self::prepare), which needs the system.
    fn install(&mut self, t: f64, y: &[f64]) -> Result<(), SolverError> {
        check_state("t", self.f0.len(), t, y)?;
        self.t = t;
        self.t_previous = t;
        self.y.copy_from_slice(y);
        self.weights.update(y);
        self.need_jacobian = true;
        self.jacobian_fresh = false;
        self.lu_h = None;
        self.has_step = false;
        self.reject = false;
        self.newton.eta = 1.0;
        self.controller.reset();
        self.prepared = false;
        Ok(())
    }

    /// Evaluates `f(t, y)` at a freshly installed state and selects the first step size.
    /// A refused or non-finite initial state is an error: no step size can repair it.
    pub(super) fn prepare<S: OdeSystem + ?Sized>(&mut self, sys: &S) -> Result<(), SolverError> {
        let t = self.t;
        self.stats.rhs_evals += 1;
        if let Err(refusal) = sys.rhs(t, &self.y, &mut self.f0) {
            self.stats.refusals += 1;
            return Err(SolverError::InvalidInitialState {
                index: refusal.index,
                reason: refusal.reason,
            });
        }
        if let Some(index) = self.f0.iter().position(|v| !v.is_finite()) {
            return Err(SolverError::NonFinite { t, index });
        }
        let o = &self.options;
        self.h = match (o.fixed_step, o.initial_step) {
            (Some(h), _) => h,
            (None, Some(h)) => h.min(o.max_step),
            (None, None) => initial_step(
                sys,
                t,
                &self.y,
                &self.f0,
                3,
                &self.weights,
                f64::INFINITY,
                o.max_step,
                &mut self.stats,
            )?,
        };
        self.prepared = true;
        Ok(())
    }
}

impl Stepper for Radau5 {
    fn t(&self) -> f64 {
        self.t
    }

    fn y(&self) -> &[f64] {
        &self.y
    }

    fn t_previous(&self) -> f64 {
        self.t_previous
    }

    fn next_step_size(&self) -> f64 {
        self.h
    }

    fn step<S: OdeSystem + ?Sized>(&mut self, sys: &S, t_stop: f64) -> Result<(), SolverError> {
        self.advance(sys, t_stop)
    }

    fn interpolate(&self, t: f64, out: &mut [f64]) -> Result<(), SolverError> {
        check_dense_output(t, out, self.y.len(), self.t_previous, self.t)?;
        if self.has_step {
            self.dense
                .evaluate(&self.y, (t - self.t) / self.h_last, out);
        } else {
            out.copy_from_slice(&self.y);
        }
        Ok(())
    }

    fn stats(&self) -> &Stats {
        &self.stats
    }

    /// Installs `(t, y)`; `f(t, y)` and the first step size are evaluated at the next `step`
    /// (the system is not at hand here). The Jacobian is re-evaluated.
    fn reset(&mut self, t: f64, y: &[f64]) -> Result<(), SolverError> {
        self.install(t, y)
    }

    fn name(&self) -> &'static str {
        "radau5"
    }
}
