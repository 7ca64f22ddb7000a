//! The collocation residual of a [`ConservationLaw`] and its dense Jacobian.
//!
//! With `u_ξ = D u` (`D` the first differentiation matrix on `[0, 1]`) and `G_k` the mapped flux
//! at point `k`, the balance rows are `r = −D G̃` where `G̃ = G` except at flux boundaries
//! treated as [`ChebyshevBoundary::Substituted`], where `G̃_b` is the prescribed flux. Hence
//!
//! ```text
//!     ∂r_i/∂u_k = −D_ik G_u,k − Σ_j D_ij G_{u_ξ},j D_jk,
//! ```
//!
//! with the partials of substituted boundary fluxes set to zero: `−D diag(G_u) − D diag(G_{u_ξ}) D`,
//! one dense matrix product (faer's `matmul`, `2N³` flops). Algebraic rows replace the balance
//! rows at the ends: `r_b = G_b − g` (flux, [`ChebyshevBoundary::Algebraic`]) with
//! `∂r_b/∂u_k = G_u,b δ_bk + G_{u_ξ},b D_bk`, or `r_b = u_b − g` (Dirichlet).

use super::{mat_vec, Chebyshev, ChebyshevBoundary};
use crate::law::{checked_domain, total_flux, TotalFlux};
use crate::scratch::{sized, with_scratch};
use crate::{BoundaryKind, ConservationLaw, Discretisation, Side};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use mol_core::{JacobianStructure, Matrix, StateRefused};
use std::cell::RefCell;

/// The intermediate arrays of one evaluation (reused; see [`crate::scratch`]).
#[derive(Debug)]
struct Buffers {
    /// `u_ξ = D u`.
    grad: Vec<f64>,
    /// `G` and its partials at every point.
    fluxes: Vec<TotalFlux>,
    /// `G̃` (residual) or `G̃_u` (Jacobian).
    values: Vec<f64>,
    /// `G̃_{u_ξ}` (Jacobian).
    dgrad: Vec<f64>,
    /// `diag(G̃_{u_ξ}) D` (Jacobian).
    scaled: Mat<f64>,
}

impl Default for Buffers {
    fn default() -> Self {
        Self {
            grad: Vec::new(),
            fluxes: Vec::new(),
            values: Vec::new(),
            dgrad: Vec::new(),
            scaled: Mat::new(),
        }
    }
}

thread_local! {
    static BUFFERS: RefCell<Buffers> = RefCell::new(Buffers::default());
}

impl Chebyshev {
    fn boundary_index(&self, side: Side) -> usize {
        match side {
            Side::Left => 0,
            Side::Right => self.degree,
        }
    }

    /// Whether the balance row at the end `side` is replaced by an algebraic row.
    fn is_algebraic(&self, kind: BoundaryKind) -> bool {
        kind == BoundaryKind::Dirichlet || self.boundary == ChebyshevBoundary::Algebraic
    }

    /// The mapped flux and its partials at every point, into `buffers.fluxes`.
    fn fluxes<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        t: f64,
        u: &[f64],
        buffers: &mut Buffers,
    ) -> Result<(), StateRefused> {
        let domain = checked_domain(law, t)?;
        let grad = sized(&mut buffers.grad, u.len());
        mat_vec(&self.d1, u, grad);
        buffers.fluxes.clear();
        for k in 0..u.len() {
            let flux = total_flux(law, &domain, t, self.nodes[k], u[k], grad[k], k)?;
            buffers.fluxes.push(flux);
        }
        Ok(())
    }
}

