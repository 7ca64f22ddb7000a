//! # mol-problems: named test problems with exact or published reference solutions
//!
//! Shared by the tests, benchmarks and examples of every crate, so that an integrator is judged
//! on the same problems everywhere.
//!
//! | problem | n | kind | reference |
//! |---|---|---|---|
//! | [`Robertson`] | 3 | stiff chemical kinetics | Test Set for IVP Solvers (Mazzia & Magherini), t = 1e11 |
//! | [`RobertsonDae`] | 3 | index-1 DAE (conservation row) | same values |
//! | [`Hires`] | 8 | stiff, plant physiology | Test Set, t = 321.8122 |
//! | [`VanDerPol`] | 2 | stiff relaxation oscillator | Test Set (ε = 1e-6), t = 2 |
//! | [`ProtheroRobinson`] | 1 | stiff, exact solution | y = sin t |
//! | [`LinearDecay`] | 2 | linear, exact solution | y = e^{−t}(cos t, −sin t) |
//! | [`RefuseAfter`] | 1 | fault injection: refuses every state after a time | y = e^{−t} before it |
//! | [`RefuseFirst`] | 1 | fault injection: refuses its first evaluations after t = 0 | y = e^{−t} |
//!
//! Every problem provides its analytic Jacobian; [`WithoutJacobian`] hides it, so that the
//! coloured finite-difference Jacobian can be exercised on the same problems.

mod faults;
mod hires;
mod linear;
mod reference;
mod robertson;
mod van_der_pol;
mod without_jacobian;

pub use faults::{RefuseAfter, RefuseFirst};
pub use hires::Hires;
pub use linear::{LinearDecay, ProtheroRobinson};
pub use reference::{scaled_error, ReferenceProblem};
pub use robertson::{Robertson, RobertsonDae};
pub use van_der_pol::VanDerPol;
pub use without_jacobian::WithoutJacobian;
