//! The finite-volume Jacobian `∂r/∂u` by coloured forward-mode automatic differentiation.
//!
//! Cell `i`'s residual depends on the cells `i − 1, i, i + 1` only (faces, boundary
//! reconstructions and the source's gradient all stay in that stencil), so cells whose indices
//! differ by at least 3 never share a residual: seeding every cell of one *colour* (`i mod 3`,
//! with one or two extra colours for the wrap-around of periodic ends; Curtis, Powell & Reid,
//! IMA J. Appl. Math. 13 (1974) 117–119) and one field `b` at once with `ε`, one evaluation of the
//! residual in dual numbers gives, in each row `(i, a)`, exactly `∂r_{i,a}/∂u_{j,b}` for the one
//! cell `j` of that colour in its stencil. `3 M` such evaluations (`3 + n mod 3` colours when
//! periodic) give the block-tridiagonal Jacobian, exact to rounding.
//!
//! The cells' diffusion matrices, the costly part of a constitutive law, are differentiated once
//! per cell and field, before the passes, and replayed in each pass ([`Cached`]).

use super::operator::CellDiffusion;
use super::FiniteVolume;
use crate::frame::Frame;
use crate::law::at;
use crate::scalar::seeded;
use crate::scratch::with_scratch;
use crate::{PdeSystem, Scalar};
use mol_core::{Matrix, StateRefused};
use nalgebra::{SMatrix, SVector};
use num_dual::Dual64;
use std::cell::RefCell;

thread_local! {
    /// Per cell: `D` (`M²` values) followed by `∂D/∂u_b` for each field `b` (`M³`).
    static CACHE: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
}

/// The colouring: 3 colours, plus `n mod 3` for the wrap-around of periodic ends.
#[derive(Debug, Clone, Copy)]
struct Colouring {
    cells: usize,
    periodic: bool,
}

impl Colouring {
    fn count(&self) -> usize {
        if self.periodic {
            3 + self.cells % 3
        } else {
            3
        }
    }

    fn of(&self, i: usize) -> usize {
        let regular = self.cells - self.cells % 3;
        if self.periodic && i >= regular {
            3 + i - regular
        } else {
            i % 3
        }
    }

    /// The cells in the stencil of cell `i`.
    fn stencil(&self, i: usize) -> [Option<usize>; 3] {
        let n = self.cells;
        if self.periodic {
            [Some((i + n - 1) % n), Some(i), Some((i + 1) % n)]
        } else {
            [i.checked_sub(1), Some(i), (i + 1 < n).then_some(i + 1)]
        }
    }
}

/// The cells' `D` replayed from the cache, with their derivative in the seeded cells.
struct Cached<'a, const M: usize> {
    cache: &'a [f64],
    colouring: Colouring,
    colour: usize,
    field: usize,
}

impl<const M: usize> CellDiffusion<Dual64, M> for Cached<'_, M> {
    fn at<S: PdeSystem<M>>(
        &mut self,
        _frame: &Frame<'_, Dual64, S, M>,
        i: usize,
        _x: Dual64,
        _u: &SVector<Dual64, M>,
    ) -> Result<SMatrix<Dual64, M, M>, StateRefused> {
        let stride = M * M * (M + 1);
        let block = &self.cache[i * stride..(i + 1) * stride];
        let seeded = self.colouring.of(i) == self.colour;
        let derivative = &block[M * M * (1 + self.field)..M * M * (2 + self.field)];
        Ok(SMatrix::from_fn(|r, c| {
            let k = c * M + r;
            Dual64::new(block[k], if seeded { derivative[k] } else { 0.0 })
        }))
    }
}

/// `∂r/∂u` into `jac`; see the module documentation.
pub(crate) fn coloured<S: PdeSystem<M>, const M: usize>(
    fv: &FiniteVolume,
    sys: &S,
    t: f64,
    u: &[f64],
    z: &[f64],
    jac: &mut Matrix,
) -> Result<(), StateRefused> {
    jac.set_zero();
    let n = fv.grid.cells();
    let z_dual: Vec<Dual64> = z.iter().map(|&v| Dual64::from(v)).collect();
    let frame = Frame::<Dual64, S, M>::new(sys, t, &z_dual)?;
    let colouring = Colouring {
        cells: n,
        periodic: frame.periodic(),
    };
    let stride = M * M * (M + 1);
    with_scratch(&CACHE, |cache| {
        cache.resize(n * stride, 0.0);
        let centres = fv.grid.centres();
        for i in 0..n {
            let x = frame.domain.x(centres[i]);
            for b in 0..M {
                let ui =
                    SVector::<Dual64, M>::from_fn(|a, _| seeded(u[i * M + a], f64::from(a == b)));
                let d = sys
                    .diffusion(&frame.point(x, ui))
                    .map_err(|e| at(e, i * M))?;
                let block = &mut cache[i * stride..(i + 1) * stride];
                for c in 0..M {
                    for r in 0..M {
                        let k = c * M + r;
                        block[k] = d[(r, c)].re;
                        block[M * M * (1 + b) + k] = d[(r, c)].eps;
                    }
                }
            }
        }
        Dual64::with_work_pool(|pool| {
            let [seeds, out, ..] = &mut pool.vectors;
            seeds.resize(n * M, Dual64::from(0.0));
            out.resize(n * M, Dual64::from(0.0));
            for colour in 0..colouring.count() {
                for b in 0..M {
                    for j in 0..n {
                        let on = colouring.of(j) == colour;
                        for a in 0..M {
                            let d = if on && a == b { 1.0 } else { 0.0 };
                            seeds[j * M + a] = seeded(u[j * M + a], d);
                        }
                    }
                    let mut provider = Cached::<M> {
                        cache,
                        colouring,
                        colour,
                        field: b,
                    };
                    fv.residual_with(&frame, seeds, &mut provider, out)?;
                    for i in 0..n {
                        for j in colouring.stencil(i).into_iter().flatten() {
                            if colouring.of(j) != colour {
                                continue;
                            }
                            for a in 0..M {
                                store(jac, i * M + a, j * M + b, out[i * M + a].eps);
                            }
                        }
                    }
                }
            }
            Ok(())
        })
    })
}

/// Writes entry `(i, j)`, which lies inside the declared structure (directly into the band's
/// storage, `data[j·ld + upper + i − j]`, when banded).
fn store(jac: &mut Matrix, i: usize, j: usize, v: f64) {
    match jac {
        Matrix::Banded(b) if b.in_band(i, j) => {
            let k = j * b.leading_dim() + b.upper() + i - j;
            b.data_mut()[k] = v;
        }
        other => {
            // Inside the declared structure by construction.
            let _ = other.set(i, j, v);
        }
    }
}
