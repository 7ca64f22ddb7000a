//! Figure 15 of the paper (`convergence-nx`, label `fig:nx`, appendix D): spatial convergence.
//!
//! The RMS relative difference of φ(a, t) over the 101 samples of the last cycle,
//! `sqrt(mean(((φ_N − φ_ref)/φ_ref)²))`, between Chebyshev degree N and the reference degree
//! (the paper's N = 1000), at the paper's rtol = 1e-8 (atol 1e-10), for (left) A = 0.02 and
//! T = 0.001π … 10π, (right) T = 0.1π and A = 0.01 … 0.2, φ0 = 0.75.
//!
//! Every run of a case integrates the same fixed number of cycles from rest, so the distance to
//! the periodic state left after those cycles is the same physics in every run and cancels in
//! the difference: what remains is the spatial error plus the time-integration error (the step
//! sequences differ between grids, so the latter does not cancel; it is ~rtol). The cycle
//! count is ⌈2/T⌉ + 1 (the transient e^{−π² t} is then below 3e-9), capped by the quality's
//! budget (2 cycles at Full): the dense Chebyshev Jacobian at N = 1000 costs O(N³) per
//! factorisation (the run times are in docs/figures.md), and fast loading needs ~2/T cycles
//! (hundreds at T = 0.001π), so for T ≤ π the comparison is made after 2 cycles, i.e. on the
//! approach to the periodic state rather than in it. That is not the periodic regime; it
//! measures the same spatial discretisation error
//! because the error is set by the piston layer (width ~√(T/π)), which takes its periodic form
//! within a few cycles, while what changes afterwards (the mean compression entering the far
//! field) is smooth and resolved at every N shown. Runs that fail on a coarse grid (the piston
//! layer under-resolved) are left out of the curve and counted in the measurements.

use super::numerics_support::{parameters, pi_label, pi_multiple, run_paper, shade};
use crate::model::{Axis, Colour, Figure, LineStyle, Measurement, Panel, Quality, Series};
use crate::FigureError;
use mol_core::metrics::rms_relative;
use mol_time::cycles::CycleStop;
use poroelastic::simulation::{Grid, RunSettings};
use rayon::prelude::*;
use std::f64::consts::PI;

const NAME: &str = "convergence-nx";
/// Relaxed porosity.
pub const PHI0: f64 = 0.75;
/// Amplitude of the left panel.
pub const LEFT_AMPLITUDE: f64 = 0.02;
/// Periods T/π of the left panel.
pub const LEFT_PERIODS_OVER_PI: [f64; 5] = [0.001, 0.01, 0.1, 1.0, 10.0];
/// Period T/π of the right panel.
pub const RIGHT_PERIOD_OVER_PI: f64 = 0.1;
/// Amplitudes of the right panel.
pub const RIGHT_AMPLITUDES: [f64; 5] = [0.01, 0.02, 0.05, 0.1, 0.2];
/// Time tolerance of every run (the paper's).
pub const RTOL: f64 = 1e-8;

/// Resolution and budget of a quality.
#[derive(Debug, Clone)]
pub struct Plan {
    /// Reference degree.
    pub reference: usize,
    /// Degrees compared with it.
    pub degrees: Vec<usize>,
    /// Largest number of cycles per run.
    pub max_cycles: usize,
}

impl Plan {
    /// The plan of a quality.
    pub fn of(quality: Quality) -> Self {
        match quality {
            Quality::Full => Self {
                reference: 1000,
                degrees: vec![16, 24, 32, 48, 64, 96, 128, 200, 300],
                max_cycles: 2,
            },
            Quality::Quick => Self {
                reference: 300,
                degrees: vec![16, 24, 32, 48, 64],
                max_cycles: 2,
            },
        }
    }
}

/// One convergence curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Amplitude.
    pub amplitude: f64,
    /// Period.
    pub period: f64,
    /// Cycles integrated by every run.
    pub cycles: usize,
    /// (N, RMS relative difference of φ(a, t) to the reference).
    pub points: Vec<(f64, f64)>,
    /// Degrees whose run failed.
    pub failed: Vec<usize>,
    /// Wall time of the reference run (s).
    pub reference_seconds: f64,
}

/// Cycles of a case: ⌈2/T⌉ + 1, at most `max_cycles` (module docs).
pub fn cycles(period: f64, max_cycles: usize) -> usize {
    ((2.0 / period).ceil() as usize + 1).clamp(2, max_cycles)
}

/// Piston porosity over the last cycle of `cycles` cycles at degree `n`.
fn piston_series(
    amplitude: f64,
    period: f64,
    n: usize,
    cycles: usize,
) -> Result<(Vec<f64>, f64), FigureError> {
    let params = parameters(NAME, PHI0, amplitude, period)?;
    let mut settings = RunSettings::recommended(params);
    settings.grid = Grid::Chebyshev(n);
    settings.options.rtol = RTOL;
    settings.stop = CycleStop::Fixed(cycles);
    settings.outputs.profiles = false;
    let result = run_paper(NAME, &settings)?;
    Ok((
        result.samples.iter().map(|s| s.piston.phi).collect(),
        result.wall_seconds,
    ))
}