impl Chebyshev {
    /// The dense Jacobian `∂r/∂u`; see the module documentation.
    fn dense_jacobian<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        t: f64,
        u: &[f64],
        dense: &mut Mat<f64>,
        buffers: &mut Buffers,
    ) -> Result<(), StateRefused> {
        let n = self.len();
        self.fluxes(law, t, u, buffers)?;
        let Buffers {
            fluxes,
            values: du,
            dgrad,
            scaled,
            ..
        } = buffers;
        du.clear();
        du.extend(fluxes.iter().map(|f| f.du));
        dgrad.clear();
        dgrad.extend(fluxes.iter().map(|f| f.dgrad));
        for side in [Side::Left, Side::Right] {
            if law.boundary_kind(side) == BoundaryKind::Flux
                && self.boundary == ChebyshevBoundary::Substituted
            {
                let b = self.boundary_index(side);
                du[b] = 0.0;
                dgrad[b] = 0.0;
            }
        }
        if scaled.nrows() != n || scaled.ncols() != n {
            *scaled = Mat::zeros(n, n);
        }
        for k in 0..n {
            for (j, (o, &d)) in scaled
                .col_as_slice_mut(k)
                .iter_mut()
                .zip(self.d1.col_as_slice(k))
                .enumerate()
            {
                *o = dgrad[j] * d;
            }
        }
        matmul(
            dense.as_mut(),
            Accum::Replace,
            self.d1.as_ref(),
            scaled.as_ref(),
            -1.0,
            Par::Seq,
        );
        for k in 0..n {
            let c = du[k];
            if c != 0.0 {
                for (o, &d) in dense
                    .col_as_slice_mut(k)
                    .iter_mut()
                    .zip(self.d1.col_as_slice(k))
                {
                    *o -= d * c;
                }
            }
        }
        for side in [Side::Left, Side::Right] {
            let kind = law.boundary_kind(side);
            if self.is_algebraic(kind) {
                let b = self.boundary_index(side);
                for k in 0..n {
                    dense[(b, k)] = match kind {
                        BoundaryKind::Dirichlet => 0.0,
                        BoundaryKind::Flux => fluxes[b].dgrad * self.d1[(b, k)],
                    };
                }
                dense[(b, b)] += match kind {
                    BoundaryKind::Dirichlet => 1.0,
                    BoundaryKind::Flux => fluxes[b].du,
                };
            }
        }
        Ok(())
    }
}

impl Discretisation for Chebyshev {
    fn name(&self) -> &'static str {
        "chebyshev"
    }

    fn len(&self) -> usize {
        self.degree + 1
    }

    fn nodes(&self) -> &[f64] {
        &self.nodes
    }

    fn weights(&self) -> &[f64] {
        &self.weights
    }

    fn interpolate(&self, values: &[f64], xi: f64) -> f64 {
        self.interpolate_at(values, xi)
    }

    fn boundary_value(&self, values: &[f64], side: Side) -> f64 {
        values[self.boundary_index(side)]
    }

    fn boundary_gradient(&self, values: &[f64], side: Side) -> f64 {
        let b = self.boundary_index(side);
        (0..values.len()).map(|k| self.d1[(b, k)] * values[k]).sum()
    }

    fn jacobian_structure(&self) -> JacobianStructure {
        JacobianStructure::Dense
    }

    fn algebraic_rows<L: ConservationLaw + ?Sized>(&self, law: &L) -> Vec<usize> {
        [Side::Left, Side::Right]
            .into_iter()
            .filter(|&s| self.is_algebraic(law.boundary_kind(s)))
            .map(|s| self.boundary_index(s))
            .collect()
    }

    fn residual<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        t: f64,
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), StateRefused> {
        with_scratch(&BUFFERS, |buffers| {
            self.fluxes(law, t, u, buffers)?;
            let Buffers {
                fluxes, values: g, ..
            } = buffers;
            g.clear();
            g.extend(fluxes.iter().map(|f| f.value));
            for side in [Side::Left, Side::Right] {
                if law.boundary_kind(side) == BoundaryKind::Flux
                    && self.boundary == ChebyshevBoundary::Substituted
                {
                    g[self.boundary_index(side)] = law.boundary_value(side, t);
                }
            }
            mat_vec(&self.d1, g, out);
            out.iter_mut().for_each(|o| *o = -*o);
            for side in [Side::Left, Side::Right] {
                let kind = law.boundary_kind(side);
                if self.is_algebraic(kind) {
                    let b = self.boundary_index(side);
                    let target = law.boundary_value(side, t);
                    out[b] = match kind {
                        BoundaryKind::Dirichlet => u[b] - target,
                        BoundaryKind::Flux => fluxes[b].value - target,
                    };
                }
            }
            Ok(())
        })
    }

    fn residual_jacobian<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        t: f64,
        u: &[f64],
        jac: &mut Matrix,
    ) -> Result<(), StateRefused> {
        let n = self.len();
        match jac {
            Matrix::Dense(m) if m.nrows() == n && m.ncols() == n => {
                with_scratch(&BUFFERS, |buffers| {
                    self.dense_jacobian(law, t, u, m, buffers)
                })
            }
            other => {
                let mut m = Mat::zeros(n, n);
                with_scratch(&BUFFERS, |buffers| {
                    self.dense_jacobian(law, t, u, &mut m, buffers)
                })?;
                let structure = other.structure();
                for j in 0..n {
                    for i in 0..n {
                        if structure.contains(i, j) {
                            // Inside the structure, so `set` cannot fail.
                            let _ = other.set(i, j, m[(i, j)]);
                        }
                    }
                }
                Ok(())
            }
        }
    }
}
