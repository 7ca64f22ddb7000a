//! RHS and Jacobian evaluation of the poroelastic-type law (nonlinear diffusion on a moving
//! domain with a permeable piston) for N = 64, 300, 1000 on both discretisations.
//!
//! `cargo bench -p mol-space --bench operators`

use criterion::{black_box, criterion_main, BenchmarkId, Criterion};
use mol_core::{Matrix, OdeSystem, StateRefused};
use mol_space::{
    AnyDiscretisation, BoundaryKind, Chebyshev, ConservationLaw, Domain, Dual, FiniteVolume,
    MethodOfLines, Side, StateForm,
};

/// D(φ) = (1 − φ)/(1 − φ0), piston a(t) = A sin²(πt/T), G(0) = −ȧ, G(1) = 0.
struct Poro;

impl ConservationLaw for Poro {
    fn diffusivity(&self, _x: f64, _t: f64, u: f64) -> Result<Dual, StateRefused> {
        Ok(Dual::new((1.0 - u) / 0.25, -4.0))
    }
    fn boundary_kind(&self, _side: Side) -> BoundaryKind {
        BoundaryKind::Flux
    }
    fn boundary_value(&self, side: Side, t: f64) -> f64 {
        match side {
            Side::Left => -self.domain(t).left_velocity,
            Side::Right => 0.0,
        }
    }
    fn domain(&self, t: f64) -> Domain {
        let w = std::f64::consts::PI;
        Domain::piston(0.2 * (w * t).sin().powi(2), 0.2 * w * (2.0 * w * t).sin())
    }
}

fn systems(n: usize) -> Vec<(&'static str, MethodOfLines<Poro, AnyDiscretisation>)> {
    let fv: AnyDiscretisation = FiniteVolume::uniform(n + 1).expect("grid").into();
    let cheb: AnyDiscretisation = Chebyshev::new(n).expect("degree").into();
    vec![
        (
            "finite-volume",
            MethodOfLines::new(Poro, fv).with_state_form(StateForm::Conserved),
        ),
        (
            "chebyshev",
            MethodOfLines::new(Poro, cheb).with_state_form(StateForm::Conserved),
        ),
    ]
}

fn bench(c: &mut Criterion) {
    let mut rhs = c.benchmark_group("rhs");
    for n in [64usize, 300, 1000] {
        for (name, sys) in systems(n) {
            let y = sys.initial_state(0.3, |x| 0.7 + 0.05 * x).expect("state");
            let mut f = vec![0.0; sys.dim()];
            rhs.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| {
                b.iter(|| sys.rhs(0.3, black_box(&y), &mut f).expect("rhs"))
            });
        }
    }
    rhs.finish();
    let mut jac = c.benchmark_group("jacobian");
    jac.sample_size(10);
    for n in [64usize, 300, 1000] {
        for (name, sys) in systems(n) {
            let y = sys.initial_state(0.3, |x| 0.7 + 0.05 * x).expect("state");
            let mut m = Matrix::zeros(sys.dim(), &sys.jacobian_structure());
            jac.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| {
                b.iter(|| {
                    sys.jacobian(0.3, black_box(&y), &mut m)
                        .expect("analytic")
                        .expect("jacobian")
                })
            });
        }
    }
    jac.finish();
}

/// Runs every bench of this file with criterion's command-line configuration.
pub fn benches() {
    let mut criterion = Criterion::default().configure_from_args();
    bench(&mut criterion);
}
criterion_main!(benches);
