//! The A × T comparison of figures 3 and 4: RMS relative differences of φ(a, t) over one
//! periodic cycle to the linear-poroelastic and quasi-static solutions, their panels and the
//! fitted log–log slopes.

use super::{loglog_slope, measurement, no_solution, series_only, shade, solve_periodic, trend};
use super::{Case, Outcome, Start, PHI0};
use crate::model::{Axis, Figure, Measurement, Panel, Quality, Series};
use crate::FigureError;
use mol_core::metrics::rms_relative;
use poroelastic::analytic::{LinearPoroelastic, QuasiStatic};
use poroelastic::PoroError;
use rayon::prelude::*;

/// One solved case of the comparison with the analytical solutions (figures 3 and 4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RmsPoint {
    /// The case.
    pub case: Case,
    /// RMS relative difference of φ(a, t) to the linear-poroelastic solution ("lpe").
    pub lpe: f64,
    /// RMS relative difference of φ(a, t) to the quasi-static solution ("qs").
    pub qs: f64,
    /// Cycles integrated from rest to the periodic regime (`None`: found by continuation in
    /// the amplitude, the start from rest closing the pores).
    pub cycles: Option<usize>,
}

/// The A × T grid of figures 3 and 4 (φ0 = 0.75).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct RmsStudy {
    /// Amplitudes, increasing.
    pub amplitudes: Vec<f64>,
    /// Periods T/π, increasing.
    pub periods_pi: Vec<f64>,
    /// The solved cases.
    pub points: Vec<RmsPoint>,
    /// One measurement per case without a solution.
    pub missing: Vec<Measurement>,
}

impl RmsStudy {
    /// The solved cases of amplitude `a`, in increasing T.
    pub fn at_amplitude(&self, a: f64) -> Vec<RmsPoint> {
        self.points
            .iter()
            .filter(|p| p.case.amplitude == a)
            .copied()
            .collect()
    }

    /// The measurement `max_cycles`: the most cycles any case needed to become periodic.
    pub fn max_cycles(&self) -> Option<Measurement> {
        let (most, cycles) = self
            .points
            .iter()
            .filter_map(|p| Some((p, p.cycles?)))
            .max_by_key(|&(_, c)| c)?;
        Some(measurement(
            "max_cycles",
            cycles as f64,
            format!(
                "cycles from rest to the periodic regime of the slowest case, {}",
                most.case.label()
            ),
        ))
    }

    /// The measurement `cycles_slope_fast_A=…`: the log–log slope against T of the cycles
    /// from rest to the periodic regime at amplitude `a` over T/π ≤ `fast_max`. The transient
    /// decays like e^{−π² t} (appendix C), so reaching a tolerance δ takes about
    /// ln(1/δ)/(π²T) cycles: the paper's "about T⁻¹ cycles" is slope −1.
    pub fn cycles_slope(&self, a: f64, fast_max: f64) -> Option<Measurement> {
        let points: Vec<(f64, f64)> = self
            .at_amplitude(a)
            .iter()
            .filter(|p| p.case.period_pi <= fast_max)
            .filter_map(|p| Some((p.case.period(), p.cycles? as f64)))
            .collect();
        let slope = loglog_slope(&points)?;
        Some(measurement(
            format!("cycles_slope_fast_A={a}"),
            slope,
            format!(
                "log–log slope against T of the cycles from rest to the periodic regime at \
                 A = {a} over T ≤ {fast_max}π ({} periods); e^(−π² t) decay: about −1",
                points.len()
            ),
        ))
    }

    /// The solved cases of period T/π = `period_pi`, in increasing A.
    pub fn at_period(&self, period_pi: f64) -> Vec<RmsPoint> {
        self.points
            .iter()
            .filter(|p| p.case.period_pi == period_pi)
            .copied()
            .collect()
    }
}

