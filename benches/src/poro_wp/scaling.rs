//! The scaling study: how the time of a run grows
//!
//! * with N (`n`): figure-2 case, 10 cycles, BDF at rtol 1e-6 (atol 1e-8), uniform finite
//!   volumes N = 100 … 3200 (a banded Jacobian and a banded LU: O(N) per step, so
//!   `seconds/(steps·N)` should stay flat) and Chebyshev N = 16 … 128 (dense: O(N²) RHS,
//!   O(N³) LU);
//! * with the number of cycles (`cycles`): figure-2 case, Chebyshev N = 32, BDF rtol 1e-6,
//!   5 … 40 cycles (linear: `seconds/cycle` flat once the start-up transient is over);
//! * with the period (`period`): φ0 = 0.75, A = 0.1, T = 0.01π … 10π, Chebyshev N = 48, BDF rtol
//!   1e-6, integrated until periodic with the model's default criterion `min(rtol, 3e-6·T)`
//!   (fast loading needs more cycles: the transient decays like e^{−π²T} per cycle);
//! * with the outputs (`outputs`): figure-2 case, 10 cycles, BDF rtol 1e-8, Chebyshev N = 48
//!   and finite volumes N = 400: piston values only (`Outputs::profiles = false`) against the
//!   full outputs (profiles at 11 phases on 101 points, three probes).
//!
//! Each point is the median of [`RUNS`] in-process runs.

use super::cases::{Case, CASES, CYCLES};
use super::configurations::{Configuration, Discretisation, JacobianKind, ATOL_FACTOR};
use super::runner::{settings, RunError};
use super::timing::median;
use crate::wp_csv::write_csv;
use mol_time::cycles::CycleStop;
use mol_time::Method;
use poroelastic::defaults::{default_periodic_tolerance, DEFAULT_MAX_CYCLES};
use poroelastic::simulation::{run, Outputs, RunSettings};
use std::f64::consts::PI;
use std::time::Instant;

/// Timed runs per point.
pub const RUNS: usize = 5;

/// One point of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalingRow {
    /// `n`, `cycles`, `period` or `outputs`.
    pub study: &'static str,
    /// The varied value (N, cycles, T/π, or 0 = piston only / 1 = full outputs).
    pub value: f64,
    /// Discretisation name.
    pub discretisation: &'static str,
    /// Resolution.
    pub n: usize,
    /// Cycles integrated.
    pub cycles: usize,
    /// Accepted steps.
    pub steps: usize,
    /// Median seconds of a run.
    pub seconds_median: f64,
}

/// CSV header of `scaling.csv`.
pub const SCALING_HEADER: &str = "study,value,discretisation,n,cycles,steps,seconds_median,seconds_per_step,seconds_per_step_per_n,seconds_per_cycle";

/// The CSV file of `rows`.
pub fn to_csv(rows: &[ScalingRow]) -> Result<Vec<u8>, csv::Error> {
    write_csv(
        SCALING_HEADER,
        rows.iter().map(|r| {
            let per_step = r.seconds_median / r.steps as f64;
            [
                r.study.to_string(),
                format!("{:e}", r.value),
                r.discretisation.to_string(),
                r.n.to_string(),
                r.cycles.to_string(),
                r.steps.to_string(),
                format!("{:e}", r.seconds_median),
                format!("{per_step:e}"),
                format!("{:e}", per_step / r.n as f64),
                format!("{:e}", r.seconds_median / r.cycles as f64),
            ]
        }),
    )
}

/// Parses `scaling.csv` text (as written by [`to_csv`]); `None` for malformed text.
pub fn parse_csv(text: &str) -> Option<Vec<ScalingRow>> {
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    if reader.headers().ok()?.iter().ne(SCALING_HEADER.split(',')) {
        return None;
    }
    reader
        .records()
        .map(|record| {
            let c = record.ok()?;
            let study = match c.get(0)? {
                "n" => "n",
                "cycles" => "cycles",
                "period" => "period",
                "outputs" => "outputs",
                _ => return None,
            };
            let discretisation = match c.get(2)? {
                "chebyshev" => "chebyshev",
                "finite-volume" => "finite-volume",
                "finite-volume-clustered" => "finite-volume-clustered",
                _ => return None,
            };
            Some(ScalingRow {
                study,
                value: c.get(1)?.parse().ok()?,
                discretisation,
                n: c.get(3)?.parse().ok()?,
                cycles: c.get(4)?.parse().ok()?,
                steps: c.get(5)?.parse().ok()?,
                seconds_median: c.get(6)?.parse().ok()?,
            })
        })
        .collect()
}

