//! Integrator-free checks of the assembled operators: finite-volume order of accuracy on a
//! steady nonlinear problem (solved by Newton with the analytic Jacobian), exact discrete
//! conservation, analytic Jacobians against finite differences, declared structure and mass,
//! refusals.

use crate::common::{Everything, Poro};
use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::Mat;
use mol_core::{JacobianStructure, MassMatrix, Matrix, OdeSystem, StateRefused};
use mol_space::{
    AnyDiscretisation, BoundaryKind, Chebyshev, ChebyshevBoundary, ConservationLaw, Discretisation,
    Dual, FaceMean, FiniteVolume, MethodOfLines, Side, StateForm,
};

/// (u u_x)_x = 0 (porous-medium diffusivity D = u): u = √(1 + 3x) between u(0) = 1 and
/// u(1) = 2, or with the right end replaced by its exact flux −u u_x = −3/2.
struct SteadyPme {
    right: BoundaryKind,
}

impl ConservationLaw for SteadyPme {
    fn diffusivity(&self, _x: f64, _t: f64, u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::new(u, 1.0))
    }
    fn boundary_kind(&self, side: Side) -> BoundaryKind {
        match side {
            Side::Left => BoundaryKind::Dirichlet,
            Side::Right => self.right,
        }
    }
    fn boundary_value(&self, side: Side, _t: f64) -> f64 {
        match (side, self.right) {
            (Side::Left, _) => 1.0,
            (Side::Right, BoundaryKind::Dirichlet) => 2.0,
            (Side::Right, BoundaryKind::Flux) => -1.5,
        }
    }
}

/// Solves r(u) = 0 by Newton's method with the analytic Jacobian (which also checks that the
/// Jacobian is right: quadratic convergence); returns u.
fn newton<D: Discretisation>(law: &SteadyPme, disc: &D) -> Vec<f64> {
    let n = disc.len();
    let mut u: Vec<f64> = disc.nodes().iter().map(|&x| 1.0 + x).collect();
    let mut r = vec![0.0; n];
    let mut jac = Matrix::zeros(n, &disc.jacobian_structure());
    for _ in 0..30 {
        disc.residual(law, 0.0, &u, &mut r).unwrap();
        disc.residual_jacobian(law, 0.0, &u, &mut jac).unwrap();
        let step = match &jac {
            Matrix::Banded(_) => thomas(&jac, &r),
            _ => {
                let lu = PartialPivLu::new(jac.to_dense().as_ref());
                let s = lu.solve(Mat::from_fn(n, 1, |i, _| -r[i]));
                (0..n).map(|i| s[(i, 0)]).collect()
            }
        };
        let mut size = 0.0f64;
        for i in 0..n {
            u[i] += step[i];
            size = size.max(step[i].abs());
        }
        // Quadratic convergence: a step of 1e-13 leaves an error far below it.
        if size < 1e-13 {
            return u;
        }
    }
    panic!("Newton did not converge");
}

/// Solves the tridiagonal system `J s = −r` (Thomas algorithm; the finite-volume Jacobians here
/// are diagonally dominant M-matrices, so no pivoting is needed).
fn thomas(jac: &Matrix, r: &[f64]) -> Vec<f64> {
    let n = r.len();
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    for i in 0..n {
        let a = if i > 0 { jac.get(i, i - 1) } else { 0.0 };
        let b = jac.get(i, i) - if i > 0 { a * c[i - 1] } else { 0.0 };
        c[i] = if i + 1 < n {
            jac.get(i, i + 1) / b
        } else {
            0.0
        };
        d[i] = (-r[i] - if i > 0 { a * d[i - 1] } else { 0.0 }) / b;
    }
    for i in (0..n - 1).rev() {
        d[i] -= c[i] * d[i + 1];
    }
    d
}

/// Max error against the exact cell averages of √(1 + 3x), ∫ = (2/9)(1 + 3x)^{3/2}.
fn fv_error(fv: &FiniteVolume, u: &[f64]) -> f64 {
    let f = fv.grid().faces();
    let prim = |x: f64| 2.0 / 9.0 * (1.0 + 3.0 * x).powf(1.5);
    (0..u.len())
        .map(|i| (u[i] - (prim(f[i + 1]) - prim(f[i])) / (f[i + 1] - f[i])).abs())
        .fold(0.0, f64::max)
}

