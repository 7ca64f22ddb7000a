//! # mol-core: the problem interface of the `mol` method-of-lines framework
//!
//! A user (or the spatial layer) describes a system
//!
//! ```text
//!     M y'(t) = f(t, y),      y(t0) = y0,      y ∈ ℝⁿ,
//! ```
//!
//! through the [`OdeSystem`] trait: its dimension, a *fallible* right-hand side (a state may be
//! refused, e.g. a porosity outside (0, 1); the integrator then rejects the step and retries
//! with a smaller one), the constant mass matrix `M` ([`MassMatrix`]: identity, diagonal — possibly
//! singular, i.e. an index-1 DAE with algebraic rows — or general), and optionally an analytic
//! Jacobian `J = ∂f/∂y` together with its structure ([`JacobianStructure`]: dense, banded or
//! sparse). The structure is what lets the time layer colour a finite-difference Jacobian and pick
//! a banded or sparse factorisation.
//!
//! Matrices live in [`Matrix`], one storage per structure: dense (faer's `Mat`), LAPACK-style
//! general band ([`BandMatrix`]) and compressed sparse column ([`CscMatrix`]).
//!
//! Everything is `f64`: the integrators need `f64` and `Complex<f64>` only, and a concrete scalar
//! keeps the hot loops free of conversions (see `docs/integrators.md`).

mod band;
mod csc;
mod error;
mod mass;
mod matrix;
pub mod metrics;
mod structure;
mod system;

pub use band::BandMatrix;
pub use csc::CscMatrix;
pub use error::{StateRefused, StructureError};
pub use mass::MassMatrix;
pub use matrix::Matrix;
pub use structure::{JacobianStructure, SparsityPattern};
pub use system::OdeSystem;
