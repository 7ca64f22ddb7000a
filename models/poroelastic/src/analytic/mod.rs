//! Analytical solutions of the paper's §3, each derived in its module and in
//! docs/theory.md (where the printed formulas disagree, the derivation is implemented).
//!
//! | name | type | validity |
//! |---|---|---|
//! | "lpe" full linear poroelasticity (eqs 3.14–3.16) | [`LinearPoroelastic`] | A ≪ 1, A ≪ √T |
//! | "et" early time, semi-infinite (eqs 3.3–3.6) | [`EarlyTime`] | also t ≲ 1/4 |
//! | "vf" very fast periodic, Stokes' 2nd problem (§3.4) | [`VeryFast`] | also √T ≪ 1 |
//! | "qs" quasi-static nonlinear (eqs 3.14–3.16) | [`QuasiStatic`] | T ≫ 1, any A |
//!
//! The linear solutions are written in x ∈ [0, 1] (boundary conditions applied at x = 0),
//! the quasi-static one in the Eulerian x ∈ [a(t), 1]. Supporting numerics: Fresnel
//! integrals ([`fresnel`]), adaptive Gauss–Kronrod quadrature ([`quadrature`]) and the
//! scales of §3.1 and §3.6 ([`Scales`]).

mod early_time;
pub mod fresnel;
mod linear;
pub mod quadrature;
mod quasi_static;
mod scales;
mod very_fast;

pub use early_time::{
    piston_extrema, piston_integral, piston_integral_derivative, EarlyTime, PistonExtrema,
};
pub use linear::LinearPoroelastic;
pub use quasi_static::QuasiStatic;
pub use scales::{spatial_mean_porosity, Scales};
pub use very_fast::VeryFast;

use crate::error::PoroError;

/// The fields of an analytical solution at position x and time t.
pub trait AnalyticSolution {
    /// Porosity φ(x, t).
    fn porosity(&self, x: f64, t: f64) -> Result<f64, PoroError>;
    /// Solid displacement u_s(x, t).
    fn displacement(&self, x: f64, t: f64) -> Result<f64, PoroError>;
    /// Solid velocity v_s(x, t).
    fn solid_velocity(&self, x: f64, t: f64) -> Result<f64, PoroError>;
    /// Fluid velocity v_f(x, t) (q = 0: φ v_f = −(1 − φ) v_s, eq. 2.20).
    fn fluid_velocity(&self, x: f64, t: f64) -> Result<f64, PoroError>;
}