#[test]
fn finite_volume_is_second_order_on_uniform_and_clustered_grids() {
    // Measured order log2(e_n / e_2n) over n = 80 … 1280 must lie in [1.9, 2.1] (the brief);
    // both face means, Dirichlet–Dirichlet and Dirichlet–flux ends. (Coarser grids are
    // pre-asymptotic for the harmonic mean on the clustered grid: 1.77 from 20 to 40 cells,
    // 1.90 from 40 to 80, then 1.95, 1.98, …; every other case is within [1.96, 2.06] from 20.)
    for right in [BoundaryKind::Dirichlet, BoundaryKind::Flux] {
        for mean in [FaceMean::Arithmetic, FaceMean::Harmonic] {
            for clustered in [false, true] {
                let law = SteadyPme { right };
                let make = |n: usize| {
                    let fv = if clustered {
                        FiniteVolume::clustered(n, Side::Left, 2.0).unwrap()
                    } else {
                        FiniteVolume::uniform(n).unwrap()
                    };
                    fv.with_face_mean(mean)
                };
                let errors: Vec<f64> = [80, 160, 320, 640, 1280]
                    .iter()
                    .map(|&n| {
                        let fv = make(n);
                        let u = newton(&law, &fv);
                        fv_error(&fv, &u)
                    })
                    .collect();
                let orders: Vec<f64> = errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
                println!(
                    "{right:?} {mean:?} clustered={clustered}: {errors:?} orders {orders:.3?}"
                );
                for p in &orders {
                    assert!(
                        (1.9..=2.1).contains(p),
                        "{right:?} {mean:?} {clustered}: {orders:?}"
                    );
                }
            }
        }
    }
}

#[test]
fn chebyshev_solves_the_steady_problem_spectrally() {
    // √(1 + 3x) is analytic on [0, 1] (branch point at x = −1/3): geometric convergence. At
    // N = 32 the error is ≈ 1e-12 (measured); bound 1e-10 for both boundary treatments.
    for mode in [ChebyshevBoundary::Substituted, ChebyshevBoundary::Algebraic] {
        for right in [BoundaryKind::Dirichlet, BoundaryKind::Flux] {
            let c = Chebyshev::new(32).unwrap().with_boundary(mode);
            let u = newton(&SteadyPme { right }, &c);
            let e = c
                .points()
                .iter()
                .zip(&u)
                .map(|(&x, v)| (v - (1.0 + 3.0 * x).sqrt()).abs())
                .fold(0.0, f64::max);
            println!("{mode:?} {right:?}: {e:.2e}");
            assert!(e < 1e-10, "{mode:?} {right:?}: {e}");
        }
    }
}

/// A state in (0, 1) that is smooth but not special.
fn sample_state(nodes: &[f64]) -> Vec<f64> {
    nodes
        .iter()
        .map(|&x| 0.5 + 0.3 * (3.0 * x).sin() * (1.0 - 0.5 * x))
        .collect()
}

#[test]
fn residuals_conserve_exactly() {
    // Σ_k w_k r_k = G(0) − G(1) for flux conditions: for finite volumes by telescoping, for
    // Chebyshev (substituted) because Clenshaw–Curtis integrates D G̃ exactly. Round-off:
    // the sum of n terms of size |r| ~ 10, relative 1e-13.
    let law = Everything {
        left: BoundaryKind::Flux,
        right: BoundaryKind::Flux,
    };
    let t = 0.7;
    let expected = law.boundary_value(Side::Left, t) - law.boundary_value(Side::Right, t);
    let discs: Vec<AnyDiscretisation> = vec![
        FiniteVolume::uniform(200).unwrap().into(),
        FiniteVolume::clustered(200, Side::Right, 3.0)
            .unwrap()
            .with_face_mean(FaceMean::Harmonic)
            .into(),
        Chebyshev::new(64).unwrap().into(),
    ];
    for d in &discs {
        let u = sample_state(d.nodes());
        let mut r = vec![0.0; d.len()];
        d.residual(&law, t, &u, &mut r).unwrap();
        let total: f64 = d.weights().iter().zip(&r).map(|(w, v)| w * v).sum();
        let scale = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        println!("{}: Σ w r = {total:.16}, expected {expected}", d.name());
        assert!((total - expected).abs() <= 1e-13 * scale, "{}", d.name());
    }
}

/// Central finite-difference Jacobian of `sys` at `(t, y)`.
fn fd_jacobian<S: OdeSystem>(sys: &S, t: f64, y: &[f64]) -> Mat<f64> {
    let n = sys.dim();
    let mut jac = Mat::zeros(n, n);
    let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
    for j in 0..n {
        let d = 1e-6 * (1.0 + y[j].abs());
        let mut yp = y.to_vec();
        yp[j] += d;
        sys.rhs(t, &yp, &mut fp).unwrap();
        yp[j] -= 2.0 * d;
        sys.rhs(t, &yp, &mut fm).unwrap();
        for i in 0..n {
            jac[(i, j)] = (fp[i] - fm[i]) / (2.0 * d);
        }
    }
    jac
}