fn base(case: &Case, disc: Discretisation, n: usize, rtol: f64) -> Result<RunSettings, RunError> {
    let config = Configuration {
        discretisation: disc,
        n,
        label: "bdf".to_string(),
        method: Method::Bdf(Default::default()),
        jacobian: JacobianKind::Analytic,
        rtol,
        atol: ATOL_FACTOR * rtol,
    };
    Ok(settings(case, &config)?)
}

fn time(
    study: &'static str,
    value: f64,
    case: &Case,
    s: &RunSettings,
) -> Result<ScalingRow, RunError> {
    let mut times = Vec::with_capacity(RUNS);
    let mut last = None;
    for _ in 0..RUNS {
        let start = Instant::now();
        let r = run(case.constitutive()?, s.parameters.loading(), s)?;
        times.push(start.elapsed().as_secs_f64());
        last = Some(r);
    }
    let (cycles, steps) = last.map_or((0, 0), |r| (r.cycles, r.stats.accepted_steps));
    let (discretisation, n) = match s.grid {
        poroelastic::simulation::Grid::Chebyshev(n) => ("chebyshev", n),
        poroelastic::simulation::Grid::FiniteVolume(n) => ("finite-volume", n),
        poroelastic::simulation::Grid::FiniteVolumeClustered(n, _) => {
            ("finite-volume-clustered", n)
        }
    };
    Ok(ScalingRow {
        study,
        value,
        discretisation,
        n,
        cycles,
        steps,
        seconds_median: median(&mut times),
    })
}

fn describe(row: &ScalingRow) -> String {
    format!(
        "{} {} {} n={} cycles={} steps={} {:.4} s",
        row.study, row.value, row.discretisation, row.n, row.cycles, row.steps, row.seconds_median
    )
}

/// Runs the study (`quick`: fewer points), reporting each row as text.
pub fn measure(quick: bool, mut report: impl FnMut(String)) -> Result<Vec<ScalingRow>, RunError> {
    let fig2 = CASES[0];
    let mut rows = Vec::new();
    let fv: &[usize] = if quick {
        &[100, 400, 1600]
    } else {
        &[100, 200, 400, 800, 1600, 3200]
    };
    let cheb: &[usize] = if quick { &[16, 64] } else { &[16, 32, 64, 128] };
    for (disc, ns) in [
        (Discretisation::FiniteVolume, fv),
        (Discretisation::Chebyshev, cheb),
    ] {
        for &n in ns {
            let s = base(&fig2, disc, n, 1e-6)?;
            let row = time("n", n as f64, &fig2, &s)?;
            report(describe(&row));
            rows.push(row);
        }
    }
    let cycles: &[usize] = if quick { &[5, 20] } else { &[5, 10, 20, 40] };
    for &c in cycles {
        let mut s = base(&fig2, Discretisation::Chebyshev, 32, 1e-6)?;
        s.stop = CycleStop::Fixed(c);
        let row = time("cycles", c as f64, &fig2, &s)?;
        report(describe(&row));
        rows.push(row);
    }
    let periods: &[f64] = if quick {
        &[0.03, 0.3, 10.0]
    } else {
        &[0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0]
    };
    for &p in periods {
        let case = Case {
            name: "period",
            phi0: 0.75,
            amplitude: 0.1,
            period: p * PI,
        };
        let mut s = base(&case, Discretisation::Chebyshev, 48, 1e-6)?;
        s.stop = CycleStop::Periodic {
            tolerance: default_periodic_tolerance(1e-6, p * PI),
            max_cycles: DEFAULT_MAX_CYCLES,
        };
        // A failure (fast loading at the edge of the model's range) is reported, not fatal.
        match time("period", p, &case, &s) {
            Ok(row) => {
                report(describe(&row));
                rows.push(row);
            }
            Err(e) => report(format!("period {p}: failed: {e}")),
        }
    }
    for (disc, n) in [
        (Discretisation::Chebyshev, 48),
        (Discretisation::FiniteVolume, 400),
    ] {
        for full in [false, true] {
            let mut s = base(&fig2, disc, n, 1e-8)?;
            s.stop = CycleStop::Fixed(CYCLES);
            if full {
                s.outputs = Outputs {
                    profiles: true,
                    profile_points: 101,
                    probes: vec![0.25, 0.5, 0.75],
                };
            }
            let row = time("outputs", f64::from(u8::from(full)), &fig2, &s)?;
            report(describe(&row));
            rows.push(row);
        }
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_committed_study_is_rewritten_byte_for_byte() {
        let text = include_str!("../../results/poro-wp/scaling.csv");
        let rows = parse_csv(text).unwrap();
        assert_eq!(rows.len(), text.lines().count() - 1);
        assert_eq!(String::from_utf8(to_csv(&rows).unwrap()).unwrap(), text);
    }
}
