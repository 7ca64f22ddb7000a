//! Variable-order (1–5), variable-step BDF / NDF for `M y' = f(t, y)`, in the quasi-constant
//! step-size formulation of Shampine & Reichelt (*The MATLAB ODE Suite*, SIAM J. Sci. Comput.
//! 18, 1997 — the `ode15s` scheme, also used by scipy's `BDF`), with CVODE's policies for
//! reusing the Jacobian and the LU factorisation (Hindmarsh et al., ACM TOMS 31, 2005).
//!
//! # Method
//!
//! The solution history is kept as the backward differences `D_j = ∇^j y_n` on an equally
//! spaced grid of spacing `h` (`differences.rs`); a change of `h` re-interpolates them. A step
//! of order `k` predicts `y⁽⁰⁾ = Σ_{j≤k} D_j` and solves the corrector
//!
//! ```text
//!     (α_k/h) M (y − y⁽⁰⁾ + ψ) = f(t_{n+1}, y),      ψ = Σ_{j=1}^{k} γ_j D_j / α_k,
//! ```
//!
//! with `γ_k = Σ_{j≤k} 1/j`, `α_k = (1 − κ_k) γ_k` and error constant `C_k = κ_k γ_k + 1/(k+1)`
//! (`coefficients.rs`); `κ_k = 0` is the BDF, the NDF takes `κ = (−0.1850, −1/9, −0.0823,
//! −0.0415, 0)` (Shampine & Reichelt, Table 1). This is the BDF/NDF of order `k` written for
//! `d = y − y⁽⁰⁾ = ∇^{k+1} y_{n+1}`,
//! solved by the shared simplified Newton iteration ([`NewtonSettings`](crate::NewtonSettings),
//! with `c = α_k/h` and history term `y⁽⁰⁾ − ψ`), with the iteration matrix `E = c·M − J`.
//! The step driver every method shares (budgets, stop time, floor, failures, the Jacobian
//! policy) is described in `docs/integrators.md`; this module supplies BDF's attempt.
//!
//! * **Error test**: `err = C_k ‖d‖`, `d = y − y⁽⁰⁾ = ∇^{k+1} y_{n+1}`, in the weighted RMS norm
//!   with weights `atol_i + rtol·max(|y_n,i|, |y_{n+1},i|)`; accepted if `err ≤ 1`, otherwise
//!   `h ← h·max(fac_min, s·(b·err)^{−1/(k+1)})` with scipy's iteration-dependent safety
//!   `s = safety·(2K + 1)/(2K + m)` (`safety = 0.9`, `K` the Newton budget, `m` the iterations
//!   used) and CVODE's
//!   bias `b` ([`BdfOptions::error_bias`], default 6: steps aim at 1/6 of the tolerance).
//!   From the second failed error test of a step on, the order also drops by one (CVODE's
//!   reaction to a kink in the solution, e.g. a switched load, which high orders fit badly).
//! * **Order and step selection**, only after `k + 1` accepted steps at the same `h` (the
//!   quasi-constant-step strategy): the error estimates of orders `k − 1` (`C_{k−1} ‖D_k‖`),
//!   `k` and `k + 1` (`C_{k+1} ‖D_{k+2}‖`) each propose `h·(b·err_q)^{−1/(q+1)}`; the largest
//!   proposal wins, times the safety `s`, capped at `fac_max` and `max_step`. After a step
//!   that a stop time cut below `min_step` the next step restarts at order 1 (the history lives
//!   on that grid).
//! * **Jacobian and LU reuse** (CVODE's, [`JacobianReuse::cvode`](crate::JacobianReuse::cvode)):
//!   `J` is evaluated at the start of a step only on the first step, after a Newton failure
//!   with a stale `J` (the step is then retried with the same `h`), or when it is `max_age`
//!   accepted steps old. `E` is refactorised when `J` changes or when `c` has moved by more
//!   than `lu_refresh_ratio` (default 30 %) since the last factorisation.
//! * **Failures**: a Newton failure with a fresh `J` shrinks `h` by `newton_failure_factor`
//!   (0.5), a refused state by `refusal_factor` (0.25); `max_newton_failures` /
//!   `max_refusals` failures in a row end in [`SolverError::NewtonFailure`] /
//!   [`SolverError::PersistentRefusal`]. A singular `E` counts as a Newton failure.
//! * **DAEs**: with a singular diagonal `M` the algebraic rows read `0 = f_i` and are solved
//!   exactly by the corrector (semi-explicit index 1). Their errors enter the error test like
//!   those of the differential components, as in `ode15s` and DASSL: for index 1 the algebraic
//!   components are as accurate as the differential ones, `O(h^{k+1})` locally. The starting
//!   derivative is `M⁻¹ f` on the differential rows and zero on the algebraic ones (a general
//!   `M` is factorised; if singular, the start uses `y' = 0` and relies on the corrector).
//! * **Dense output**: the interpolating polynomial of degree `k` through `D_0..D_k` of the
//!   last step, `y(t_n + s h) = D_0 + Σ_{j=1}^{k} D_j Π_{m=0}^{j−1} (s + m)/(m + 1)`.
//! * **Start**: order 1 with `D_1 = h y'(t_0)` and `h` from Hairer's `HINIT` (or
//!   [`Options::initial_step`]); or, through [`Bdf::with_history`], from `k + 1` given equally
//!   spaced values at order `k`.
//!
//! # Fixed-step mode
//!
//! With [`Options::fixed_step`] every step has that size (the last one clipped to the stop
//! time), there is no error test, the order ramps up by one per step to `fixed_order` (or
//! `max_order`), `E` is refactorised whenever `c` changes, and Newton runs with
//! [`BdfOptions::fixed_step_newton`] (tight: `κ = 1e-4` of the weights, whose tolerances then
//! only set this stopping scale — [`Options::fixed`] uses `1e-12`). A Newton failure there
//! refreshes `J` once and is otherwise fatal, as is a refusal. To verify the order `k` the
//! starting values must be `O(h^{k+1})`-accurate: pass the exact values to
//! [`Bdf::with_history`] (an order-1 start limits the global error to `O(h²)`).
//!
//! # Example
//!
//! ```
//! use mol_core::{OdeSystem, StateRefused};
//! use mol_time::bdf::{Bdf, BdfOptions};
//! use mol_time::{solve, Options, OutputSpec};
//!
//! /// The stiff `y' = −1000 (y − sin t) + cos t`, `y(0) = 0`, solved by `y = sin t`.
//! struct Stiff;
//! impl OdeSystem for Stiff {
//!     fn dim(&self) -> usize { 1 }
//!     fn rhs(&self, t: f64, y: &[f64], f: &mut [f64]) -> Result<(), StateRefused> {
//!         f[0] = -1000.0 * (y[0] - t.sin()) + t.cos();
//!         Ok(())
//!     }
//! }
//! let options = Options::with_tolerances(1e-6, 1e-9);
//! let mut bdf = Bdf::new(&Stiff, 0.0, &[0.0], &options, BdfOptions::default()).unwrap();
//! let sol = solve(&mut bdf, &Stiff, 1.0, &OutputSpec::at(vec![0.25, 0.5, 1.0])).unwrap();
//! for (t, y) in sol.t.iter().zip(&sol.y) {
//!     assert!((y[0] - t.sin()).abs() < 1e-5);
//! }
//! assert!(sol.stats.jacobian_evals < sol.stats.accepted_steps);
//! ```

