//! criterion benches of the Brusselator (Hairer & Wanner II, §IV.1, eq. (1.6)) on finite volumes
//! (N = 500) and Chebyshev collocation (N = 48): the right-hand side, the analytic Jacobian,
//! and the whole run to t = 10 with every integrator at rtol = atol = 1e-6 and 1e-8.
//!
//! `cargo bench -p mol-benches --bench brusselator`

use criterion::{criterion_main, BenchmarkId, Criterion};
use mol_benches::brusselator::{run, system, Setting};
use mol_benches::methods;
use mol_core::{Matrix, OdeSystem};
use std::hint::black_box;

fn operators(c: &mut Criterion) {
    let mut rhs = c.benchmark_group("brusselator_rhs");
    for setting in Setting::ALL {
        let (sys, y0) = system(setting);
        let mut f = vec![0.0; sys.dim()];
        rhs.bench_function(setting.label(), |b| {
            b.iter(|| sys.rhs(0.3, black_box(&y0), &mut f))
        });
    }
    for setting in Setting::ALL {
        let (sys, y0) = system(setting);
        let options = mol_time::Options::with_tolerances(1e-8, 1e-8);
        let method = mol_time::Method::from_name("radau5").unwrap();
        let mut stepper = method.build(&sys, 0.0, &y0, &options).unwrap();
        let sol = mol_time::solve(
            &mut stepper,
            &sys,
            5.0,
            &mol_time::OutputSpec::at(vec![5.0]),
        )
        .unwrap();
        let y5 = sol.y[0].clone();
        let mut f = vec![0.0; sys.dim()];
        rhs.bench_function(format!("{}-t5", setting.label()), |b| {
            b.iter(|| sys.rhs(5.0, black_box(&y5), &mut f))
        });
    }
    rhs.finish();
    let mut jac = c.benchmark_group("brusselator_jacobian");
    for setting in Setting::ALL {
        let (sys, y0) = system(setting);
        let mut m = Matrix::zeros(sys.dim(), &sys.jacobian_structure());
        jac.bench_function(setting.label(), |b| {
            b.iter(|| sys.jacobian(0.3, black_box(&y0), &mut m))
        });
    }
    jac.finish();
}

fn runs(c: &mut Criterion) {
    let mut group = c.benchmark_group("brusselator_run");
    group.sample_size(10);
    for setting in Setting::ALL {
        for (label, method) in methods() {
            for tol in [1e-6, 1e-8] {
                let id = BenchmarkId::new(
                    format!("{}/{label}", setting.label()),
                    format!("tol={tol:e}"),
                );
                group.bench_with_input(id, &tol, |b, &tol| b.iter(|| run(setting, &method, tol)));
            }
        }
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
