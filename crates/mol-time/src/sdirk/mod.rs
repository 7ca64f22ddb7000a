//! Singly diagonally implicit Runge–Kutta methods driven by tableaus as data.
//!
//! One engine ([`Sdirk`]) integrates `M y' = f(t, y)` with any stiffly accurate (E)SDIRK
//! tableau with an embedded pair ([`SdirkTableau`], checked on construction). A step of size
//! `h` from `(t_n, y_n)` solves the stages one after another,
//!
//! ```text
//!     M (Z_i − y_n) = h Σ_{j≤i} a_ij f(t_n + c_j h, Z_j),      i = 1, …, s,
//! ```
//!
//! each by simplified Newton with the single iteration matrix `E = M/(hγ) − J` (all stages share
//! the diagonal `γ`, so one LU serves the whole step, and further steps as long as `h` and `J`
//! are kept), and takes `y_{n+1} = Z_s` (stiff accuracy: `a_sj = b_j`). This is what makes
//! index-1 DAEs with a singular diagonal `M` work: `y_{n+1}` is a stage, so it satisfies the
//! algebraic equations. The embedded weights `b̂` give the error estimate, filtered through `E`
//! for stiff problems; dense output is a cubic Hermite interpolant. The pieces:
//!
//! * [`tableau`]: the tableau type and its checks; [`tableaus`]: the registered methods and
//!   [`all_tableaus`];
//! * `stages`: stage equations, predictors, error estimate; `dense`: dense output;
//! * `stepper`: the state, the attempt the step driver every method shares runs (budgets, stop
//!   time, floor, failures and the Jacobian policy: `docs/integrators.md`), step-size control.
//!
//! References: E. Hairer, G. Wanner, *Solving Ordinary Differential Equations II*, 2nd ed.,
//! Springer 1996, §IV.6 (SDIRK methods), §IV.8 (implementation), §IV.15 (order reduction);
//! C. A. Kennedy, M. H. Carpenter, *Diagonally Implicit Runge–Kutta Methods for Ordinary
//! Differential Equations. A Review*, NASA/TM–2016–219173.

mod dense;
mod options;
mod stages;
mod stepper;
pub mod tableau;
pub mod tableaus;

pub use options::SdirkOptions;
pub use stepper::Sdirk;
pub use tableau::{SdirkTableau, TableauData, TableauError};
pub use tableaus::{all_tableaus, esdirk324l2sa, esdirk436l2sa, sdirk4, tableau_registry};

#[cfg(test)]
mod tests;
