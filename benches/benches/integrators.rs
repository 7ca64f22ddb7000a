//! criterion benches: every integrator on HIRES, Robertson and van der Pol (ε = 1e-6) at
//! rtol 1e-4, 1e-6, 1e-8 (atol = rtol for HIRES and van der Pol, 1e-6·rtol for Robertson, whose
//! y2 is of order 1e-5 at most).
//!
//! `cargo bench -p mol-benches --bench integrators`

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use mol_benches::{options_for, run_reference};
use mol_problems::{Hires, ReferenceProblem, Robertson, VanDerPol};
use mol_time::{Method, METHOD_NAMES};

fn bench_problem<P: ReferenceProblem>(c: &mut Criterion, name: &str, problem: &P, atol: f64) {
    let mut group = c.benchmark_group(name);
    group.sample_size(10);
    for method_name in METHOD_NAMES {
        let Ok(method) = Method::from_name(method_name) else {
            continue;
        };
        for rtol in [1e-4, 1e-6, 1e-8] {
            let options = options_for(rtol, atol);
            let id = BenchmarkId::new(method_name, format!("rtol={rtol:e}"));
            group.bench_with_input(id, &options, |b, options| {
                b.iter(|| run_reference(problem, &method, options))
            });
        }
    }
    group.finish();
}

fn integrators(c: &mut Criterion) {
    bench_problem(c, "hires", &Hires, 1.0);
    bench_problem(c, "robertson", &Robertson, 1e-6);
    bench_problem(c, "van_der_pol", &VanDerPol::new(1e-6), 1.0);
}

criterion_group!(benches, integrators);
criterion_main!(benches);
