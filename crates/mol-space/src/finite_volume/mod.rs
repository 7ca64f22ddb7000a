//! Cell-centred finite volumes on `ξ ∈ [0, 1]`.
//!
//! The unknowns are the cell averages `ū_i` of each field (weighted by `x^k` in radial
//! geometry). With `V_i(t) = ∫ x^k dx` over the cell's physical extent, `w = x^k` at the faces
//! and `G` the flux through a face moving with the map, the balance of cell `i` is
//!
//! ```text
//!     d(V_i ū_i)/dt = −(w_{i+1/2} G_{i+1/2} − w_{i−1/2} G_{i−1/2}) + V_i S_i,
//! ```
//!
//! (divided by the cell's ξ-width, so that the metric is `μ_i = h` on a slab), and
//! `Σ V_i ū_i` changes only by the boundary fluxes and the sources, to round-off: the face
//! fluxes cancel in pairs; at the axis `x = 0` the face weight vanishes (the symmetry
//! condition). At an interior face between cells `L` and `R`, at distances `d_L`, `d_R` from it
//! (`Δ = d_L + d_R`),
//!
//! ```text
//!     G_f = −D_f (ū_R − ū_L) / (h Δ) + A(x_f, t, u_f) − v_f u_f,   u_f = (d_R ū_L + d_L ū_R)/Δ,
//! ```
//!
//! with the face diffusion matrix `D_f` the arithmetic mean `(d_R D_L + d_L D_R)/Δ` or, on its
//! diagonal, the harmonic mean `Δ/(d_L/D_L + d_R/D_R)` of the cell matrices
//! `D_i = D(x_i, t, ū_i)` ([`FaceMean`]; Patankar, *Numerical Heat Transfer and Fluid Flow*
//! (1980) §4.2-3). Advection is central (second order; it needs a cell Péclet number
//! `|A_u − v| h Δ / D` below about 2 to stay oscillation-free, which diffusion-dominated
//! problems such as the poroelastic one satisfy). The source is evaluated at the centre with the
//! mean of the two face gradients. Boundary faces:
//!
//! * flux: the prescribed `G` exactly;
//! * Dirichlet: `G` from the boundary value and the gradient of the quadratic through
//!   `(ξ_b, g)` and the two nearest centres, second-order accurate and still in the stencil;
//! * Robin `α u + β F = g`: the same quadratic, with the boundary value solved from the
//!   condition by Newton's method (the `faces` module);
//! * periodic: an interior face between the last and the first cell.
//!
//! On a face declared a material interface ([`FiniteVolume::with_interfaces`]), where the
//! coefficients and the solution jump, the system's potential form
//! `(D u_x)_a = K_a ∂ψ_a/∂x` ([`PdeSystem::potential`](crate::PdeSystem::potential)) gives
//! the two-point flux of the continuous potential with the harmonic mean of the mobility
//! (the two-point flux approximation of porous-media codes; Aziz & Settari, *Petroleum
//! Reservoir Simulation* (1979) §5.3):
//!
//! ```text
//!     G_f = −(ψ_R − ψ_L) / (h (d_L/K_L + d_R/K_R)) + A(x_f, t, u_f) − v_f u_f,
//! ```
//!
//! `ψ`, `K` evaluated in each cell (at its centre, so by the material on its side). It is
//! exact for the steady flux through layers of piecewise-constant `K` and `ψ = u`.
//!
//! A field without a boundary value of its own at an end (flux condition) enters another
//! field's boundary flux with the linear extrapolation of its two nearest centres. Every face
//! depends on two neighbouring cells, so `∂r/∂u` is block-tridiagonal (bandwidth `2M − 1`
//! for `M` fields numbered cell by cell), with corner blocks when periodic.

pub(crate) mod faces;
mod grid;
mod jacobian;
mod operator;
pub mod reconstruct;

pub use grid::{Grid, MIN_CELLS};

use faces::Gap;

use crate::{Side, SpaceError};

/// How the face diffusivity is formed from the two adjacent cells.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FaceMean {
    /// Distance-weighted arithmetic mean (linear interpolation), the default; the right
    /// choice for degenerate nonlinear diffusion (`D(u) → 0`, e.g. the porous-medium
    /// equation), where it lets a front advance into an empty cell.
    #[default]
    Arithmetic,
    /// Distance-weighted harmonic mean: the exact flux of a piecewise-constant diffusivity,
    /// for coefficients that jump in space. A cell with `D = 0` makes its faces
    /// impermeable, so it freezes the front of a degenerate diffusion (measured on the
    /// Barenblatt solution: the error does not decrease under refinement).
    Harmonic,
}

