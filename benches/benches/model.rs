//! criterion benches of the poroelastic model, per layer above the integrators:
//!
//! * `model_rhs/<discretisation>/N` and `model_jacobian/<discretisation>/N`: one evaluation of
//!   the right-hand side and of the analytic Jacobian of the assembled model (Eulerian, figure-2
//!   case, Hencky × Kozeny–Carman, state after a quarter cycle from rest) on Chebyshev degree N
//!   ∈ {16, 32, 64, 128} and on uniform finite volumes with N ∈ {100, 400, 1600} cells (the
//!   spatial operators alone are benched in `crates/mol-space/benches/operators.rs`);
//! * `model_run/<configuration>`: a complete run (10 cycles from rest, piston outputs only) of
//!   the figure-2 case for a few configurations of the work-precision study.
//!
//! `cargo bench -p mol-benches --bench model`

use criterion::{black_box, criterion_main, BenchmarkId, Criterion};
use mol_benches::poro_wp::cases::CASES;
use mol_benches::poro_wp::configurations::{
    Configuration, Discretisation, JacobianKind, ATOL_FACTOR,
};
use mol_benches::poro_wp::runner::run_once;
use mol_core::{Matrix, OdeSystem};
use mol_time::{Method, OutputSpec};
use poroelastic::simulation::model::Model;
use poroelastic::simulation::Formulation;

const GRIDS: [(Discretisation, &[usize]); 2] = [
    (Discretisation::Chebyshev, &[16, 32, 64, 128]),
    (Discretisation::FiniteVolume, &[100, 400, 1600]),
];

fn operators(c: &mut Criterion) {
    let case = CASES[0];
    let params = case.parameters().expect("figure-2 parameters");
    let mut rhs = c.benchmark_group("model_rhs");
    let mut states = Vec::new();
    for (disc, ns) in GRIDS {
        for &n in ns {
            let model = Model::new(
                case.constitutive().expect("laws"),
                params.loading(),
                Formulation::Eulerian,
                &disc.grid(n),
            )
            .expect("model");
            // A loaded state: integrate a quarter cycle from rest.
            let sys = model.system();
            let t = 0.25 * params.period();
            let options = model.options(&mol_time::Options::with_tolerances(1e-6, 1e-8));
            let mut stepper = Method::Bdf(Default::default())
                .build(sys, 0.0, model.initial_state(), &options)
                .expect("stepper");
            let sol =
                mol_time::solve(&mut stepper, sys, t, &OutputSpec::at(vec![t])).expect("solve");
            let z = sol.y[0].clone();
            let mut f = vec![0.0; sys.dim()];
            rhs.bench_with_input(BenchmarkId::new(disc.name(), n), &n, |b, _| {
                b.iter(|| sys.rhs(t, black_box(&z), &mut f).expect("rhs"))
            });
            states.push((disc, n, model, z, t));
        }
    }
    rhs.finish();
    let mut jac = c.benchmark_group("model_jacobian");
    for (disc, n, model, z, t) in &states {
        let sys = model.system();
        let mut m = Matrix::zeros(sys.dim(), &sys.jacobian_structure());
        jac.bench_with_input(BenchmarkId::new(disc.name(), n), n, |b, _| {
            b.iter(|| {
                sys.jacobian(*t, black_box(z), &mut m)
                    .expect("analytic Jacobian")
                    .expect("state accepted")
            })
        });
    }
    jac.finish();
}

fn runs(c: &mut Criterion) {
    let case = CASES[0];
    let mut group = c.benchmark_group("model_run");
    // Whole runs take 0.05–1 s; ten samples suffice (the harness gives medians anyway).
    group.sample_size(10);
    let configs = [
        (Discretisation::Chebyshev, 16, "bdf", 1e-6),
        (Discretisation::Chebyshev, 32, "radau5", 1e-8),
        (Discretisation::FiniteVolume, 400, "bdf", 1e-6),
        (Discretisation::FiniteVolumeClustered, 100, "sdirk", 1e-6),
    ];
    for (disc, n, name, rtol) in configs {
        let config = Configuration {
            discretisation: disc,
            n,
            label: name.to_string(),
            method: Method::from_name(name).expect("method"),
            jacobian: JacobianKind::Analytic,
            rtol,
            atol: ATOL_FACTOR * rtol,
        };
        let id = BenchmarkId::new(
            format!("{}-{n}-{name}", disc.name()),
            format!("rtol={rtol:e}"),
        );
        group.bench_function(id, |b| b.iter(|| run_once(&case, &config).expect("run")));
    }
    group.finish();
}

/// Runs every bench of this file with criterion's command-line configuration.
pub fn benches() {
    let mut criterion = Criterion::default().configure_from_args();
    operators(&mut criterion);
    runs(&mut criterion);
}
criterion_main!(benches);