/// The paper's A range 0.02–0.2 and T range 0.001π–10π (captions of figures 3 and 4), at
/// 7 × 13 points (Full) or 3 × 7 (Quick).
fn rms_grid(quality: Quality) -> (Vec<f64>, Vec<f64>) {
    match quality {
        Quality::Full => (
            vec![0.02, 0.03, 0.05, 0.07, 0.1, 0.14, 0.2],
            vec![
                0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0,
            ],
        ),
        Quality::Quick => (
            vec![0.02, 0.05, 0.1],
            vec![0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0],
        ),
    }
}

/// Runs the grid of figures 3 and 4 in parallel and measures, on the last cycle's samples
/// (the last repeats the first and is left out), the RMS relative difference of φ(a, t) to
/// the periodic linear-poroelastic porosity at x = 0 and to the quasi-static porosity
/// (φ0 − a)/(1 − a), each relative to the analytical value.
pub(crate) fn rms_study(figure: &'static str, quality: Quality) -> Result<RmsStudy, FigureError> {
    let (amplitudes, periods_pi) = rms_grid(quality);
    let cases: Vec<Case> = amplitudes
        .iter()
        .flat_map(|&a| periods_pi.iter().map(move |&t| Case::new(PHI0, a, t)))
        .collect();
    let outcomes: Vec<Result<(Case, Outcome, Start), FigureError>> = cases
        .par_iter()
        .map(|&case| {
            let (outcome, start) = solve_periodic(figure, case, series_only())?;
            Ok((case, outcome, start))
        })
        .collect();
    let mut points = Vec::new();
    let mut missing = Vec::new();
    for outcome in outcomes {
        let (case, outcome, start) = outcome?;
        match outcome {
            Outcome::Solved(result) => {
                let params = case.parameters(figure)?;
                let lpe = LinearPoroelastic::new(params);
                let qs = QuasiStatic::from_parameters(params);
                let cycle = &result.samples[..result.samples.len() - 1];
                let fail = |source| FigureError::Run {
                    figure,
                    case: case.label(),
                    source: Box::new(source),
                };
                let phi: Vec<f64> = cycle.iter().map(|s| s.piston.phi).collect();
                let phi_lpe = cycle
                    .iter()
                    .map(|s| lpe.periodic_porosity(0.0, s.t))
                    .collect::<Result<Vec<f64>, PoroError>>()
                    .map_err(fail)?;
                let phi_qs = cycle
                    .iter()
                    .map(|s| qs.uniform_porosity(s.t))
                    .collect::<Result<Vec<f64>, PoroError>>()
                    .map_err(fail)?;
                let measure = |what| {
                    move |source| FigureError::Measure {
                        figure,
                        what,
                        source,
                    }
                };
                points.push(RmsPoint {
                    case,
                    lpe: rms_relative(&phi, &phi_lpe)
                        .map_err(measure("RMS relative difference to lpe"))?,
                    qs: rms_relative(&phi, &phi_qs)
                        .map_err(measure("RMS relative difference to qs"))?,
                    cycles: (start == Start::Rest).then_some(result.cycles),
                });
            }
            Outcome::NoSolution(e) => missing.push(no_solution(&case, &e, start)),
        }
    }
    Ok(RmsStudy {
        amplitudes,
        periods_pi,
        points,
        missing,
    })
}

/// The two panels of figures 3 and 4: `value` of each case against T, one curve per A (left),
/// and against A, one curve per T (right), both log–log, dark to light.
pub(crate) fn rms_panels(
    study: &RmsStudy,
    value: fn(&RmsPoint) -> f64,
    y_label: &str,
) -> (Panel, Panel) {
    let n_a = study.amplitudes.len();
    let by_period = study
        .amplitudes
        .iter()
        .enumerate()
        .map(|(i, &a)| {
            let points = study
                .at_amplitude(a)
                .iter()
                .map(|p| (p.case.period(), value(p)))
                .collect();
            Series::line(points, shade(i, n_a))
                .with_markers()
                .labelled(format!("A = {a}"))
        })
        .collect();
    let n_t = study.periods_pi.len();
    let by_amplitude = study
        .periods_pi
        .iter()
        .enumerate()
        .map(|(i, &t)| {
            let points = study
                .at_period(t)
                .iter()
                .map(|p| (p.case.amplitude, value(p)))
                .collect();
            Series::line(points, shade(i, n_t))
                .with_markers()
                .labelled(format!("T = {t}π"))
        })
        .collect();
    (
        Panel {
            title: "(a) against T".into(),
            x: Axis::log("T"),
            y: Axis::log(y_label),
            series: by_period,
        },
        Panel {
            title: "(b) against A".into(),
            x: Axis::log("A"),
            y: Axis::log(y_label),
            series: by_amplitude,
        },
    )
}