/// Cell-centred finite-volume discretisation of the unit interval.
#[derive(Debug, Clone, PartialEq)]
pub struct FiniteVolume {
    grid: Grid,
    mean: FaceMean,
    /// The interior faces (`k` is the face between cells `k` and `k + 1`) on material
    /// interfaces, increasing, followed by `usize::MAX` so that the residual's loop compares
    /// one index per face.
    interfaces: Vec<usize>,
    /// The boundary reconstruction of each end as weights ([`reconstruct::boundary_weights`]).
    end_weights: [([usize; 3], [f64; 3], [f64; 3]); 2],
    /// The grid's face and cell factors of the residual.
    stencil: Stencil,
}

/// The grid's factors of the residual, computed once: each interior face's [`Gap`], the
/// wrap-around face of periodic ends, and the cells' reciprocal widths.
#[derive(Debug, Clone, PartialEq)]
struct Stencil {
    /// Face `i` between cells `i` and `i + 1`.
    gaps: Vec<Gap>,
    /// The face at `ξ = 0 ≡ 1` between the last and the first cell.
    wrap: Gap,
    /// `1/(ξ_{i+1/2} − ξ_{i−1/2})`.
    inverse_volumes: Vec<f64>,
}

impl Stencil {
    fn new(grid: &Grid) -> Self {
        let (c, f) = (grid.centres(), grid.faces());
        let n = grid.cells();
        Self {
            gaps: (0..n - 1)
                .map(|i| Gap::new(f[i + 1] - c[i], c[i + 1] - f[i + 1]))
                .collect(),
            wrap: Gap::new(1.0 - c[n - 1], c[0]),
            inverse_volumes: grid.volumes().iter().map(|v| 1.0 / v).collect(),
        }
    }
}

impl FiniteVolume {
    /// Finite volumes on `grid`, arithmetic face mean.
    pub fn new(grid: Grid) -> Self {
        let end_weights = [
            reconstruct::boundary_weights(&grid, Side::Left),
            reconstruct::boundary_weights(&grid, Side::Right),
        ];
        Self {
            stencil: Stencil::new(&grid),
            grid,
            mean: FaceMean::default(),
            interfaces: vec![usize::MAX],
            end_weights,
        }
    }

    /// The same discretisation with the faces at `points` (each an interior face of the grid,
    /// to 1e-12: [`Grid::with_faces_at`] makes such a grid) declared material interfaces:
    /// their flux is the two-point flux of the system's potential (module documentation).
    pub fn with_interfaces(mut self, points: &[f64]) -> Result<Self, SpaceError> {
        let f = self.grid.faces();
        let mut interfaces = Vec::with_capacity(points.len() + 1);
        for &p in points {
            let k = (1..f.len() - 1)
                .find(|&k| (f[k] - p).abs() <= 1e-12)
                .ok_or(SpaceError::InvalidParameter {
                    name: "interface",
                    value: p,
                    allowed: "an interior face of the grid",
                })?;
            interfaces.push(k - 1);
        }
        interfaces.sort_unstable();
        interfaces.dedup();
        interfaces.push(usize::MAX);
        self.interfaces = interfaces;
        Ok(self)
    }

    /// The positions `ξ` of the interface faces.
    pub fn interfaces(&self) -> Vec<f64> {
        let f = self.grid.faces();
        self.interfaces
            .iter()
            .filter(|&&k| k != usize::MAX)
            .map(|&k| f[k + 1])
            .collect()
    }

    /// `cells` uniform cells.
    pub fn uniform(cells: usize) -> Result<Self, SpaceError> {
        Ok(Self::new(Grid::uniform(cells)?))
    }

    /// `cells` cells clustered towards `side` (see [`Grid::clustered`]).
    pub fn clustered(cells: usize, towards: Side, beta: f64) -> Result<Self, SpaceError> {
        Ok(Self::new(Grid::clustered(cells, towards, beta)?))
    }

    /// The same discretisation with another face mean.
    pub fn with_face_mean(mut self, mean: FaceMean) -> Self {
        self.mean = mean;
        self
    }

    /// The face mean in use.
    pub fn face_mean(&self) -> FaceMean {
        self.mean
    }

    /// The grid.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }
}