mod attempt;
mod coefficients;
mod differences;
mod options;
mod select;
mod start;
#[cfg(test)]
mod tests;

pub use coefficients::MAX_ORDER;
pub use options::BdfOptions;

use crate::driver::{self, Core};
use crate::error::invalid;
use crate::jacobian::JacobianCache;
use crate::newton::{NewtonLimits, NewtonWork};
use crate::norm::ErrorWeights;
use crate::stepper::{check_initial_state, check_state};
use crate::{Options, SolverError};
use coefficients::Coefficients;
use differences::{DenseOutput, Differences};
use mol_core::OdeSystem;
use mol_linalg::IterationMatrix;

/// The variable-order BDF / NDF integrator; see the module documentation.
pub struct Bdf {
    core: Core,
    bdf: BdfOptions,
    coeffs: Coefficients,
    /// Newton limits of the adaptive and of the fixed-step mode.
    newton_limits: NewtonLimits,
    fixed_step_newton_limits: NewtonLimits,
    /// Order of the next attempt.
    order: usize,
    /// The spacing of the difference array.
    spacing: f64,
    /// Accepted steps since the last change of the spacing.
    n_equal_steps: usize,
    /// Iteration-dependent safety factor of the last attempt that passed Newton.
    safety: f64,
    diffs: Differences,
    dense: DenseOutput,
    weights: ErrorWeights,
    jac: JacobianCache,
    /// Whether `work.f` holds `f(t, y)` of the current state (right after a start).
    f_current: bool,
    lu: IterationMatrix<f64>,
    newton: NewtonWork,
    work: Work,
}

