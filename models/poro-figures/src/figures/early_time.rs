//! Figure 13 of the paper (`early-time`, label `fig:et_and_vf`, appendix B): early-time
//! response and the periodic response to very fast loading, φ0 = 0.75, A = 0.02, T = 0.001π.
//!
//! One load-history run from rest to t = 2 (≈ 640 cycles; the transient e^{−π² t} is then
//! ~3e-9, i.e. periodic to the time tolerance) on Chebyshev degree ⌈3.5/√T⌉ = 63 (the measured
//! default for this period, docs/model-defaults.md), sampled at Lagrangian probes (every 0.001
//! on X ≤ 0.25, every 0.01 beyond) gives every panel; Δφ = φ − ⟨φ̄⟩ throughout,
//! ⟨φ̄⟩ = 1 − (1 − φ0)/√(1 − A). The linear solutions are evaluated at x = X (linear theory).
//!
//! * (a) Δφ(X) at t/T = 0.25, 0.5, 0.75, 1 of the first cycle: numerical, "lpe" (full linear
//!   series) and "et" (semi-infinite Duhamel integral).
//! * (b) penetration distance δ(t) against √t (40 times on √t ≤ 0.5): the largest X at which
//!   |φ − φ0| reaches θ = 0.1 (1 − φ0) A (a strain of 10 % of the macroscopic strain A), for
//!   the numerical, lpe and et solutions, with the trend δ = 2√t of §3.2. For the mean
//!   compression A/2 entering a semi-infinite layer, ψ = (A/2) e^{−x²/4t}/√(πt), so
//!   δ = 2√t·√(ln(A/(2θ'√(πt)))) with θ' = θ/(1 − φ0): linear in √t up to a slowly varying
//!   logarithm (slope ≈ 3.3 at t = 0.01–0.04 for this θ); the least-squares slope of δ against
//!   √t over δ ≤ 0.8 (before the layer reaches the wall) is reported.
//! * (c) Δφ(X) at t/T = 0, 0.25, 0.5, 0.75 of the last cycle (periodic): numerical, lpe and "vf"
//!   (Stokes' second problem).
//! * (d) Δφ(1, t) at the wall against √t: numerical, lpe, vf (a constant: vf has no
//!   transient).
//!
//! Measurements: min φ(a, t) over the first cycle against the et prediction
//! φ0 − (1 − φ0) A √(π/T) I_max (eq. 3.7), the δ slopes, and Δφ(1, t) at the end.

use super::numerics_support::{paper_laws, parameters, run_error};
use crate::model::{Accent, Axis, Colour, Figure, LineStyle, Measurement, Panel, Quality, Series};
use crate::FigureError;
use mol_core::metrics::least_squares_slope;
use mol_time::{Method, Options};
use poroelastic::analytic::{
    piston_extrema, AnalyticSolution, EarlyTime, LinearPoroelastic, Scales, VeryFast,
};
use poroelastic::defaults::default_chebyshev_degree;
use poroelastic::simulation::history::{run_history, HistorySettings};
use poroelastic::simulation::{Formulation, Grid};
use poroelastic::PoroError;
use rayon::prelude::*;
use std::f64::consts::PI;

const NAME: &str = "early-time";
/// Relaxed porosity.
pub const PHI0: f64 = 0.75;
/// Amplitude.
pub const AMPLITUDE: f64 = 0.02;
/// Period / π.
pub const PERIOD_OVER_PI: f64 = 0.001;
/// Penetration threshold on |φ − φ0| relative to (1 − φ0) A.
pub const THRESHOLD: f64 = 0.1;
/// Fit window of δ against √t: δ ≤ this, before the layer reaches the wall.
pub const SLOPE_MAX_DELTA: f64 = 0.8;
/// Phases of the first-cycle profiles (a).
const FIRST_PHASES: [f64; 4] = [0.25, 0.5, 0.75, 1.0];
/// Phases of the periodic profiles (c).
const PERIODIC_PHASES: [f64; 4] = [0.0, 0.25, 0.5, 0.75];

/// Largest X at which |φ(X) − φ0| ≥ θ, linearly interpolated between probes (0 if none).
fn penetration(xs: &[f64], phi: &[f64], phi0: f64, theta: f64) -> f64 {
    for i in (0..xs.len()).rev() {
        let excess = (phi[i] - phi0).abs() - theta;
        if excess >= 0.0 {
            if i + 1 == xs.len() {
                return xs[i];
            }
            let next = (phi[i + 1] - phi0).abs() - theta;
            let w = excess / (excess - next);
            return xs[i] + w * (xs[i + 1] - xs[i]);
        }
    }
    0.0
}

