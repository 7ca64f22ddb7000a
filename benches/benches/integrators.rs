//! criterion benches: every integrator (BDF, Radau IIA, each registered SDIRK tableau; see
//! [`mol_benches::methods`]) on HIRES, Robertson and van der Pol (ε = 1e-6) at rtol 1e-4, 1e-6,
//! 1e-8, with the absolute tolerances of the integrator tests (`mol_benches::HIRES_ATOL` etc.:
//! 1e-4·rtol, 1e-6·rtol, rtol).
//!
//! `cargo bench -p mol-benches --bench integrators`

use criterion::{criterion_main, BenchmarkId, Criterion};
use mol_benches::{
    methods, options_for, run_reference, AtolRule, HIRES_ATOL, ROBERTSON_ATOL, VAN_DER_POL_ATOL,
};
use mol_problems::{Hires, ReferenceProblem, Robertson, VanDerPol};

fn bench_problem<P: ReferenceProblem>(c: &mut Criterion, name: &str, problem: &P, rule: AtolRule) {
    let mut group = c.benchmark_group(name);
    // Ten samples: one run takes 1–100 ms, and the listing gives the medians anyway.
    group.sample_size(10);
    for (label, method) in methods() {
        for rtol in [1e-4, 1e-6, 1e-8] {
            let options = options_for(rtol, rule);
            let id = BenchmarkId::new(&label, format!("rtol={rtol:e}"));
            group.bench_with_input(id, &options, |b, options| {
                b.iter(|| run_reference(problem, &method, options))
            });
        }
    }
    group.finish();
}

fn integrators(c: &mut Criterion) {
    bench_problem(c, "hires", &Hires, HIRES_ATOL);
    bench_problem(c, "robertson", &Robertson, ROBERTSON_ATOL);
    bench_problem(c, "van_der_pol", &VanDerPol::new(1e-6), VAN_DER_POL_ATOL);
}

/// Runs every bench of this file with criterion's command-line configuration.
pub fn benches() {
    let mut criterion = Criterion::default().configure_from_args();
    integrators(&mut criterion);
}
criterion_main!(benches);
