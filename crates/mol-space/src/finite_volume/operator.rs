//! The finite-volume residual of a [`ConservationLaw`] and its tridiagonal Jacobian; the
//! formulas are in the [module documentation](super).
//!
//! Each face flux is returned with its derivatives with respect to the (at most two) cells it
//! depends on; cell `i`'s residual `r_i = −(G_{i+1/2} − G_{i−1/2})/V_i` then gives
//! `∂r_i/∂ū_j = −(∂G_{i+1/2}/∂ū_j − ∂G_{i−1/2}/∂ū_j)/V_i`.

use super::{reconstruct, FaceMean, FiniteVolume};
use crate::law::{at, checked_domain, total_flux};
use crate::scratch::with_scratch;
use crate::{BoundaryKind, ConservationLaw, Discretisation, Domain, Dual, Side};
use mol_core::{JacobianStructure, Matrix, StateRefused};
use std::cell::RefCell;

/// A face flux and its derivatives `(cell, ∂G/∂ū_cell)`.
#[derive(Debug, Clone, Copy)]
struct FaceFlux {
    value: f64,
    deps: [(usize, f64); 2],
}

/// The cell diffusivities and face fluxes of one evaluation (reused; see [`crate::scratch`]).
#[derive(Debug, Default)]
struct FaceBuffers {
    diff: Vec<Dual>,
    faces: Vec<FaceFlux>,
}

thread_local! {
    static FACES: RefCell<FaceBuffers> = RefCell::new(FaceBuffers::default());
}

impl FiniteVolume {
    /// `(D_f, ∂D_f/∂ū_L, ∂D_f/∂ū_R)` from the cell diffusivities at distances `dl`, `dr`.
    fn face_diffusivity(&self, dl: f64, dr: f64, left: Dual, right: Dual) -> (f64, f64, f64) {
        let del = dl + dr;
        match self.mean {
            FaceMean::Arithmetic => (
                (dr * left.value + dl * right.value) / del,
                dr * left.du / del,
                dl * right.du / del,
            ),
            FaceMean::Harmonic => {
                let den = dl * right.value + dr * left.value;
                if den == 0.0 {
                    return (0.0, 0.0, 0.0);
                }
                let den2 = den * den;
                (
                    del * left.value * right.value / den,
                    del * dl * right.value * right.value * left.du / den2,
                    del * dr * left.value * left.value * right.du / den2,
                )
            }
        }
    }

