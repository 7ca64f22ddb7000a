//! # mol-time: implicit time integrators for `M y' = f(t, y)`
//!
//! Three families, each adaptive with dense output and statistics, behind one [`Stepper`]
//! interface:
//!
//! * [`bdf`]: variable-order (1–5), variable-step BDF in the style of CVODE / ode15s;
//! * [`radau`]: Radau IIA, 3 stages, order 5, after Hairer & Wanner's RADAU5;
//! * [`sdirk`]: L-stable, stiffly accurate singly diagonally implicit Runge–Kutta methods with
//!   embedded error estimators, one engine driven by Butcher tableaus given as data.
//!
//! [`Method`] picks one by value (or by name). Each method supplies one step *attempt*; one
//! driver (`driver/`) owns the loop around it for all of them: the budgets, the stop time, the
//! step floor, the failures and their typed errors, and the Jacobian policy
//! (`jacobian_policy.rs`, tuned by [`JacobianReuse`]). The other pieces they share live once
//! too: the weighted RMS error norm, the step controllers ([`ControllerSettings`]), Hairer's
//! initial step, the simplified Newton iteration ([`NewtonSettings`]), the Jacobian by
//! coloured finite differences, and the output driver ([`solve`], [`integrate`]). On top:
//! [`cycles`] integrates periodically forced problems cycle by cycle, [`periodic`] finds
//! their periodic state by shooting.

pub mod bdf;
mod colouring;
mod controller;
pub mod cycles;
mod driver;
mod error;
mod initial_slope;
mod initial_step;
mod jacobian;
mod jacobian_policy;
mod method;
mod newton;
mod norm;
mod options;
mod output;
pub mod periodic;
pub mod radau;
pub mod sdirk;
mod stats;
mod stepper;
mod wall_clock;

pub use controller::{ControllerKind, ControllerSettings};
pub use error::SolverError;
pub use jacobian_policy::JacobianReuse;
pub use method::{AnyStepper, Method, UnknownMethod, METHOD_NAMES};
pub use newton::NewtonSettings;
pub use options::{Options, Tolerance};
pub use output::{integrate, solve, OutputSpec, Solution};
pub use stats::Stats;
pub use stepper::Stepper;
pub use wall_clock::WallClock;
