//! Periodic steady states directly: Newton–Krylov shooting on the period map.
//!
//! For a system forced with period `T`, the periodic regime is the fixed point of the period
//! map `Φ_T` (one cycle of the integrator): `Φ_T(y0) = y0`. Integrating cycle after cycle
//! ([`crate::cycles::run_cycles`]) reaches it at the rate of the slowest multiplier of `DΦ_T`,
//! which for a diffusive problem is `e^{−λ₁T}`: `~1/(λ₁T)` cycles per decade, hundreds for fast
//! loading. [`shoot`] instead solves `Φ_T(y) − y = 0` by Newton's method, the linear systems
//! `(I − DΦ_T) d = r` by GMRES (`gmres.rs`) with products from the variational equation along
//! the cycle (`linearisation.rs`), and stops on the criterion of the transient run: the difference of
//! two consecutive plain cycles below the tolerance. Linear invariants (conserved directions,
//! where `I − DΦ_T` is singular) are handled by bordering; see [`shoot`].
//!
//! GMRES converges fast because the spectrum of `I − DΦ_T` is clustered: a diffusive mode of
//! rate `λ_n` has multiplier `e^{−λ_n T}`, so every mode with `λ_n T ≫ 1` gives an eigenvalue
//! ≈ 1 of `I − DΦ_T` and only the `~1/√(λ₁T)` slow modes give distinct small ones.

mod gmres;
mod linearisation;
mod shooting;

pub use shooting::{shoot, ShootingReport, ShootingSettings, MAX_HALVINGS};
