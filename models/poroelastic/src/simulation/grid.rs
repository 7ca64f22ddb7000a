//! The spatial grid of a run: Chebyshev collocation of degree `n` (`n + 1` Gauss–Lobatto
//! points) or `n` finite volumes, uniform or clustered toward the piston by the tanh map of
//! strength β (`mol_space::FiniteVolume::clustered`).

use crate::PoroError;
use mol_space::{AnyDiscretisation, Chebyshev, FiniteVolume, Side};

/// Spatial discretisation of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Grid {
    /// Chebyshev collocation of this degree (`n + 1` points).
    Chebyshev(usize),
    /// Uniform finite volumes, this many cells.
    FiniteVolume(usize),
    /// Finite volumes clustered toward the piston (cells, clustering strength β).
    FiniteVolumeClustered(usize, f64),
}

impl Grid {
    /// The resolution: Chebyshev degree or number of cells.
    pub fn resolution(&self) -> usize {
        match *self {
            Grid::Chebyshev(n) | Grid::FiniteVolume(n) | Grid::FiniteVolumeClustered(n, _) => n,
        }
    }

    /// Builds the finite volumes of a layered material: the face nearest to each of
    /// `boundaries` moved onto it (`mol_space::Grid::with_faces_at`) and those of
    /// `interfaces` (ends between different materials) taking the two-point potential flux.
    /// Chebyshev collocation is refused: its polynomial cannot follow the jumps of `J` (a
    /// [`PoroError::LayeredSetting`] naming `discretisation` and the finite volumes).
    pub fn build_layered(
        &self,
        boundaries: &[f64],
        interfaces: &[f64],
    ) -> Result<AnyDiscretisation, PoroError> {
        let grid = match *self {
            Grid::Chebyshev(_) => {
                return Err(PoroError::LayeredSetting {
                    name: "discretisation",
                    value: "chebyshev".into(),
                    allowed: "finite-volume (J and φ jump at the interfaces, which a single \
                              polynomial cannot follow; the finite volumes put faces on them)",
                })
            }
            Grid::FiniteVolume(n) => mol_space::Grid::uniform(n)?,
            Grid::FiniteVolumeClustered(n, beta) => {
                mol_space::Grid::clustered(n, Side::Left, beta)?
            }
        };
        let grid = grid.with_faces_at(boundaries)?;
        Ok(FiniteVolume::new(grid).with_interfaces(interfaces)?.into())
    }

    /// Builds the discretisation.
    pub fn build(&self) -> Result<AnyDiscretisation, PoroError> {
        Ok(match *self {
            Grid::Chebyshev(n) => Chebyshev::new(n)?.into(),
            Grid::FiniteVolume(n) => FiniteVolume::uniform(n)?.into(),
            Grid::FiniteVolumeClustered(n, beta) => {
                FiniteVolume::clustered(n, Side::Left, beta)?.into()
            }
        })
    }
}
