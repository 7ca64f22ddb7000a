//! # mol-time: implicit time integrators for `M y' = f(t, y)`
//!
//! Three families, each adaptive with dense output and statistics, behind one [`Stepper`]
//! interface:
//!
//! * `bdf`: variable-order (1–5), variable-step BDF in the style of CVODE / ode15s;
//! * `radau`: Radau IIA, 3 stages, order 5, after Hairer & Wanner's RADAU5;
//! * `sdirk`: L-stable, stiffly accurate singly diagonally implicit Runge–Kutta methods with
//!   embedded error estimators, one engine driven by Butcher tableaus given as data.
//!
//! The pieces they share live once: the weighted RMS error norm ([`norm`]), step controllers
//! ([`controller`]), Hairer's initial step ([`initial_step`]), the simplified Newton iteration
//! ([`newton`]), the Jacobian cache with coloured finite differences ([`jacobian`],
//! [`colouring`]), the output driver ([`output`]) and the statistics ([`Stats`]).

pub mod bdf;
pub mod cancel;
pub mod colouring;
pub mod controller;
pub mod cycles;
mod error;
pub mod initial_step;
pub mod jacobian;
mod method;
pub mod newton;
pub mod norm;
mod options;
pub mod output;
pub mod periodic;
pub mod radau;
pub mod sdirk;
mod stats;
mod stepper;
pub mod wall_clock;

pub use cancel::Cancel;
pub use error::SolverError;
pub use method::{AnyStepper, Method, UnknownMethod, METHOD_NAMES};
pub use options::{Options, Tolerance};
pub use output::{integrate, solve, OutputSpec, Solution};
pub use stats::Stats;
pub use stepper::{check_initial_state, check_state, check_stop_time, step_floor, Stepper};
pub use wall_clock::WallClock;
