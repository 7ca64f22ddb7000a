//! Periodic steady states directly: Newton–Krylov shooting on the period map.
//!
//! For a system forced with period `T`, the periodic regime is the fixed point of the period
//! map `Φ_T` (one cycle of the integrator): `Φ_T(y0) = y0`. Integrating cycle after cycle
//! ([`crate::cycles::run_cycles`]) reaches it at the rate of the slowest multiplier of `DΦ_T`,
//! which for a diffusive problem is `e^{−λ₁T}`: `~1/(λ₁T)` cycles per decade, hundreds for fast
//! loading. [`shoot`] instead solves `Φ_T(y) − y = 0` by Newton's method, the linear systems
//! `(I − DΦ_T) d = r` by GMRES (`gmres.rs`) with products from the variational equation along
//! the cycle (`linearisation.rs`), and stops on the criterion of the transient run: the
//! difference of two consecutive plain cycles below the tolerance. Linear invariants (conserved directions,
//! where `I − DΦ_T` is singular) are handled by bordering; see [`shoot`].
//!
//! GMRES converges fast because the spectrum of `I − DΦ_T` is clustered: a diffusive mode of
//! rate `λ_n` has multiplier `e^{−λ_n T}`, so every mode with `λ_n T ≫ 1` gives an eigenvalue
//! ≈ 1 of `I − DΦ_T` and only the `~1/√(λ₁T)` slow modes give distinct small ones.
//!
//! # The iteration
//!
//! Each iteration integrates two consecutive cycles with the caller's stepper, `A` restarted
//! from the iterate `y` and `B` continuing the same integration from `Φ_T(y)`, and compares them
//! at the sample phases with the caller's measure, exactly as the brute-force runner
//! ([`run_cycles`](crate::cycles::run_cycles)) compares consecutive cycles. If the difference
//! is below the tolerance the run has converged and `B` is the periodic cycle (verified by a
//! plain cycle).
//! Otherwise Newton's step from `x = Φ_T(y)` (the start of `B`, with `r = Φ_T(x) − x` its end
//! minus start) solves
//!
//! ```text
//!     (I − M̂) d = r,      x ← x + d,
//! ```
//!
//! by GMRES with the products `M̂ v` of the variational equation along `B`. The plain cycle
//! between Newton steps costs one integration but gives the exact criterion of the transient
//! run and contracts every mode by its multiplier.
//!
//! **Conserved directions.** A linear invariant `ℓᵀ y` of the system (`ℓᵀ f ≡ 0`: the total mass
//! of a conservative discretisation integrated in its deviation from the exact total, or the
//! undamped highest mode of a Chebyshev collocation with substituted boundary fluxes) gives
//! `ℓᵀ M̂ = ℓᵀ`: `I − M̂` is singular, with the left null vector `ℓ`, and its null vector moves
//! the orbit to another value of the invariant. With the invariants orthonormalised into
//! `q_1..q_p`, GMRES solves the bordered system
//!
//! ```text
//!     (I − M̂ + Σ_j q_j q_jᵀ) d = r,
//! ```
//!
//! which is nonsingular when the null space of `I − M̂` is spanned by the invariants' directions,
//! and whose solution has `q_jᵀ d = q_jᵀ r = 0` (apply `q_iᵀ`: `q_iᵀ(I − M̂) = 0`) and so solves
//! the singular system inside the constraint set. After each update the state is projected back
//! onto `q_jᵀ x = q_jᵀ y_start` (round-off only).
//!
//! **Noise floor.** Every Newton iterate restarts the integrator, so the difference of `A` and
//! `B` contains the difference of two step sequences, of the order of the integration error.
//! When a Newton step no longer halves the difference, Newton stops and plain cycles continue
//! the integration (their step sequences converge as the state does), as in the transient run.
//!
//! **Globalisation.** A Newton iterate the integrator cannot integrate (a refused state, a step
//! size collapse) is retried with the step halved, up to six times.
//!
//! **Budgets.** The period integrations are bounded by `max_period_integrations`, each step by
//! the stepper's `Options::max_steps` and `Options::wall_clock`; the wall clock is also checked
//! before every GMRES product (with the `options` passed to [`shoot`]), and a
//! [`SolverError::WallClock`](crate::SolverError::WallClock) is never retried by halving.

mod gmres;
mod linearisation;
mod shooting;

pub use shooting::{shoot, ShootingReport, ShootingSettings};
