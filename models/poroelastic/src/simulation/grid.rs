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
