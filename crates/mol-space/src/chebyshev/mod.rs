//! Chebyshev collocation on the Gauss–Lobatto points of `ξ ∈ [0, 1]`.
//!
//! The points are `ξ_k = (1 − cos(kπ/N))/2 = sin²(kπ/(2N))`, `k = 0..N`, increasing from 0 to 1
//! (so index 0 is the left end). With `ξ = (1 − x)/2` the matrices on `[0, 1]` are those of
//! [`diffmat`] on `[−1, 1]` scaled: `D_ξ = −2 D_x`, `D_ξξ = 4 D_xx`; the Clenshaw–Curtis
//! weights are halved. The pieces:
//!
//! * [`diffmat`]: first and second differentiation matrices (Weideman & Reddy 2000);
//! * [`quadrature`]: Clenshaw–Curtis weights;
//! * [`barycentric`]: interpolation to arbitrary points (Berrut & Trefethen 2004);
//! * the [`Discretisation`](crate::Discretisation) implementation (`operator`), with the two
//!   treatments of flux boundary conditions of [`ChebyshevBoundary`], and its dense Jacobian
//!   (`jacobian`).

pub mod barycentric;
pub mod diffmat;
mod jacobian;
mod operator;
pub mod quadrature;

use crate::SpaceError;
use faer::{Mat, MatRef};
use std::f64::consts::PI;

/// How a flux, Robin or symmetry condition enters the collocation equations (Dirichlet and
/// periodic conditions are always algebraic rows, `0 = u_b − g(t)`, `0 = u_0 − u_N`,
/// `0 = G_0 − G_N`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ChebyshevBoundary {
    /// The prescribed flux replaces the computed one at the boundary node *before*
    /// differentiating: `dw_k/dt = −(D_ξ G̃)_k` at every node, `G̃` equal to `G` inside and to
    /// the prescribed flux at the ends. Every row is an ODE (identity mass), and since
    /// Clenshaw–Curtis integrates the degree-`N − 1` polynomial `D_ξ G̃` exactly,
    /// `Σ w_k dw_k/dt = G̃(0) − G̃(1)`: the scheme is exactly conservative. The default; see
    /// `docs/discretisations.md` for the comparison.
    #[default]
    Substituted,
    /// Collocation of the PDE at interior nodes only, with algebraic boundary rows
    /// `0 = G(ξ_b, t, u_b, (D_ξ u)_b) − g(t)` (Robin: `α u_b + β F_b − g`) and a singular
    /// diagonal mass matrix (an index-1
    /// DAE; the initial state must satisfy the rows, see
    /// [`MethodOfLines::consistent_state`](crate::MethodOfLines::consistent_state)).
    Algebraic,
}

/// Chebyshev collocation of degree `N` (`N + 1` unknowns, the values at the points).
#[derive(Debug, Clone)]
pub struct Chebyshev {
    degree: usize,
    nodes: Vec<f64>,
    d1: Mat<f64>,
    d2: Mat<f64>,
    weights: Vec<f64>,
    bary: Vec<f64>,
    boundary: ChebyshevBoundary,
}

impl Chebyshev {
    /// Collocation of degree `degree ≥ 2` with [`ChebyshevBoundary::Substituted`] conditions.
    pub fn new(degree: usize) -> Result<Self, SpaceError> {
        if degree < 2 {
            return Err(SpaceError::TooFew {
                what: "Chebyshev degree",
                found: degree,
                minimum: 2,
            });
        }
        let n = degree;
        let nodes = (0..=n)
            .map(|k| {
                // sin² form, computed from the nearer end so that both ends are accurate.
                if 2 * k <= n {
                    (PI * k as f64 / (2.0 * n as f64)).sin().powi(2)
                } else {
                    1.0 - (PI * (n - k) as f64 / (2.0 * n as f64)).sin().powi(2)
                }
            })
            .collect();
        let (dx1, dx2) = diffmat::differentiation_matrices(n);
        let d1 = Mat::from_fn(n + 1, n + 1, |i, j| -2.0 * dx1[(i, j)]);
        let d2 = Mat::from_fn(n + 1, n + 1, |i, j| 4.0 * dx2[(i, j)]);
        let weights = quadrature::clenshaw_curtis(n)
            .into_iter()
            .map(|w| 0.5 * w)
            .collect();
        Ok(Self {
            degree,
            nodes,
            d1,
            d2,
            weights,
            bary: barycentric::weights(n),
            boundary: ChebyshevBoundary::default(),
        })
    }

    /// The same collocation with another treatment of flux boundary conditions.
    pub fn with_boundary(mut self, boundary: ChebyshevBoundary) -> Self {
        self.boundary = boundary;
        self
    }

    /// Treatment of flux boundary conditions.
    pub fn boundary(&self) -> ChebyshevBoundary {
        self.boundary
    }

    /// Polynomial degree `N`.
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The points `ξ_k`, increasing.
    pub fn points(&self) -> &[f64] {
        &self.nodes
    }

    /// First differentiation matrix on `[0, 1]`.
    pub fn d1(&self) -> MatRef<'_, f64> {
        self.d1.as_ref()
    }

    /// Second differentiation matrix on `[0, 1]`.
    pub fn d2(&self) -> MatRef<'_, f64> {
        self.d2.as_ref()
    }

    /// Clenshaw–Curtis weights on `[0, 1]`.
    pub fn quadrature_weights(&self) -> &[f64] {
        &self.weights
    }

    /// `out = D_ξ values`.
    pub fn differentiate(&self, values: &[f64], out: &mut [f64]) {
        mat_vec(&self.d1, values, out);
    }

    /// `out = D_ξξ values`.
    pub fn differentiate2(&self, values: &[f64], out: &mut [f64]) {
        mat_vec(&self.d2, values, out);
    }

    /// The interpolant of `values` at `xi` (barycentric formula).
    pub fn interpolate_at(&self, values: &[f64], xi: f64) -> f64 {
        barycentric::interpolate(&self.nodes, &self.bary, values, xi)
    }
}

/// `out = A x` for a dense square matrix, column by column (contiguous, vectorisable).
pub(crate) fn mat_vec(a: &Mat<f64>, x: &[f64], out: &mut [f64]) {
    out.iter_mut().for_each(|o| *o = 0.0);
    for (j, &xj) in x.iter().enumerate() {
        for (o, &aij) in out.iter_mut().zip(a.col_as_slice(j)) {
            *o += aij * xj;
        }
    }
}