#[test]
fn analytic_jacobians_match_finite_differences() {
    // Every discretisation, boundary treatment, boundary kind, face mean and state form on a
    // law with every term (nonlinear D and A, x and t dependence, both ends moving). Central
    // differences with δ = 1e-6 have truncation error ~δ²|f'''| and rounding ~ε|f|/δ, both
    // ≲ 1e-8 of the largest entry here; tolerance 1e-6 of the largest entry.
    let kinds = [BoundaryKind::Flux, BoundaryKind::Dirichlet];
    let discs: Vec<AnyDiscretisation> = vec![
        FiniteVolume::uniform(12).unwrap().into(),
        FiniteVolume::clustered(12, Side::Left, 2.0)
            .unwrap()
            .with_face_mean(FaceMean::Harmonic)
            .into(),
        Chebyshev::new(10).unwrap().into(),
        Chebyshev::new(10)
            .unwrap()
            .with_boundary(ChebyshevBoundary::Algebraic)
            .into(),
    ];
    for disc in &discs {
        for left in kinds {
            for right in kinds {
                for form in [StateForm::Primitive, StateForm::Conserved] {
                    let law = Everything { left, right };
                    let sys = MethodOfLines::new(law, disc.clone()).with_state_form(form);
                    let t = 0.4;
                    let y = sys.state(t, &sample_state(disc.nodes()));
                    let n = sys.dim();
                    let mut jac = Matrix::zeros(n, &sys.jacobian_structure());
                    sys.jacobian(t, &y, &mut jac).unwrap().unwrap();
                    let exact = jac.to_dense();
                    let fd = fd_jacobian(&sys, t, &y);
                    let mut scale = 0.0f64;
                    let mut err = 0.0f64;
                    for i in 0..n {
                        for j in 0..n {
                            scale = scale.max(fd[(i, j)].abs());
                            err = err.max((fd[(i, j)] - exact[(i, j)]).abs());
                        }
                    }
                    assert!(
                        err <= 1e-6 * scale,
                        "{} {left:?} {right:?} {form:?}: {err:e} of {scale:e}",
                        disc.name()
                    );
                }
            }
        }
    }
}

#[test]
fn structure_and_mass_are_declared_automatically() {
    let flux = Everything {
        left: BoundaryKind::Flux,
        right: BoundaryKind::Flux,
    };
    let fv = MethodOfLines::new(flux, FiniteVolume::uniform(30).unwrap());
    assert_eq!(
        fv.jacobian_structure(),
        JacobianStructure::Banded { lower: 1, upper: 1 }
    );
    assert!(fv.mass().is_identity());
    let cheb = MethodOfLines::new(
        Everything {
            left: BoundaryKind::Flux,
            right: BoundaryKind::Dirichlet,
        },
        Chebyshev::new(20).unwrap(),
    );
    assert_eq!(cheb.jacobian_structure(), JacobianStructure::Dense);
    // Substituted flux on the left is an ODE row; the Dirichlet right end is algebraic.
    assert_eq!(cheb.mass().algebraic_rows(), vec![20]);
    let alg = MethodOfLines::new(
        Everything {
            left: BoundaryKind::Flux,
            right: BoundaryKind::Flux,
        },
        Chebyshev::new(20)
            .unwrap()
            .with_boundary(ChebyshevBoundary::Algebraic),
    );
    assert!(matches!(alg.mass(), MassMatrix::Diagonal(_)));
    assert_eq!(alg.mass().algebraic_rows(), vec![0, 20]);
}

#[test]
fn consistent_state_satisfies_algebraic_flux_rows() {
    // Newton on the two boundary values: afterwards the algebraic rows vanish to ~1e-14.
    let law = Everything {
        left: BoundaryKind::Flux,
        right: BoundaryKind::Flux,
    };
    let sys = MethodOfLines::new(
        law,
        Chebyshev::new(24)
            .unwrap()
            .with_boundary(ChebyshevBoundary::Algebraic),
    );
    let y = sys.initial_state(0.2, |x| 0.5 + 0.1 * x).unwrap();
    let mut f = vec![0.0; 25];
    sys.rhs(0.2, &y, &mut f).unwrap();
    assert!(
        f[0].abs() < 1e-13 && f[24].abs() < 1e-13,
        "{} {}",
        f[0],
        f[24]
    );
}

#[test]
fn refusals_name_the_offending_component() {
    let law = Poro {
        phi0: 0.75,
        amplitude: 0.2,
        period: 1.0,
        permeable: true,
    };
    let sys = MethodOfLines::new(law, FiniteVolume::uniform(10).unwrap());
    let mut y = vec![0.7; 10];
    y[6] = 1.2;
    let mut f = vec![0.0; 10];
    let err = sys.rhs(0.1, &y, &mut f).unwrap_err();
    assert_eq!(err.index, 6);
    assert_eq!(err.value, 1.2);
    let cheb = MethodOfLines::new(
        Poro {
            phi0: 0.75,
            amplitude: 0.2,
            period: 1.0,
            permeable: true,
        },
        Chebyshev::new(10).unwrap(),
    );
    let mut y = vec![0.7; 11];
    y[3] = -0.1;
    let mut f = vec![0.0; 11];
    assert_eq!(cheb.rhs(0.1, &y, &mut f).unwrap_err().index, 3);
}
