//! The [`Radau5`] integrator: its state, constructor and the [`Stepper`] interface. Its step
//! attempt is in `step.rs`.

use super::control::Controller;
use super::dense::Collocation;
use super::estimate::Estimator;
use super::newton::{Factorisations, Workspace};
use super::RadauOptions;
use crate::driver::{Core, StepMethod};
use crate::jacobian::JacobianCache;
use crate::norm::ErrorWeights;
use crate::stepper::check_state;
use crate::{Options, SolverError};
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
    pub(super) core: Core,
    pub(super) radau: RadauOptions,
    /// Newton threshold `κ`.
    pub(super) kappa: f64,
    pub(super) y: Vec<f64>,
    /// `f(t, y)` at the current state.
    pub(super) f0: Vec<f64>,
    /// Size of the last accepted step (for dense output and extrapolation).
    pub(super) h_last: f64,
    /// Weights `atol + rtol|y_n|` at the start of the step, used by the Newton norm, the
    /// error test and the difference increments (RADAU5's `SCAL`).
    pub(super) weights: ErrorWeights,
    pub(super) jacobian: JacobianCache,
    pub(super) lu: Factorisations,
    pub(super) newton: Workspace,
    pub(super) estimator: Estimator,
    pub(super) dense: Collocation,
    /// A step has been accepted since the (re)start: the collocation polynomial is valid.
    pub(super) has_step: bool,
    pub(super) controller: Controller,
    pub(super) y_new: Vec<f64>,
    pub(super) f_new: Vec<f64>,
    /// Newton iterations and contraction estimate of the last converged attempt.
    pub(super) last_iterations: usize,
}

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
        let core = Core::new(n, t0, options, radau.jacobian)?;
        radau.validate()?;
        sys.mass().validate(n)?;
        let structure = sys.jacobian_structure();
        structure.validate(n)?;
        check_state("t0", n, t0, y0)?;
        let (rtol, atol) = radau.effective_tolerances(options.rtol, &options.atol);
        let mut kappa = radau.newton.kappa_for(rtol);
        if options.fixed_step.is_some() {
            kappa = kappa.min(100.0 * f64::EPSILON / rtol);
        }
        let mut solver = Self {
            core,
            radau,
            kappa,
            y: y0.to_vec(),
            f0: vec![0.0; n],
            h_last: 0.0,
            weights: ErrorWeights::new(rtol, atol, n),
            jacobian: JacobianCache::new(sys),
            lu: Factorisations::new(n, &structure),
            newton: Workspace::new(n),
            estimator: Estimator::new(n),
            dense: Collocation::new(n),
            has_step: false,
            controller: Controller::new(
                radau.controller,
                &radau.controller_settings,
                radau.newton.max_iterations,
            ),
            y_new: vec![0.0; n],
            f_new: vec![0.0; n],
            last_iterations: 0,
        };
        solver.start(sys, f64::INFINITY)?;
        Ok(solver)
    }

    /// The Radau-specific options.
    pub fn radau_options(&self) -> &RadauOptions {
        &self.radau
    }
}