/// Scratch vectors of one step attempt.
struct Work {
    y_pred: Vec<f64>,
    psi: Vec<f64>,
    z: Vec<f64>,
    d: Vec<f64>,
    f: Vec<f64>,
}

impl Bdf {
    /// Sets up the integrator at `(t0, y0)`: validates the options and the state, evaluates
    /// `f(t0, y0)` and selects the first step (order 1).
    pub fn new<S: OdeSystem + ?Sized>(
        sys: &S,
        t0: f64,
        y0: &[f64],
        options: &Options,
        bdf: BdfOptions,
    ) -> Result<Self, SolverError> {
        let mut this = Self::allocate(sys, t0, y0, options, bdf)?;
        driver::StepMethod::start(&mut this, sys, f64::INFINITY)?;
        Ok(this)
    }

    /// Sets up the integrator from equally spaced starting values `history[j] = y(t0 − j·h)`,
    /// `j = 0..=k` (at least two values): the first step has order
    /// `k = min(history.len() − 1, max_order, fixed_order)` and size `h` (or
    /// `Options::fixed_step`, to which the history is re-interpolated). With exact values this
    /// gives the full order `k` from the first step, as order verification needs.
    pub fn with_history<S: OdeSystem + ?Sized>(
        sys: &S,
        t0: f64,
        h: f64,
        history: &[Vec<f64>],
        options: &Options,
        bdf: BdfOptions,
    ) -> Result<Self, SolverError> {
        if history.len() < 2 {
            return invalid("history (length)", history.len() as f64, ">= 2 values");
        }
        if !(h > 0.0 && h.is_finite()) {
            return invalid("h", h, "finite and > 0");
        }
        for y in history {
            check_initial_state(sys.dim(), y)?;
        }
        let mut this = Self::allocate(sys, t0, &history[0], options, bdf)?;
        this.start_from_history(h, history);
        Ok(this)
    }

    fn allocate<S: OdeSystem + ?Sized>(
        sys: &S,
        t0: f64,
        y0: &[f64],
        options: &Options,
        bdf: BdfOptions,
    ) -> Result<Self, SolverError> {
        let n = sys.dim();
        let core = Core::new(n, t0, options, bdf.jacobian)?;
        bdf.validate()?;
        check_state("t0", n, t0, y0)?;
        sys.mass().validate(n)?;
        let structure = sys.jacobian_structure();
        structure.validate(n)?;
        let mut diffs = Differences::new(n);
        diffs.start(y0, 0.0, y0);
        Ok(Self {
            core,
            coeffs: Coefficients::new(bdf.ndf),
            newton_limits: bdf.newton.limits(options.rtol),
            fixed_step_newton_limits: bdf.fixed_step_newton.limits(options.rtol),
            order: 1,
            spacing: 0.0,
            n_equal_steps: 0,
            safety: bdf.controller_settings.safety,
            diffs,
            dense: DenseOutput::constant(t0, y0),
            weights: ErrorWeights::new(options.rtol, options.atol.clone(), n),
            jac: JacobianCache::new(sys),
            f_current: false,
            lu: IterationMatrix::new(n, &structure),
            newton: NewtonWork::new(n),
            work: Work {
                y_pred: vec![0.0; n],
                psi: vec![0.0; n],
                z: vec![0.0; n],
                d: vec![0.0; n],
                f: vec![0.0; n],
            },
            bdf,
        })
    }

    /// Current order.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Highest order this run may use.
    fn order_cap(&self) -> usize {
        self.bdf.fixed_order.unwrap_or(self.bdf.max_order)
    }
}
