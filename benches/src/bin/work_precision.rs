//! Work-precision listing of the integrators on the Test Set problems: for each problem, method
//! (BDF, Radau IIA and every registered SDIRK tableau, see [`mol_benches::methods`]) and rtol
//! from 1e-4 to 1e-10, the scaled and relative end-point errors, the median wall time of five
//! runs, and the work counters, as Markdown tables on standard output, followed per problem by
//! the wall times relative to the fastest method at each rtol (ratios measured in the same run,
//! which survive the noise of a shared machine better than absolute times), and the time each
//! method needs to reach a given maximum relative error (interpolated linearly in
//! `log(error)`–`log(time)` between the two neighbouring rtols that bracket it): the
//! work-precision comparison proper, since at equal rtol the methods deliver different errors.
//!
//! `cargo run --release -p mol-benches --bin work-precision > listing.md`

use mol_benches::{
    methods, options_for, run_reference, AtolRule, HIRES_ATOL, ROBERTSON_ATOL, ROBERTSON_DAE_ATOL,
    VAN_DER_POL_ATOL,
};
use mol_problems::{Hires, ReferenceProblem, Robertson, RobertsonDae, VanDerPol};
use std::time::Instant;

const RUNS: usize = 5;
const EXPONENTS: std::ops::RangeInclusive<i32> = 4..=10;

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

fn listing<P: ReferenceProblem>(name: &str, problem: &P, rule: AtolRule) {
    println!("\n### {name} ({})\n", rule.describe());
    println!("| method | rtol | scaled error | max rel. error | time [ms] | steps | rejected | f evals | f evals (Jac.) | Jacobians | LUs |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let methods = methods();
    // times[method][rtol index]; `None` for a failed run. points[method]: (error, time).
    let mut times: Vec<Vec<Option<f64>>> = Vec::new();
    let mut points: Vec<Vec<(f64, f64)>> = Vec::new();
    for (label, method) in &methods {
        let mut row = Vec::new();
        let mut curve = Vec::new();
        for k in EXPONENTS {
            let rtol = 10f64.powi(-k);
            let options = options_for(rtol, rule);
            match run_reference(problem, method, &options) {
                Ok(r) => {
                    let seconds = median_seconds(|| {
                        let _ = run_reference(problem, method, &options);
                    });
                    row.push(Some(seconds));
                    curve.push((r.max_relative_error, seconds));
                    let s = r.stats;
                    println!(
                        "| {label} | {rtol:.0e} | {:.2e} | {:.2e} | {:.3} | {} | {} | {} | {} | {} | {} |",
                        r.scaled_error,
                        r.max_relative_error,
                        seconds * 1e3,
                        s.accepted_steps,
                        s.rejected_steps,
                        s.total_rhs_evals(),
                        s.jacobian_rhs_evals,
                        s.jacobian_evals,
                        s.lu_factorisations
                    );
                }
                Err(e) => {
                    row.push(None);
                    println!("| {label} | {rtol:.0e} | failed: {e} | | | | | | | | |");
                }
            }
        }
        times.push(row);
        points.push(curve);
    }
    println!("\nTime relative to the fastest method at each rtol ({name}):\n");
    let header: Vec<String> = EXPONENTS.map(|k| format!("1e-{k}")).collect();
    println!("| method | {} |", header.join(" | "));
    println!("|---|{}", "---|".repeat(header.len()));
    for (j, (label, _)) in methods.iter().enumerate() {
        let cells: Vec<String> = (0..header.len())
            .map(|i| {
                let best = times
                    .iter()
                    .filter_map(|row| row[i])
                    .fold(f64::INFINITY, f64::min);
                match times[j][i] {
                    Some(t) => format!("{:.2}", t / best),
                    None => "failed".to_string(),
                }
            })
            .collect();
        println!("| {label} | {} |", cells.join(" | "));
    }
    println!("\nTime [ms] to reach a max. relative error (log-log interpolation; ratio to the fastest in parentheses; ≤: already reached at rtol 1e-4; –: not reached by rtol 1e-10) ({name}):\n");
    let header: Vec<String> = TARGETS.iter().map(|e| format!("{e:.0e}")).collect();
    println!("| method | {} |", header.join(" | "));
    println!("|---|{}", "---|".repeat(header.len()));
    let at: Vec<Vec<Option<(f64, bool)>>> = points
        .iter()
        .map(|curve| TARGETS.iter().map(|&e| time_at_error(curve, e)).collect())
        .collect();
    for (j, (label, _)) in methods.iter().enumerate() {
        let cells: Vec<String> = (0..TARGETS.len())
            .map(|i| {
                let best = at
                    .iter()
                    .filter_map(|row| row[i].map(|(t, _)| t))
                    .fold(f64::INFINITY, f64::min);
                match at[j][i] {
                    Some((t, bound)) => {
                        let le = if bound { "≤ " } else { "" };
                        format!("{le}{:.3} ({le}{:.2})", t * 1e3, t / best)
                    }
                    None => "–".to_string(),
                }
            })
            .collect();
        println!("| {label} | {} |", cells.join(" | "));
    }
}

/// Target errors of the work-precision comparison.
const TARGETS: [f64; 3] = [1e-5, 1e-7, 1e-9];

/// The time at which `curve` (points `(error, time)` in the order of decreasing rtol) first
/// brackets `target`, interpolated linearly in `(log error, log time)`; if the loosest run is
/// already within `target`, its time, flagged as an upper bound (`true`).
fn time_at_error(curve: &[(f64, f64)], target: f64) -> Option<(f64, bool)> {
    match curve.first() {
        Some(&(e, t)) if e <= target => return Some((t, true)),
        _ => {}
    }
    curve.windows(2).find_map(|pair| {
        let ((e0, t0), (e1, t1)) = (pair[0], pair[1]);
        if !(e0 >= target && target >= e1 && e0 > e1 && e1 > 0.0) {
            return None;
        }
        let s = (target.ln() - e0.ln()) / (e1.ln() - e0.ln());
        Some(((t0.ln() + s * (t1.ln() - t0.ln())).exp(), false))
    })
}

fn main() {
    println!("## Work-precision on the Test Set problems\n");
    println!("Median of {RUNS} runs per configuration; errors at the end time against the Test Set references.");
    println!("`f evals` includes those spent on finite-difference Jacobians (listed apart; 0 with analytic Jacobians).");
    listing("HIRES", &Hires, HIRES_ATOL);
    listing("Robertson (ODE)", &Robertson, ROBERTSON_ATOL);
    listing(
        "Robertson (DAE)",
        &RobertsonDae::default(),
        ROBERTSON_DAE_ATOL,
    );
    listing(
        "van der Pol, ε = 1e-6",
        &VanDerPol::new(1e-6),
        VAN_DER_POL_ATOL,
    );
}
