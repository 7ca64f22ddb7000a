//! # poroelastic: periodic loading of a soft porous layer
//!
//! The framework-independent half of the model of Fiori, Pramanik & MacMinn, "Flow and
//! Deformation due to Periodic Loading in a Soft Porous Material" (equation numbers refer to
//! the LaTeX source in shared/paper, counted per section; the derivations and the discrepancies with its printed formulas are in
//! `docs/theory.md`). A 1D layer a(t) ≤ x ≤ 1 of relaxed porosity φ0 is compressed by a
//! permeable piston at x = a(t) against an impermeable wall at x = 1; with zero total flux
//! the porosity obeys (dimensionless, eq. 2.25)
//!
//! ```text
//! ∂φ/∂t = ∂/∂x [D(φ) ∂φ/∂x],   D(φ) = (1 − φ) k(φ) dσ'/dφ,
//! D ∂φ/∂x = (1 − φ) ȧ at x = a(t),   ∂φ/∂x = 0 at x = 1,   φ(x, 0) = φ0.
//! ```
//!
//! - [`constitutive`]: the elasticity and permeability laws as traits ([`Elasticity`],
//!   [`Permeability`]), the built-in laws, their run-time choice by name and parameters
//!   (`power-law:n=3`: [`ElasticitySpec`], [`PermeabilitySpec`], [`ElasticityLaw`],
//!   [`PermeabilityLaw`]) and the pair [`Constitutive`] that the model
//!   code is generic over, with D(φ), D'(φ) and the Lagrangian D_L(J).
//! - [`loading`]: the piston motion ([`Loading`]; [`CosineLoading`], [`RampHold`], [`Ramped`]).
//! - [`protocol`]: displacement or stress control, waveforms (sine, step, ramp-hold, table)
//!   and a static pre-load ([`Protocol`]).
//! - [`parameters`]: validated (φ0, A, T).
//! - [`defaults`]: the measured default numerics (resolution, tolerances).
//! - [`diagnosis`]: what to change after a failed run, with a second integrator's opinion on
//!   a breakdown the advice alone cannot explain.
//! - [`analytic`]: the analytical solutions of §3 ("lpe", "et", "vf", "qs") and scales.
//! - [`dimensional`]: T_pe = μL²/(k0 M) and the paper's Table 1.
//! - [`simulation`]: the formulations on the spatial layer, derived fields, and runs to the
//!   periodic regime.

pub mod analytic;
pub mod constitutive;
pub mod defaults;
pub mod diagnosis;
pub mod dimensional;
pub mod error;
pub mod loading;
pub mod parameters;
pub mod protocol;
pub mod simulation;

pub use constitutive::{
    Constitutive, Elasticity, ElasticityKind, ElasticityLaw, ElasticitySpec, Permeability,
    PermeabilityKind, PermeabilityLaw, PermeabilitySpec, StandardConstitutive,
};
pub use error::PoroError;
pub use loading::{CosineLoading, Loading, RampHold, Ramped};
pub use parameters::Parameters;
pub use protocol::{Control, Protocol, Waveform, WaveformKind};