/// Slopes of log `value` against log A at each period, as measurements: over all solved
/// amplitudes (`slope_A_T=…pi`, at least three) and between the two smallest
/// (`slope_A_small_T=…pi`, the small-A limit, where the next order of the strain expansion is
/// smallest), and the means of each over the periods (`slope_A_mean`, `slope_A_small_mean`).
pub(crate) fn amplitude_slopes(
    study: &RmsStudy,
    value: fn(&RmsPoint) -> f64,
    what: &str,
) -> Vec<Measurement> {
    let mut out = Vec::new();
    let (mut all, mut small) = (Vec::new(), Vec::new());
    for &t in &study.periods_pi {
        let points: Vec<(f64, f64)> = study
            .at_period(t)
            .iter()
            .map(|p| (p.case.amplitude, value(p)))
            .collect();
        if points.len() >= 3 {
            if let Some(slope) = loglog_slope(&points) {
                all.push(slope);
                out.push(measurement(
                    format!("slope_A_T={t}pi"),
                    slope,
                    format!(
                        "log–log slope of {what} against A at T = {t}π ({} amplitudes {}–{})",
                        points.len(),
                        points[0].0,
                        points[points.len() - 1].0
                    ),
                ));
            }
        }
        if points.len() >= 2 {
            if let Some(slope) = loglog_slope(&points[..2]) {
                small.push(slope);
                out.push(measurement(
                    format!("slope_A_small_T={t}pi"),
                    slope,
                    format!(
                        "log–log slope of {what} against A at T = {t}π between A = {} and {}",
                        points[0].0, points[1].0
                    ),
                ));
            }
        }
    }
    for (name, slopes, range) in [
        ("slope_A_mean", &all, "all amplitudes"),
        ("slope_A_small_mean", &small, "the two smallest amplitudes"),
    ] {
        if !slopes.is_empty() {
            out.push(measurement(
                name,
                slopes.iter().sum::<f64>() / slopes.len() as f64,
                format!(
                    "mean over {} periods of the log–log slope of {what} against A ({range})",
                    slopes.len()
                ),
            ));
        }
    }
    out
}

/// Slope of log `value` against log T at amplitude `a` over T/π ∈ [lo, hi], as measurement
/// `slope_T_{tag}_A=…` (none with fewer than two solved periods there).
pub(crate) fn period_slope(
    study: &RmsStudy,
    value: fn(&RmsPoint) -> f64,
    what: &str,
    a: f64,
    (lo, hi): (f64, f64),
    tag: &str,
) -> Option<Measurement> {
    let points: Vec<(f64, f64)> = study
        .at_amplitude(a)
        .iter()
        .filter(|p| p.case.period_pi >= lo && p.case.period_pi <= hi)
        .map(|p| (p.case.period(), value(p)))
        .collect();
    let slope = loglog_slope(&points)?;
    Some(measurement(
        format!("slope_T_{tag}_A={a}"),
        slope,
        format!(
            "log–log slope of {what} against T at A = {a} over T = {lo}π–{hi}π ({} periods)",
            points.len()
        ),
    ))
}

/// The log–log line `(slope, intercept)` fitted to `points`: `log10 y = slope·log10 x +
/// intercept`, the intercept through the means of the logs (`None` without a slope).
fn log_line(points: &[(f64, f64)]) -> Option<(f64, f64)> {
    let slope = loglog_slope(points)?;
    let n = points.len() as f64;
    let mean = |f: fn(&(f64, f64)) -> f64| points.iter().map(f).sum::<f64>() / n;
    Some((slope, mean(|p| p.1.log10()) - slope * mean(|p| p.0.log10())))
}

