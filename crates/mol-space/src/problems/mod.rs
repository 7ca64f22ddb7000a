//! Named PDE systems with exact or published reference solutions, shared by the tests, the
//! examples and the benchmarks.
//!
//! | problem | fields | what it exercises | reference |
//! |---|---|---|---|
//! | [`Brusselator`] | 2 | reaction–diffusion, Dirichlet ends | Hairer & Wanner II, §IV.1, eq. (1.6) |
//! | [`Stefan`] | 1 + 2 globals | moving front as a global unknown, algebraic global | Neumann's similarity solution |
//! | [`RadialHeat`] | 1 | cylinder and sphere, symmetry at the axis | `J₀(j₀₁x)e^{−j₀₁²t}`, `sin(πx)/(πx) e^{−π²t}` |
//! | [`RobinHeat`] | 1 | Robin end | two eigenfunctions of the Robin problem |
//! | [`PeriodicAdvection`] | 1 | periodic ends, advection | two Fourier modes |
//! | [`CrossDiffusion`] | 2 | full diffusion matrix, algebraic field, mixed ends | manufactured solution |

mod brusselator;
mod cross_diffusion;
mod heat;
mod special;
mod stefan;

pub use brusselator::Brusselator;
pub use cross_diffusion::CrossDiffusion;
pub use heat::{PeriodicAdvection, RadialHeat, RobinHeat};
pub use special::{bessel_j0, erf, J0_FIRST_ZERO};
pub use stefan::Stefan;