/// The Lagrangian probes (module docs).
fn probes(quality: Quality) -> Vec<f64> {
    let (fine, coarse) = match quality {
        Quality::Full => (250, 75),
        Quality::Quick => (125, 25),
    };
    (0..=fine)
        .map(|i| 0.25 * i as f64 / fine as f64)
        .chain((1..=coarse).map(|i| 0.25 + 0.75 * i as f64 / coarse as f64))
        .collect()
}

/// The three curves of panels (b) and (d), in the legend: the numerical solution (black), lpe
/// (blue, dotted) and a third solution `name` (`accent`, dashed).
fn three_curves(
    numerical: Vec<(f64, f64)>,
    lpe: Vec<(f64, f64)>,
    (name, other, accent): (&str, Vec<(f64, f64)>, Accent),
) -> [Series; 3] {
    [
        Series::line(numerical, Colour::Black).labelled("numerical"),
        Series::line(lpe, Colour::Accent(Accent::Blue))
            .styled(LineStyle::Dotted)
            .labelled("lpe"),
        Series::line(other, Colour::Accent(accent))
            .styled(LineStyle::Dashed)
            .labelled(name),
    ]
}

/// The curves of one time in panels (a) and (c): the numerical solution solid, lpe dotted and
/// the third solution dashed, all in the time's shade (`shade` ∈ [0, 1], dark → light), so
/// that times are told apart by colour and solutions by line style.
fn shaded_curves(
    numerical: Vec<(f64, f64)>,
    lpe: Vec<(f64, f64)>,
    other: Vec<(f64, f64)>,
    shade: f64,
) -> [Series; 3] {
    let colour = Colour::Shade(shade);
    [
        Series::line(numerical, colour),
        Series::line(lpe, colour).styled(LineStyle::Dotted),
        Series::line(other, colour).styled(LineStyle::Dashed),
    ]
}

/// The legend keys of panels (a) and (c): which line style is which solution.
fn solution_keys(name: &str) -> [Series; 3] {
    [
        Series::key("numerical", LineStyle::Solid),
        Series::key("lpe", LineStyle::Dotted),
        Series::key(name, LineStyle::Dashed),
    ]
}

