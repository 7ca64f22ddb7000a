//! Automatic differentiation: the Jacobian from dual numbers equals the hand-written one of a
//! poroelastic-type law to rounding, every system's Jacobian equals finite differences to
//! their truncation error (`check_jacobian`), a wrong hand derivative is caught, and the
//! Jacobian structure with global unknowns or periodic ends is the bordered band the
//! linear-algebra layer factorises.

use mol_core::{Matrix, OdeSystem, StateRefused};
use mol_linalg::IterationMatrix;
use mol_space::problems::{
    Brusselator, CrossDiffusion, PeriodicAdvection, RadialHeat, RobinHeat, Stefan,
};
use mol_space::{
    check_jacobian, AnyDiscretisation, BoundaryKind, Chebyshev, ChebyshevBoundary, Condition,
    ConservationLaw, Discretisation, Domain, Dual, FaceMean, FieldValues, FiniteVolume, Geometry,
    JacobianCheck, MethodOfLines, PdeSystem, Point, SMatrix, Scalar, Side, StateForm,
};

const PHI0: f64 = 0.75;

fn piston(t: f64) -> Domain {
    let w = std::f64::consts::PI;
    Domain::piston(0.2 * (w * t).sin().powi(2), 0.2 * w * (2.0 * w * t).sin())
}

fn refuse(phi: f64) -> Result<(), StateRefused> {
    if phi > 0.0 && phi < 1.0 {
        Ok(())
    } else {
        Err(StateRefused {
            index: 0,
            value: phi,
            reason: "porosity must lie in (0, 1)",
        })
    }
}

/// A poroelastic-type diffusivity `D(φ) = k(φ) s(φ)`, `k = (φ/φ0)³ e^{2(φ − φ0)}`,
/// `s = (1 − φ0)/(1 − φ) + ln((1 − φ0)/(1 − φ))`, with its hand-written derivative
/// `D' = k (3/φ + 2) s + k ((1 − φ0)/(1 − φ)² + 1/(1 − φ))`.
fn diffusivity(phi: f64) -> Dual {
    let k = (phi / PHI0).powi(3) * (2.0 * (phi - PHI0)).exp();
    let r = (1.0 - PHI0) / (1.0 - phi);
    let s = r + r.ln();
    let ds = r / (1.0 - phi) + 1.0 / (1.0 - phi);
    Dual::new(k * s, k * (3.0 / phi + 2.0) * s + k * ds)
}

/// The law with the hand derivative (the scalar `ConservationLaw` path). `wrong` scales the
/// derivative, to show that the check catches it.
struct Hand {
    wrong: f64,
}

impl ConservationLaw for Hand {
    fn diffusivity(&self, _x: f64, _t: f64, u: f64) -> Result<Dual, StateRefused> {
        refuse(u)?;
        let d = diffusivity(u);
        Ok(Dual::new(d.value, d.du * self.wrong))
    }
    fn boundary_kind(&self, _side: Side) -> BoundaryKind {
        BoundaryKind::Flux
    }
    fn boundary_value(&self, side: Side, t: f64) -> f64 {
        match side {
            Side::Left => -piston(t).left_velocity,
            Side::Right => 0.0,
        }
    }
    fn domain(&self, t: f64) -> Domain {
        piston(t)
    }
}

/// The same law written once, for values only: its derivative comes from dual numbers.
struct Automatic;

impl PdeSystem<1> for Automatic {
    fn diffusion<T: Scalar>(&self, p: &Point<'_, T, 1>) -> Result<SMatrix<T, 1, 1>, StateRefused> {
        let phi = p.u[0];
        refuse(phi.re())?;
        let k = (phi * (1.0 / PHI0)).powi(3) * ((phi - PHI0) * 2.0).exp();
        let r = (-phi + 1.0).recip() * (1.0 - PHI0);
        Ok(SMatrix::from_element(k * (r + r.ln())))
    }
    fn condition(&self, _side: Side, _field: usize) -> Condition {
        Condition::Flux
    }
    fn boundary_data<T: Scalar>(&self, side: Side, _field: usize, t: f64, _z: &[T]) -> T {
        T::from(match side {
            Side::Left => -piston(t).left_velocity,
            Side::Right => 0.0,
        })
    }
    fn interval<T: Scalar>(&self, t: f64, _z: &[T]) -> Domain<T> {
        piston(t).lift()
    }
}