    /// The flux through the boundary face at `side`.
    fn boundary_face<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        domain: &Domain,
        t: f64,
        u: &[f64],
        side: Side,
    ) -> Result<FaceFlux, StateRefused> {
        let n = self.grid.cells();
        let c = self.grid.centres();
        let (near, far, s1, s2, xi, sign) = match side {
            Side::Left => (0, 1, c[0], c[1], 0.0, 1.0),
            Side::Right => (n - 1, n - 2, 1.0 - c[n - 1], 1.0 - c[n - 2], 1.0, -1.0),
        };
        let g = law.boundary_value(side, t);
        match law.boundary_kind(side) {
            BoundaryKind::Flux => Ok(FaceFlux {
                value: g,
                deps: [(near, 0.0), (far, 0.0)],
            }),
            BoundaryKind::Dirichlet => {
                // Derivative at s = 0 of the quadratic through (0, g), (s1, ū_near), (s2, ū_far).
                let a1 = s2 / (s1 * (s2 - s1));
                let a2 = -s1 / (s2 * (s2 - s1));
                let ab = -(a1 + a2);
                let grad = sign * (ab * g + a1 * u[near] + a2 * u[far]);
                let f = total_flux(law, domain, t, xi, g, grad, near)?;
                Ok(FaceFlux {
                    value: f.value,
                    deps: [(near, f.dgrad * sign * a1), (far, f.dgrad * sign * a2)],
                })
            }
        }
    }

    /// All `cells + 1` face fluxes with their derivatives, into `buffers.faces`.
    fn face_fluxes<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        t: f64,
        u: &[f64],
        buffers: &mut FaceBuffers,
    ) -> Result<(), StateRefused> {
        let domain = checked_domain(law, t)?;
        let h = domain.width();
        let n = self.grid.cells();
        let c = self.grid.centres();
        let f = self.grid.faces();
        let FaceBuffers { diff, faces: out } = buffers;
        diff.clear();
        for i in 0..n {
            diff.push(
                law.diffusivity(domain.x(c[i]), t, u[i])
                    .map_err(|e| at(e, i))?,
            );
        }
        out.clear();
        out.push(self.boundary_face(law, &domain, t, u, Side::Left)?);
        for k in 1..n {
            let (l, r) = (k - 1, k);
            let (dl, dr) = (f[k] - c[l], c[r] - f[k]);
            let del = dl + dr;
            let (df, dfl, dfr) = self.face_diffusivity(dl, dr, diff[l], diff[r]);
            let grad = (u[r] - u[l]) / del;
            let uf = (dr * u[l] + dl * u[r]) / del;
            let a = law
                .advective_flux(domain.x(f[k]), t, uf)
                .map_err(|e| at(e, l))?;
            let v = domain.map_velocity(f[k]);
            let adv = a.du - v;
            out.push(FaceFlux {
                value: -df * grad / h + a.value - v * uf,
                deps: [
                    (l, -dfl * grad / h + df / (h * del) + adv * dr / del),
                    (r, -dfr * grad / h - df / (h * del) + adv * dl / del),
                ],
            });
        }
        out.push(self.boundary_face(law, &domain, t, u, Side::Right)?);
        Ok(())
    }
}

impl Discretisation for FiniteVolume {
    fn name(&self) -> &'static str {
        "finite-volume"
    }

    fn len(&self) -> usize {
        self.grid.cells()
    }

    fn nodes(&self) -> &[f64] {
        self.grid.centres()
    }

    fn weights(&self) -> &[f64] {
        self.grid.volumes()
    }

    fn interpolate(&self, values: &[f64], xi: f64) -> f64 {
        reconstruct::interpolate(&self.grid, values, xi)
    }

    fn boundary_value(&self, values: &[f64], side: Side) -> f64 {
        reconstruct::boundary_value_and_gradient(&self.grid, values, side).0
    }

    fn boundary_gradient(&self, values: &[f64], side: Side) -> f64 {
        reconstruct::boundary_value_and_gradient(&self.grid, values, side).1
    }

    fn jacobian_structure(&self) -> JacobianStructure {
        JacobianStructure::Banded { lower: 1, upper: 1 }
    }

    fn algebraic_rows<L: ConservationLaw + ?Sized>(&self, _law: &L) -> Vec<usize> {
        Vec::new()
    }

    fn residual<L: ConservationLaw + ?Sized>(
        &self,
        law: &L,
        t: f64,
        u: &[f64],
        out: &mut [f64],
    ) -> Result<(), StateRefused> {
        with_scratch(&FACES, |buffers| {
            self.face_fluxes(law, t, u, buffers)?;
            let g = &buffers.faces;
            let v = self.grid.volumes();
            for (i, o) in out.iter_mut().enumerate() {
                *o = -(g[i + 1].value - g[i].value) / v[i];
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
        with_scratch(&FACES, |buffers| {
            self.face_fluxes(law, t, u, buffers)?;
            let v = self.grid.volumes();
            let n = self.grid.cells();
            jac.set_zero();
            for (k, face) in buffers.faces.iter().enumerate() {
                for &(col, d) in &face.deps {
                    // Face k is the right face of cell k − 1 and the left face of cell k. The
                    // entries lie in the tridiagonal band, so `add` cannot fail on the declared
                    // storage.
                    if k >= 1 {
                        let _ = jac.add(k - 1, col, -d / v[k - 1]);
                    }
                    if k < n {
                        let _ = jac.add(k, col, d / v[k]);
                    }
                }
            }
            Ok(())
        })
    }
}
