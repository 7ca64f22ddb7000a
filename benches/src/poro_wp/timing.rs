//! Timing of a configuration: the median wall time of `runs` complete in-process runs
//! (`std::time::Instant`, each run built from scratch: model, integrator, 10 cycles,
//! post-processing), after the error run, which doubles as a warm-up. The median of ≥ 5 runs
//! discards the outliers of a shared machine better than the mean.

use super::cases::Case;
use super::configurations::Configuration;
use super::runner::{relative_errors, run_once, Outcome, RunError};
use crate::wp_csv::WpRecord;
use std::time::Instant;

/// The median of `samples` (sorted in place); `NaN` for none.
pub fn median(samples: &mut [f64]) -> f64 {
    if samples.is_empty() {
        return f64::NAN;
    }
    samples.sort_by(f64::total_cmp);
    let k = samples.len();
    if k % 2 == 1 {
        samples[k / 2]
    } else {
        0.5 * (samples[k / 2 - 1] + samples[k / 2])
    }
}

/// Runs `config` once for its error and counters (timed: the first time), then `runs` more
/// times for the median.
pub fn measure(
    case: &Case,
    config: &Configuration,
    reference: &[f64],
    runs: usize,
) -> Result<(WpRecord, f64), RunError> {
    let start = Instant::now();
    let Outcome { piston_phi, stats } = run_once(case, config)?;
    let first = start.elapsed().as_secs_f64();
    let (error_rms, error_max) = relative_errors(&piston_phi, reference)?;
    let mut times = Vec::with_capacity(runs);
    for _ in 0..runs {
        let start = Instant::now();
        run_once(case, config)?;
        times.push(start.elapsed().as_secs_f64());
    }
    let record = WpRecord {
        case: case.name.to_string(),
        method: config.label.clone(),
        discretisation: config.discretisation.name().to_string(),
        n: config.n,
        rtol: config.rtol,
        atol: config.atol,
        error_rms,
        error_max,
        seconds_median: median(&mut times),
        runs,
        steps: stats.accepted_steps,
        rhs_evals: stats.total_rhs_evals(),
        jacobian_evals: stats.jacobian_evals,
        factorizations: stats.lu_factorisations,
    };
    Ok((record, first))
}

#[cfg(test)]
mod tests {
    use super::median;

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 3.0, 2.0]), 2.5);
        assert!(median(&mut []).is_nan());
    }
}