/// The measurement `crossover_T_A=…`: the period at which the power laws fitted over the slow
/// and the fast ranges of T (at amplitude `a`) meet, the number that separates slow from fast
/// loading in this comparison (`None` when a range has fewer than two solved periods or the
/// slopes are equal).
pub(crate) fn crossover(
    study: &RmsStudy,
    value: fn(&RmsPoint) -> f64,
    what: &str,
    a: f64,
    ranges: [(f64, f64); 2],
) -> Option<Measurement> {
    let fit = |(lo, hi): (f64, f64)| {
        let points: Vec<(f64, f64)> = study
            .at_amplitude(a)
            .iter()
            .filter(|p| p.case.period_pi >= lo && p.case.period_pi <= hi)
            .map(|p| (p.case.period(), value(p)))
            .collect();
        log_line(&points)
    };
    let ((s_slow, c_slow), (s_fast, c_fast)) = (fit(ranges[0])?, fit(ranges[1])?);
    if s_slow == s_fast {
        return None;
    }
    let t = 10f64.powf((c_fast - c_slow) / (s_slow - s_fast));
    Some(measurement(
        format!("crossover_T_A={a}"),
        t,
        format!(
            "period where the power laws of {what} fitted over T = {}π–{}π (slope {s_slow:.3}) and \
             {}π–{}π (slope {s_fast:.3}) meet, A = {a}",
            ranges[0].0, ranges[0].1, ranges[1].0, ranges[1].1
        ),
    ))
}

/// What distinguishes figure 3 from figure 4: the analytical solution compared with, and the
/// trend lines drawn.
pub(crate) struct RmsFigure {
    /// The figure's name.
    pub name: &'static str,
    /// The figure's title.
    pub title: &'static str,
    /// The analytical solution's short name (`lpe`, `qs`).
    pub against: &'static str,
    /// The difference of a case to it.
    pub value: fn(&RmsPoint) -> f64,
    /// The slow and fast ranges of T/π for the slopes against T.
    pub ranges: [(f64, f64); 2],
    /// The trend lines of the left panel (against T).
    pub period_trends: fn(&RmsStudy) -> Vec<Series>,
    /// The exponent and label of the trend line against A (right panel).
    pub amplitude_trend: (f64, &'static str),
}

/// Figure 3 or 4 (`spec`): the A × T study, its two panels with the trend lines, and the
/// measurements: the slopes against A at each T, against T at each A over the slow and fast
/// ranges, the most cycles to become periodic and the cases without a solution.
pub(crate) fn rms_figure(spec: &RmsFigure, quality: Quality) -> Result<Figure, FigureError> {
    let study = rms_study(spec.name, quality)?;
    let value = spec.value;
    let what = format!("the RMS relative difference to {}", spec.against);
    let mut measurements = amplitude_slopes(&study, value, &what);
    let [slow, fast] = spec.ranges;
    for &a in &study.amplitudes {
        measurements.extend(period_slope(&study, value, &what, a, slow, "slow"));
        measurements.extend(period_slope(&study, value, &what, a, fast, "fast"));
    }
    measurements.extend(study.max_cycles());
    for &a in &study.amplitudes {
        measurements.extend(study.cycles_slope(a, fast.1));
        measurements.extend(crossover(&study, value, &what, a, spec.ranges));
    }
    measurements.extend(study.missing.iter().cloned());
    let y_label = format!("RMS relative difference to {}", spec.against);
    let (mut left, mut right) = rms_panels(&study, value, &y_label);
    left.series.extend((spec.period_trends)(&study));
    if let Some(first) = study
        .at_period(study.periods_pi[study.periods_pi.len() - 1])
        .first()
    {
        let a_max = study.amplitudes[study.amplitudes.len() - 1];
        let x0 = first.case.amplitude;
        let (exponent, label) = spec.amplitude_trend;
        right
            .series
            .push(trend((x0, value(first)), exponent, (x0, a_max), label));
    }
    Ok(Figure {
        name: spec.name,
        title: spec.title.into(),
        columns: 2,
        panels: vec![left, right],
        table: None,
        measurements,
    })
}