/// The convergence curve of one case.
pub fn curve(amplitude: f64, period: f64, plan: &Plan) -> Result<Curve, FigureError> {
    let cycles = cycles(period, plan.max_cycles);
    let (reference, reference_seconds) = piston_series(amplitude, period, plan.reference, cycles)?;
    let runs: Vec<(usize, Option<Vec<f64>>)> = plan
        .degrees
        .par_iter()
        .map(|&n| {
            (
                n,
                piston_series(amplitude, period, n, cycles)
                    .ok()
                    .map(|r| r.0),
            )
        })
        .collect();
    let mut points = Vec::new();
    let mut failed = Vec::new();
    for (n, run) in runs {
        match run {
            Some(phi) => {
                let difference =
                    rms_relative(&phi, &reference).map_err(|source| FigureError::Measure {
                        figure: NAME,
                        what: "RMS relative difference to the reference degree",
                        source,
                    })?;
                points.push((n as f64, difference));
            }
            None => failed.push(n),
        }
    }
    Ok(Curve {
        amplitude,
        period,
        cycles,
        points,
        failed,
        reference_seconds,
    })
}

/// Computes `convergence-nx`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let plan = Plan::of(quality);
    let (left_periods, right_amplitudes): (Vec<f64>, Vec<f64>) = match quality {
        Quality::Full => (LEFT_PERIODS_OVER_PI.to_vec(), RIGHT_AMPLITUDES.to_vec()),
        Quality::Quick => (vec![0.1, 1.0], vec![0.02, 0.2]),
    };
    let mut cases: Vec<(f64, f64)> = left_periods
        .iter()
        .map(|&t| (LEFT_AMPLITUDE, t * PI))
        .collect();
    for &a in &right_amplitudes {
        if !(a == LEFT_AMPLITUDE && left_periods.contains(&RIGHT_PERIOD_OVER_PI)) {
            cases.push((a, RIGHT_PERIOD_OVER_PI * PI));
        }
    }
    let curves: Vec<Curve> = cases
        .par_iter()
        .map(|&(a, t)| curve(a, t, &plan))
        .collect::<Result<_, _>>()?;
    let find = |a: f64, t: f64| {
        curves
            .iter()
            .find(|c| c.amplitude == a && (c.period - t).abs() < 1e-12)
    };

    let mut measurements = Vec::new();
    let mut record = |c: &Curve| {
        let case = format!("A={}_T={}", c.amplitude, pi_multiple(c.period));
        for &(n, d) in &c.points {
            if n == 48.0 || n == 64.0 || n == 300.0 {
                measurements.push(Measurement {
                    name: format!("rms_N={n}_{case}"),
                    value: d,
                    description: format!(
                        "RMS relative difference of φ(a, t), N = {n} vs N = {}, after {} cycles",
                        plan.reference, c.cycles
                    ),
                });
            }
        }
        measurements.push(Measurement {
            name: format!("failed_runs_{case}"),
            value: c.failed.len() as f64,
            description: format!("degrees whose run failed: {:?}", c.failed),
        });
        measurements.push(Measurement {
            name: format!("reference_seconds_{case}"),
            value: c.reference_seconds,
            description: format!("wall time of the N = {} run", plan.reference),
        });
    };
    let mut left = Vec::new();
    for (i, &t) in left_periods.iter().enumerate() {
        if let Some(c) = find(LEFT_AMPLITUDE, t * PI) {
            record(c);
            left.push(
                Series::line(c.points.clone(), shade(i, left_periods.len()))
                    .with_markers()
                    .labelled(format!("T = {} ({} cycles)", pi_label(c.period), c.cycles)),
            );
        }
    }
    let mut right = Vec::new();
    for (i, &a) in right_amplitudes.iter().enumerate() {
        if let Some(c) = find(a, RIGHT_PERIOD_OVER_PI * PI) {
            if a != LEFT_AMPLITUDE || !left_periods.contains(&RIGHT_PERIOD_OVER_PI) {
                record(c);
            }
            right.push(
                Series::line(c.points.clone(), shade(i, right_amplitudes.len()))
                    .with_markers()
                    .labelled(format!("A = {a}")),
            );
        }
    }
    let n_max = plan.degrees.iter().copied().max().unwrap_or(1) as f64;
    let tolerance = || {
        Series::line(
            vec![(plan.degrees[0] as f64, RTOL), (n_max, RTOL)],
            Colour::Black,
        )
        .styled(LineStyle::Dotted)
        .labelled("rtol")
    };
    left.push(tolerance());
    right.push(tolerance());
    let axis_n = || Axis::log("N (Chebyshev degree)");
    let axis_d = || {
        Axis::log(format!(
            "RMS rel. diff. of φ(a, t) to N = {}",
            plan.reference
        ))
    };
    Ok(Figure {
        name: NAME,
        title: format!(
            "Figure 15: spatial convergence against N = {} (φ_0 = 0.75)",
            plan.reference
        ),
        columns: 2,
        panels: vec![
            Panel {
                title: "(a) A = 0.02".to_string(),
                x: axis_n(),
                y: axis_d(),
                series: left,
            },
            Panel {
                title: "(b) T = 0.1π".to_string(),
                x: axis_n(),
                y: axis_d(),
                series: right,
            },
        ],
        table: None,
        measurements,
    })
}