fn discretisations() -> Vec<AnyDiscretisation> {
    vec![
        FiniteVolume::uniform(40).unwrap().into(),
        FiniteVolume::clustered(40, Side::Left, 2.0)
            .unwrap()
            .with_face_mean(FaceMean::Harmonic)
            .into(),
        Chebyshev::new(24).unwrap().into(),
        Chebyshev::new(24)
            .unwrap()
            .with_boundary(ChebyshevBoundary::Algebraic)
            .into(),
    ]
}

fn dense_jacobian<S: OdeSystem>(sys: &S, t: f64, y: &[f64]) -> faer::Mat<f64> {
    let mut jac = Matrix::zeros(sys.dim(), &sys.jacobian_structure());
    sys.jacobian(t, y, &mut jac).unwrap().unwrap();
    jac.to_dense()
}

#[test]
fn automatic_derivatives_equal_the_hand_written_ones() {
    // Same law, same state: the dual-number Jacobian differs from the hand-derivative one only
    // by the rounding of the two derivative formulas (a few ulps of each entry); bound 1e-13 of
    // the largest entry.
    for disc in discretisations() {
        for form in [StateForm::Primitive, StateForm::Conserved] {
            let hand = MethodOfLines::new(Hand { wrong: 1.0 }, disc.clone()).with_state_form(form);
            let auto = MethodOfLines::new(Automatic, disc.clone()).with_state_form(form);
            let t = 0.3;
            let u: Vec<f64> = disc
                .nodes()
                .iter()
                .map(|&x| 0.7 + 0.1 * (3.0 * x).sin())
                .collect();
            let y = hand.state(t, &u);
            let (a, b) = (dense_jacobian(&hand, t, &y), dense_jacobian(&auto, t, &y));
            let n = hand.dim();
            let (mut diff, mut scale) = (0.0f64, 0.0f64);
            for i in 0..n {
                for j in 0..n {
                    diff = diff.max((a[(i, j)] - b[(i, j)]).abs());
                    scale = scale.max(a[(i, j)].abs());
                }
            }
            println!(
                "{} {form:?}: AD vs hand {:.1e} of {scale:.1e}",
                disc.name(),
                diff
            );
            assert!(diff <= 1e-13 * scale, "{} {form:?}: {diff:e}", disc.name());
        }
    }
}

/// The worst Jacobian entry of `sys` against finite differences at its initial state nudged
/// off any special values.
fn check<S: PdeSystem<M>, const M: usize, V: FieldValues<M>>(
    sys: S,
    disc: AnyDiscretisation,
    t: f64,
    u0: impl Fn(f64) -> V,
    z0: &[f64],
) -> JacobianCheck {
    let mol = MethodOfLines::new(sys, disc);
    let mut y = mol.initial_state_with(t, u0, z0).unwrap();
    let nf = y.len() - z0.len();
    for (i, v) in y.iter_mut().enumerate().take(nf) {
        *v += 1e-3 * (7.0 * i as f64).sin();
    }
    check_jacobian(&mol, t, &y).unwrap().unwrap()
}

