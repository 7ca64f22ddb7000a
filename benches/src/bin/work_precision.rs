//! Work-precision listing of the integrators on the Test Set problems: for each problem, method
//! and rtol from 1e-4 to 1e-10, the scaled and relative end-point errors, the median wall time of
//! five runs, and the work counters, as a Markdown table on standard output.
//!
//! `cargo run --release -p mol-benches --bin work-precision > listing.md`

use mol_benches::{options_for, run_reference, RunResult};
use mol_problems::{Hires, ReferenceProblem, Robertson, VanDerPol};
use mol_time::{Method, METHOD_NAMES};
use std::time::Instant;

const RUNS: usize = 5;

fn median_seconds<F: FnMut()>(mut f: F) -> f64 {
    let mut times: Vec<f64> = (0..RUNS)
        .map(|_| {
            let start = Instant::now();
            f();
            start.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    times[RUNS / 2]
}

fn listing<P: ReferenceProblem>(name: &str, problem: &P, atol_factor: f64) {
    println!("\n### {name} (atol = {atol_factor:e}·rtol)\n");
    println!("| method | rtol | scaled error | max rel. error | time [ms] | steps | rejected | f evals | Jacobians | LUs |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for method_name in METHOD_NAMES {
        let Ok(method) = Method::from_name(method_name) else {
            continue;
        };
        for k in 4..=10 {
            let rtol = 10f64.powi(-k);
            let options = options_for(rtol, atol_factor);
            let result: Result<RunResult, _> = run_reference(problem, &method, &options);
            match result {
                Ok(r) => {
                    let seconds = median_seconds(|| {
                        let _ = run_reference(problem, &method, &options);
                    });
                    let s = r.stats;
                    println!(
                        "| {method_name} | {rtol:.0e} | {:.2e} | {:.2e} | {:.3} | {} | {} | {} | {} | {} |",
                        r.scaled_error,
                        r.max_relative_error,
                        seconds * 1e3,
                        s.accepted_steps,
                        s.rejected_steps,
                        s.total_rhs_evals(),
                        s.jacobian_evals,
                        s.lu_factorisations
                    );
                }
                Err(e) => println!("| {method_name} | {rtol:.0e} | failed: {e} | | | | | | | |"),
            }
        }
    }
}

fn main() {
    println!("## Work-precision on the Test Set problems\n");
    println!("Median of {RUNS} runs per configuration; errors at the end time against the Test Set references.");
    listing("HIRES", &Hires, 1.0);
    listing("Robertson", &Robertson, 1e-6);
    listing("van der Pol, ε = 1e-6", &VanDerPol::new(1e-6), 1.0);
}