/// Computes `early-time`.
pub fn figure(quality: Quality) -> Result<Figure, FigureError> {
    let period = PERIOD_OVER_PI * PI;
    let params = parameters(NAME, PHI0, AMPLITUDE, period)?;
    let err = run_error(NAME, PHI0, AMPLITUDE, period);
    let xs = probes(quality);
    let (t_end, root_points): (f64, usize) = match quality {
        Quality::Full => (2.0, 30),
        Quality::Quick => (1.0, 12),
    };
    // Output times: first-cycle profiles, the √t series of (b) and (d), the last cycle.
    let first: Vec<f64> = FIRST_PHASES.iter().map(|p| p * period).collect();
    let root_t: Vec<f64> = (1..=root_points)
        .map(|i| {
            let r = t_end.sqrt() * i as f64 / root_points as f64;
            r * r
        })
        .collect();
    let last_start = ((t_end / period).floor() - 1.0) * period;
    let last: Vec<f64> = PERIODIC_PHASES
        .iter()
        .map(|p| last_start + p * period)
        .collect();
    let piston_cycle: Vec<f64> = (1..=50).map(|i| period * i as f64 / 50.0).collect();
    let early: Vec<f64> = (1..=40)
        .map(|i| {
            let r = 0.5 * i as f64 / 40.0;
            r * r
        })
        .collect();
    let mut times: Vec<f64> = first
        .iter()
        .chain(&early)
        .chain(&root_t)
        .chain(&last)
        .chain(&piston_cycle)
        .copied()
        .collect();
    times.sort_by(f64::total_cmp);
    times.dedup_by(|a, b| (*a - *b).abs() < 1e-12 * period);

    let settings = HistorySettings {
        formulation: Formulation::Eulerian,
        grid: Grid::Chebyshev(default_chebyshev_degree(period)),
        method: Method::Bdf(Default::default()),
        options: Options::with_tolerances(1e-8, 1e-10),
        times: times.clone(),
        probes: xs.clone(),
    };
    let history =
        run_history(paper_laws(PHI0).map_err(&err)?, params.loading(), &settings).map_err(&err)?;
    let at = |t: f64| {
        // Every t asked for is one of `times` (sorted), so this is its index.
        let i = times.partition_point(|&s| s < t - 1e-12 * period);
        &history.samples[i.min(history.samples.len() - 1)]
    };
    let mean = Scales::new(&params).mean_porosity;
    let (lpe, et, vf) = (
        LinearPoroelastic::new(params),
        EarlyTime::new(params),
        VeryFast::new(params),
    );
    let theta = THRESHOLD * (1.0 - PHI0) * AMPLITUDE;
    let zoom: Vec<f64> = xs.iter().copied().filter(|&x| x <= 0.25).collect();
    let profile = |f: &(dyn Fn(f64) -> Result<f64, PoroError> + Sync)| {
        zoom.par_iter()
            .map(|&x| Ok((x, f(x)? - mean)))
            .collect::<Result<Vec<_>, PoroError>>()
    };

    // Profiles of Δφ(X) on X ≤ 0.25 at `times` (shaded dark → light), against lpe and
    // `other` (panels a and c).
    let profiles = |times: &[f64],
                    (name, other): (&str, &(dyn AnalyticSolution + Sync))|
     -> Result<Vec<Series>, FigureError> {
        let mut out = Vec::new();
        for (k, &t) in times.iter().enumerate() {
            let numerical = at(t)
                .probes
                .iter()
                .filter(|p| p.lagrangian <= 0.25)
                .map(|p| (p.lagrangian, p.phi - mean))
                .collect();
            let linear = profile(&|x| lpe.porosity(x, t)).map_err(&err)?;
            let third = profile(&|x| other.porosity(x, t)).map_err(&err)?;
            let shade = k as f64 / (times.len().max(2) - 1) as f64;
            out.extend(shaded_curves(numerical, linear, third, shade));
        }
        out.extend(solution_keys(name));
        Ok(out)
    };

    // (a) first cycle.
    let panel_a = profiles(&first, ("et", &et))?;

    // (b) penetration distance.
    let numerical_delta: Vec<(f64, f64)> = early
        .iter()
        .map(|&t| {
            let phi: Vec<f64> = at(t).probes.iter().map(|p| p.phi).collect();
            (t.sqrt(), penetration(&xs, &phi, PHI0, theta))
        })
        .collect();
    let analytic_delta = |f: &(dyn Fn(f64, f64) -> Result<f64, PoroError> + Sync)| {
        early
            .par_iter()
            .map(|&t| {
                let phi = xs.iter().map(|&x| f(x, t)).collect::<Result<Vec<_>, _>>()?;
                Ok((t.sqrt(), penetration(&xs, &phi, PHI0, theta)))
            })
            .collect::<Result<Vec<_>, PoroError>>()
    };
    let lpe_delta = analytic_delta(&|x, t| lpe.porosity(x, t)).map_err(&err)?;
    let et_delta = analytic_delta(&|x, t| et.porosity(x, t)).map_err(&err)?;
    let slope = |points: &[(f64, f64)]| {
        let (root_t, delta): (Vec<f64>, Vec<f64>) = points
            .iter()
            .take_while(|(_, d)| *d <= SLOPE_MAX_DELTA)
            .copied()
            .unzip();
        least_squares_slope(&root_t, &delta).map_err(|source| FigureError::Measure {
            figure: NAME,
            what: "least-squares slope of the penetration distance against √t",
            source,
        })
    };
    let root_max = early.last().map_or(0.5, |t| t.sqrt());
    let mut measurements = vec![
        Measurement {
            name: "penetration_slope_numerical".to_string(),
            value: slope(&numerical_delta)?,
            description: "least-squares slope of δ against √t, numerical".to_string(),
        },
        Measurement {
            name: "penetration_slope_lpe".to_string(),
            value: slope(&lpe_delta)?,
            description: "least-squares slope of δ against √t, lpe".to_string(),
        },
        Measurement {
            name: "penetration_slope_et".to_string(),
            value: slope(&et_delta)?,
            description: "least-squares slope of δ against √t, et".to_string(),
        },
    ];
    let mut panel_b =
        three_curves(numerical_delta, lpe_delta, ("et", et_delta, Accent::Red)).to_vec();
    let fitted = measurements[0].value;
    panel_b.push(
        Series::line(vec![(0.0, 0.0), (root_max, 2.0 * root_max)], Colour::Black)
            .styled(LineStyle::Dashed)
            .labelled("2√t (§3.2)"),
    );
    panel_b.push(
        Series::line(
            vec![(0.0, 0.0), (root_max, fitted * root_max)],
            Colour::Black,
        )
        .styled(LineStyle::Dotted)
        .labelled(format!(
            "fit {fitted:.2}√t (threshold {:.0} %)",
            100.0 * THRESHOLD
        )),
    );

    // (c) periodic regime.
    let panel_c = profiles(&last, ("vf", &vf))?;

    // (d) the wall.
    let wall_numerical: Vec<(f64, f64)> = root_t
        .iter()
        .map(|&t| (t.sqrt(), at(t).wall.phi - mean))
        .collect();
    let wall_lpe = root_t
        .iter()
        .map(|&t| Ok((t.sqrt(), lpe.porosity(1.0, t)? - mean)))
        .collect::<Result<Vec<_>, PoroError>>()
        .map_err(&err)?;
    let wall_vf = root_t
        .iter()
        .map(|&t| Ok((t.sqrt(), vf.porosity(1.0, t)? - mean)))
        .collect::<Result<Vec<_>, PoroError>>()
        .map_err(&err)?;
    for (name, series) in [
        ("numerical", &wall_numerical),
        ("lpe", &wall_lpe),
        ("vf", &wall_vf),
    ] {
        if let Some(&(_, v)) = series.last() {
            measurements.push(Measurement {
                name: format!("wall_dphi_end_{name}"),
                value: v,
                description: format!("Δφ(1, t = {t_end}) of {name}"),
            });
        }
    }
    let panel_d = three_curves(wall_numerical, wall_lpe, ("vf", wall_vf, Accent::Magenta)).to_vec();

    // Piston minimum of the first cycle against eq. 3.7.
    let min_numerical = piston_cycle
        .iter()
        .map(|&t| at(t).piston.phi)
        .fold(f64::INFINITY, f64::min);
    let extrema = piston_extrema().map_err(&err)?;
    let min_et = PHI0 - (1.0 - PHI0) * AMPLITUDE * (PI / period).sqrt() * extrema.i_max;
    measurements.push(Measurement {
        name: "piston_min_phi_first_cycle_numerical".to_string(),
        value: min_numerical,
        description: "min φ(a, t) over the first cycle (50 samples), numerical".to_string(),
    });
    measurements.push(Measurement {
        name: "piston_min_phi_et".to_string(),
        value: min_et,
        description: "φ0 − (1 − φ0) A √(π/T) I_max (eq. 3.7)".to_string(),
    });

    Ok(Figure {
        name: NAME,
        title: "Figure 13: early time and very fast loading (φ_0 = 0.75, A = 0.02, T = 0.001π)"
            .to_string(),
        columns: 2,
        panels: vec![
            Panel {
                title: "(a) first cycle, t/T = 0.25, 0.5, 0.75, 1".to_string(),
                x: Axis::linear("X").with_range(0.0, 0.25),
                y: Axis::linear("Δφ").with_colour_bar(
                    "t/T",
                    FIRST_PHASES[0],
                    FIRST_PHASES[FIRST_PHASES.len() - 1],
                ),
                series: panel_a,
            },
            Panel {
                title: "(b) penetration distance".to_string(),
                x: Axis::linear("√t"),
                y: Axis::linear("δ").with_range(0.0, 1.0),
                series: panel_b,
            },
            Panel {
                title: "(c) periodic regime, t/T = 0, 0.25, 0.5, 0.75".to_string(),
                x: Axis::linear("X").with_range(0.0, 0.25),
                y: Axis::linear("Δφ").with_colour_bar(
                    "t/T − n",
                    PERIODIC_PHASES[0],
                    PERIODIC_PHASES[PERIODIC_PHASES.len() - 1],
                ),
                series: panel_c,
            },
            Panel {
                title: "(d) Δφ at the wall".to_string(),
                x: Axis::linear("√t"),
                y: Axis::linear("Δφ(1, t)"),
                series: panel_d,
            },
        ],
        table: None,
        measurements,
    })
}

#[cfg(test)]
mod tests {
    use super::penetration;
    use approx::assert_abs_diff_eq;

    #[test]
    fn penetration_interpolates_the_last_crossing() {
        // |φ − φ0| = 1 − X crosses θ = 0.25 at X = 0.75, between the probes 0.5 and 1.
        let xs = [0.0, 0.5, 1.0];
        let phi: Vec<f64> = xs.iter().map(|x| 0.5 - (1.0 - x)).collect();
        assert_abs_diff_eq!(penetration(&xs, &phi, 0.5, 0.25), 0.75, epsilon = 1e-15);
        assert_eq!(penetration(&xs, &[0.5; 3], 0.5, 0.25), 0.0);
    }
}