#[test]
fn every_system_matches_finite_differences() {
    // Central differences with δ = ε^{1/3} have an error of ~1e-10 of the row scale; a wrong
    // entry shows at 1e-3 or more. Bound 1e-6. Every discretisation, every problem: two fields,
    // Robin ends (the finite-volume boundary Newton), periodic ends, cylinders and spheres, an
    // algebraic field, global unknowns with a moving end.
    let mut worst = 0.0f64;
    for disc in discretisations() {
        let name = disc.name();
        let mut record = |what: &str, c: JacobianCheck| {
            println!("{name} {what}: {c}");
            assert!(c.relative_error <= 1e-6, "{name} {what}: {c}");
            worst = worst.max(c.relative_error);
        };
        record(
            "brusselator",
            check(
                Brusselator::default(),
                disc.clone(),
                0.5,
                Brusselator::initial,
                &[],
            ),
        );
        let robin = RobinHeat { h: 2.0 };
        record(
            "robin",
            check(robin, disc.clone(), 0.1, |x| robin.exact(x, 0.1), &[]),
        );
        let periodic = PeriodicAdvection {
            speed: 1.0,
            nu: 0.01,
        };
        record(
            "periodic",
            check(periodic, disc.clone(), 0.2, |x| periodic.exact(x, 0.2), &[]),
        );
        for geometry in [Geometry::Cylindrical, Geometry::Spherical] {
            let radial = RadialHeat { geometry };
            record(
                "radial",
                check(radial, disc.clone(), 0.05, |x| radial.exact(x, 0.05), &[]),
            );
        }
        record(
            "cross-diffusion",
            check(
                CrossDiffusion,
                disc.clone(),
                0.2,
                |x| CrossDiffusion::exact(x, 0.2),
                &[],
            ),
        );
        let stefan = Stefan { beta: 1.0 };
        let z0 = [stefan.front(0.3), stefan.front_velocity(0.3)];
        record(
            "stefan",
            check(stefan, disc.clone(), 0.3, |x| stefan.exact(x, 0.3), &z0),
        );
    }
    println!("worst relative error over all systems: {worst:.1e}");
}

#[test]
fn a_wrong_hand_derivative_is_caught() {
    // D' 10 % too large: the check reports an error of the order of 10 % of the D'-terms.
    for disc in discretisations() {
        let sys = MethodOfLines::new(Hand { wrong: 1.1 }, disc.clone()).with_jacobian_check(true);
        let y = sys
            .initial_state(0.3, |x| 0.7 + 0.1 * (3.0 * x).sin())
            .unwrap();
        assert!(sys.jacobian_check().is_none());
        let mut jac = Matrix::zeros(sys.dim(), &sys.jacobian_structure());
        sys.jacobian(0.3, &y, &mut jac).unwrap().unwrap();
        let report = *sys.jacobian_check().unwrap();
        println!("{} with a wrong derivative: {report}", disc.name());
        assert!(report.relative_error >= 1e-3, "{}: {report}", disc.name());
        let right = MethodOfLines::new(Hand { wrong: 1.0 }, disc.clone());
        let fine = check_jacobian(&right, 0.3, &y).unwrap().unwrap();
        assert!(fine.relative_error <= 1e-6, "{fine}");
    }
}

#[test]
fn global_unknowns_and_periodic_ends_give_a_bordered_band() {
    // Finite volumes: block-tridiagonal plus dense rows and columns for the front and its
    // velocity, or for the periodic corner blocks; the iteration matrix recognises the border.
    let stefan = MethodOfLines::new(Stefan { beta: 1.0 }, FiniteVolume::uniform(100).unwrap());
    let periodic = MethodOfLines::new(
        PeriodicAdvection {
            speed: 1.0,
            nu: 0.01,
        },
        FiniteVolume::uniform(100).unwrap(),
    );
    for (name, structure, n) in [
        ("stefan", stefan.jacobian_structure(), stefan.dim()),
        ("periodic", periodic.jacobian_structure(), periodic.dim()),
    ] {
        let lu = IterationMatrix::<f64>::new(n, &structure);
        assert_eq!(lu.storage_name(), "bordered-band", "{name}");
    }
    // Without globals and ends on both sides, two fields: a band of 2M − 1 = 3.
    let b = MethodOfLines::new(Brusselator::default(), FiniteVolume::uniform(100).unwrap());
    assert_eq!(
        b.jacobian_structure(),
        mol_core::JacobianStructure::Banded { lower: 3, upper: 3 }
    );
}
