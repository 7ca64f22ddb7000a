//! Radau IIA, 3 stages, order 5, after Hairer & Wanner's RADAU5 (*Solving ODEs II*, 2nd ed.,
//! Springer 1996, §IV.8; the code RADAU5 of 1996 with Gustafsson's step control).
//!
//! For `M y' = f(t, y)` with constant (possibly singular diagonal, or general) mass matrix `M`,
//! one step from `(t_n, y_n)` with size `h` solves the collocation equations for the stage
//! increments `Z_i = Y_i − y_n`,
//!
//! ```text
//!     M Z_i = h Σ_j a_ij f(t_n + c_j h, y_n + Z_j),     i = 1, 2, 3,       y_{n+1} = y_n + Z₃,
//! ```
//!
//! with the Radau IIA coefficients (`coefficients`): order 5, stage order 3, L-stable and
//! stiffly accurate, so algebraic rows (`M_ii = 0`, index 1) are integrated directly. The pieces:
//!
//! * `newton`: simplified Newton on the stage equations, decoupled by the eigenbasis `T` of
//!   `A⁻¹` into one real system `(γ/h·M − J)` and one complex system `((α + iβ)/h·M − J)`,
//!   factorised with [`mol_linalg::IterationMatrix`] over `f64` and `faer::c64`; RADAU5's
//!   convergence rate / `η` stopping rule with threshold `κ` (`FNEWT`); starting values by
//!   extrapolating the previous collocation polynomial (`dense`).
//! * `estimate`: the embedded error estimate filtered through `(γ/h·M − J)⁻¹`, with the second
//!   filtered estimate at the first step and after a rejection.
//! * `control`: RADAU5's step-size rule, Gustafsson's predictive control by default.
//! * `step`: the attempt the step driver every method shares runs (budgets, stop time, floor,
//!   failures and the Jacobian policy: `docs/integrators.md`).
//! * Jacobian reuse ([`JacobianReuse::radau5`](crate::JacobianReuse::radau5)): after an
//!   accepted step whose Newton iteration contracted with `θ ≤ θ̄` (`THET = 0.001`) the Jacobian
//!   is kept; if moreover the proposed `h_new/h ∈ [quot1, quot2]` (`[1, 1.2]`) the step size and
//!   both LU factorisations are kept.
//! * Failures: a state refused by `f`, a diverging Newton iteration (`θ ≥ 0.99` or budget
//!   exhausted), a non-finite update or a singular iteration matrix reject the step with `h`
//!   halved (as RADAU5), with a fresh Jacobian unless it is already fresh; a Newton iteration that
//!   converges too slowly shrinks `h` by RADAU5's predicted factor. An error-test rejection uses
//!   the controller's proposal, or `h/10` at the very first step. RADAU5 stops after five
//!   singular matrices in a row; here they count among the Newton failures.
//!
//! Statistics ([`crate::Stats`]): `rhs_evals` counts every `f` evaluation outside
//! finite-difference Jacobians (three per Newton iteration, one per accepted step for
//! `f(t_{n+1}, y_{n+1})`, one per second error estimate, one or two for the initial step);
//! `lu_factorisations` counts the real and the complex factorisation once each, i.e. twice
//! RADAU5's `NDEC`; `newton_failures` counts divergent, non-finite and too-slow iterations and
//! singular matrices;
//! `rejected_steps` counts error-test rejections only; the `max_steps` budget counts every step
//! attempt (RADAU5's `NSTEP`).
//!
//! Tolerances: the error test uses `Options::rtol`, `Options::atol` as given (as every
//! integrator of this crate); `RadauOptions::radau5_tolerances` switches on RADAU5's own
//! transformation `rtol' = 0.1·rtol^{2/3}`, which targets the global rather than the local
//! error and saves steps at tight tolerances. All norms (Newton, error test) use RADAU5's weights
//! `atol + rtol|y_n|` from the start of the step.
//!
//! Initial step: `Options::initial_step` if given, otherwise Hairer's algorithm `HINIT` with
//! order 3, the order of the embedded estimate (RADAU5 itself
//! starts from `h = 10⁻⁶` when none is given; the estimate adapts faster and costs one `f`).
//!
//! Fixed-step mode (`Options::fixed_step`): every step has the given size (the last one clipped
//! to the stop time), no error estimate is computed, and Newton iterates until
//! `η‖ΔW‖ ≤ min(κ, 100ε/rtol)` (round-off level with the tight tolerances of
//! [`crate::Options::fixed`]); a refused state or a Newton failure with a fresh Jacobian is an
//! error, since there is no smaller step to fall back to.

mod coefficients;
mod control;
mod dense;
mod estimate;
mod newton;
mod options;
mod solver;
mod step;
#[cfg(test)]
mod tests;

pub use options::RadauOptions;
pub use solver::Radau5;
