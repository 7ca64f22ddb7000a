//! Cell-centred grids on `ξ ∈ [0, 1]`: faces `0 = ξ_{1/2} < … < ξ_{n+1/2} = 1`, centres at the
//! midpoints of their faces (the centroid, so that the centre value is a second-order
//! approximation of the cell average), volumes `V_i = ξ_{i+1/2} − ξ_{i−1/2}`.
//!
//! The clustered grid is the image of a uniform grid in `s ∈ [0, 1]` under the smooth one-sided
//! tanh stretching (Vinokur, J. Comput. Phys. 50 (1983) 215–234)
//!
//! ```text
//!     towards ξ = 0:  ξ(s) = 1 − tanh(β (1 − s)) / tanh β,
//!     towards ξ = 1:  ξ(s) = tanh(β s) / tanh β,
//! ```
//!
//! whose ratio of largest to smallest cell is about `cosh² β` and whose neighbouring cells
//! differ by a factor `1 + O(1/n)`, the condition under which the two-point face gradients keep
//! the scheme second-order accurate (Manteuffel & White, Math. Comp. 47 (1986) 511–535).

use crate::{Side, SpaceError};

/// Minimum number of cells (the boundary reconstructions use three).
pub const MIN_CELLS: usize = 3;

/// A cell-centred grid of the unit interval.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    faces: Vec<f64>,
    centres: Vec<f64>,
    volumes: Vec<f64>,
}

impl Grid {
    /// `cells` equal cells.
    pub fn uniform(cells: usize) -> Result<Self, SpaceError> {
        check_cells(cells)?;
        let faces = (0..=cells).map(|k| k as f64 / cells as f64).collect();
        Self::from_faces(faces)
    }

    /// `cells` cells clustered towards `side` by the tanh map with strength `beta > 0`
    /// (see the module documentation; `beta = 2` gives a size ratio of about 14).
    pub fn clustered(cells: usize, towards: Side, beta: f64) -> Result<Self, SpaceError> {
        check_cells(cells)?;
        if !(beta > 0.0) || !beta.is_finite() {
            return Err(SpaceError::InvalidParameter {
                name: "beta",
                value: beta,
                allowed: "positive and finite",
            });
        }
        let tb = beta.tanh();
        let faces = (0..=cells)
            .map(|k| {
                let s = k as f64 / cells as f64;
                match towards {
                    Side::Left => 1.0 - (beta * (1.0 - s)).tanh() / tb,
                    Side::Right => (beta * s).tanh() / tb,
                }
            })
            .collect();
        Self::from_faces(faces)
    }

    /// A grid with the given faces, which must increase strictly from exactly 0 to exactly 1.
    pub fn from_faces(mut faces: Vec<f64>) -> Result<Self, SpaceError> {
        check_cells(faces.len().saturating_sub(1))?;
        let last = faces.len() - 1;
        // The maps above hit the ends up to round-off; pin them.
        for (k, target) in [(0, 0.0), (last, 1.0)] {
            if (faces[k] - target).abs() > 1e-12 {
                return Err(SpaceError::InvalidGrid {
                    index: k,
                    value: faces[k],
                });
            }
            faces[k] = target;
        }
        if let Some(k) = (1..faces.len()).find(|&k| !(faces[k] > faces[k - 1])) {
            return Err(SpaceError::InvalidGrid {
                index: k,
                value: faces[k],
            });
        }
        let centres = faces.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
        let volumes = faces.windows(2).map(|w| w[1] - w[0]).collect();
        Ok(Self {
            faces,
            centres,
            volumes,
        })
    }

    /// The same number of cells with, for each point of `points` (strictly inside (0, 1),
    /// increasing), the face nearest to it moved onto it: a grid whose faces include given
    /// interior points (material interfaces). Two points with the same nearest face need
    /// more cells.
    pub fn with_faces_at(&self, points: &[f64]) -> Result<Self, SpaceError> {
        let mut faces = self.faces.clone();
        let mut last = 0;
        for &p in points {
            if !(p > 0.0 && p < 1.0) {
                return Err(SpaceError::InvalidParameter {
                    name: "interface",
                    value: p,
                    allowed: "strictly inside (0, 1)",
                });
            }
            let k = (1..faces.len() - 1)
                .min_by(|&i, &j| {
                    (self.faces[i] - p)
                        .abs()
                        .total_cmp(&(self.faces[j] - p).abs())
                })
                .ok_or(SpaceError::TooFew {
                    what: "interior faces",
                    found: 0,
                    minimum: points.len(),
                })?;
            if k <= last {
                return Err(SpaceError::InvalidParameter {
                    name: "interface",
                    value: p,
                    allowed: "increasing, each nearest to its own face (more cells needed)",
                });
            }
            faces[k] = p;
            last = k;
        }
        Self::from_faces(faces)
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.volumes.len()
    }

    /// Faces `ξ_{i+1/2}`, `cells + 1` of them.
    pub fn faces(&self) -> &[f64] {
        &self.faces
    }

    /// Cell centres.
    pub fn centres(&self) -> &[f64] {
        &self.centres
    }

    /// Cell volumes (widths).
    pub fn volumes(&self) -> &[f64] {
        &self.volumes
    }
}

fn check_cells(cells: usize) -> Result<(), SpaceError> {
    if cells < MIN_CELLS {
        return Err(SpaceError::TooFew {
            what: "cells",
            found: cells,
            minimum: MIN_CELLS,
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clustered_grid_is_monotone_and_finest_at_the_chosen_end() {
        for side in [Side::Left, Side::Right] {
            let g = Grid::clustered(40, side, 2.0).unwrap();
            let v = g.volumes();
            let (small, large) = match side {
                Side::Left => (v[0], v[39]),
                Side::Right => (v[39], v[0]),
            };
            // Size ratio ≈ cosh²β · (1 + O(1/n)) = 14.2 for β = 2.
            assert!(
                (large / small - 2f64.cosh().powi(2)).abs() < 1.5,
                "{}",
                large / small
            );
            assert!((v.iter().sum::<f64>() - 1.0).abs() <= 1e-15);
            // Smooth: neighbouring cells differ by 1 + O(1/n).
            assert!(v.windows(2).all(|w| (w[1] / w[0] - 1.0).abs() < 0.2));
        }
        assert!(Grid::clustered(10, Side::Left, 0.0).is_err());
        assert!(Grid::uniform(2).is_err());
        assert!(Grid::from_faces(vec![0.0, 0.5, 0.4, 1.0]).is_err());
        assert!(Grid::from_faces(vec![0.0, 0.3, 0.6, 0.9]).is_err());
    }

    #[test]
    fn faces_move_onto_the_interfaces() {
        let g = Grid::uniform(10)
            .unwrap()
            .with_faces_at(&[0.33, 0.57])
            .unwrap();
        assert_eq!(g.faces()[3], 0.33);
        assert_eq!(g.faces()[6], 0.57);
        assert_eq!(g.faces()[5], 0.5);
        assert_eq!(g.cells(), 10);
        assert!(Grid::uniform(10)
            .unwrap()
            .with_faces_at(&[0.31, 0.33])
            .is_err());
        assert!(Grid::uniform(10).unwrap().with_faces_at(&[1.0]).is_err());
    }
}
