//! Shared machinery of the comparison and parameter-study figures (figures 3, 4, 6, 7, 9, 10).
//!
//! Every case is the paper's model (Hencky elasticity, Kozeny–Carman permeability, §2.5 and
//! eq. 2.9) run from rest to the periodic regime with the measured defaults
//! (`RunSettings::recommended`). Some cases have no solution: at large A and short T the
//! Kozeny–Carman layer closes its pores at the piston (`docs/model-defaults.md`, "Cases without
//! a solution"); [`solve`] reports them as [`Outcome::NoSolution`] so that a figure can leave
//! the point out and say so, while any other failure is an error of the figure.
//!
//! Measures used by the figures:
//! - RMS relative difference of the computed porosity φ to an analytical one φ_ref over the
//!   samples of one cycle, `sqrt(mean(((φ − φ_ref)/φ_ref)²))`, the paper's measure for
//!   figures 3 and 4 ([`mol_core::metrics::rms_relative`]).
//! - least-squares slope of log y against log x ([`loglog_slope`]).
//! - the collapse index of a family of profiles ([`collapse_index`]).
//!
//! Submodules: [`rms`] (the A × T comparison of figures 3 and 4), [`extremes`] (the
//! extremes panels of figures 6 and 9), [`profiles`] (the mid-cycle profiles of figures 7
//! and 10).

pub(crate) mod extremes;
pub(crate) mod profiles;
pub(crate) mod rms;

pub(crate) use crate::common::measurement;
pub(crate) use extremes::{asymmetry, extremes_panels, left_right_difference, normalised_extremes};
pub(crate) use profiles::{collapse_measurements, profile_family, profile_panels};
pub(crate) use rms::{rms_figure, RmsFigure, RmsPoint, RmsStudy};

use crate::model::{Accent, Colour, LineStyle, Measurement, Series};
use crate::FigureError;
use mol_core::metrics::log_log_slope;
use poroelastic::simulation::{
    continue_in_amplitude, is_breakdown, run, ContinuationSettings, Outputs, RunResult, RunSettings,
};
use poroelastic::{Parameters, PoroError, StandardConstitutive};

/// The paper's relaxed porosity for the parameter study (§4).
pub(crate) const PHI0: f64 = 0.75;

/// A case of a study: φ0, A and T/π (periods are given as multiples of π, as in the paper).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Case {
    /// Relaxed porosity φ0.
    pub phi0: f64,
    /// Loading amplitude A.
    pub amplitude: f64,
    /// T/π.
    pub period_pi: f64,
}

impl Case {
    /// A case with φ0, A and T = `period_pi`·π.
    pub fn new(phi0: f64, amplitude: f64, period_pi: f64) -> Self {
        Self {
            phi0,
            amplitude,
            period_pi,
        }
    }

    /// The period T.
    pub fn period(&self) -> f64 {
        self.period_pi * std::f64::consts::PI
    }

    /// `φ0 = 0.75, A = 0.1, T = 0.1π`.
    pub fn label(&self) -> String {
        format!(
            "φ0 = {}, A = {}, T = {}π",
            self.phi0, self.amplitude, self.period_pi
        )
    }

    /// Validated parameters of the case.
    pub fn parameters(&self, figure: &'static str) -> Result<Parameters, FigureError> {
        Parameters::new(self.phi0, self.amplitude, self.period()).map_err(|source| {
            FigureError::Run {
                figure,
                case: self.label(),
                source: Box::new(source),
            }
        })
    }
}

/// The outcome of one case.
#[derive(Debug)]
pub(crate) enum Outcome {
    /// The run reached the periodic regime.
    Solved(Box<RunResult>),
    /// The model has no solution: the integration stopped because the state left the
    /// admissible set (the pores close at the piston, or Hencky's diffusivity changes sign).
    NoSolution(PoroError),
}

/// Runs `case` (Hencky / Kozeny–Carman, recommended numerics) with `outputs`.
pub(crate) fn solve(
    figure: &'static str,
    case: Case,
    outputs: Outputs,
) -> Result<Outcome, FigureError> {
    let fail = |source| FigureError::Run {
        figure,
        case: case.label(),
        source: Box::new(source),
    };
    let params = case.parameters(figure)?;
    let constitutive =
        StandardConstitutive::from_names("hencky", "kozeny-carman", case.phi0).map_err(fail)?;
    let mut settings = RunSettings::recommended(params);
    settings.outputs = outputs;
    match run(constitutive, params.loading(), &settings) {
        Ok(result) if result.converged => Ok(Outcome::Solved(Box::new(result))),
        Ok(result) => Err(fail(PoroError::NotConverged {
            what: "run to the periodic regime",
            tolerance: result.periodic_rms,
            limit: result.cycles,
            unit: "cycles",
        })),
        Err(e) if is_breakdown(&e) => Ok(Outcome::NoSolution(e)),
        Err(e) => Err(fail(e)),
    }
}

/// How [`solve_periodic`] settled a case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Start {
    /// Integrated from rest at full amplitude, the paper's start (solved or not).
    Rest,
    /// Started from rest the pores close in the first compression; the periodic state was
    /// found by continuation in the amplitude.
    Continuation,
    /// Started from rest the pores close in the first compression, and the branch of periodic
    /// states followed by continuation ends at this amplitude, below the case's (to 1 %).
    BranchEnd(f64),
}

/// First amplitude of the continuation, as a fraction of the case's: well inside what a start
/// from rest survives at every period of figures 3, 4 and 6 (`poro limits`: A_max from rest
/// is 0.022 at T = 0.001π, the shortest period, where the cases start at A = 0.03).
pub(crate) const CONTINUATION_START: f64 = 0.25;

/// [`solve`], and where the start from rest breaks down, the periodic state of the case by
/// continuation in the amplitude (`poroelastic::simulation::continue_in_amplitude`, from
/// [`CONTINUATION_START`]·A with its default steps): a case is [`Outcome::NoSolution`] only
/// when the branch of periodic states with φ > 0 ends below its amplitude.
pub(crate) fn solve_periodic(
    figure: &'static str,
    case: Case,
    outputs: Outputs,
) -> Result<(Outcome, Start), FigureError> {
    let from_rest = solve(figure, case, outputs.clone())?;
    let Outcome::NoSolution(error) = from_rest else {
        return Ok((from_rest, Start::Rest));
    };
    let fail = |source| FigureError::Run {
        figure,
        case: case.label(),
        source: Box::new(source),
    };
    let params = case.parameters(figure)?;
    let constitutive =
        StandardConstitutive::from_names("hencky", "kozeny-carman", case.phi0).map_err(fail)?;
    let mut settings = RunSettings::recommended(params);
    settings.outputs = outputs;
    let cont = ContinuationSettings::starting_at(CONTINUATION_START * case.amplitude);
    let found =
        continue_in_amplitude(constitutive, &settings, case.amplitude, &cont).map_err(fail)?;
    Ok(if found.reached_target() {
        (Outcome::Solved(Box::new(found.result)), Start::Continuation)
    } else {
        (Outcome::NoSolution(error), Start::BranchEnd(found.reached))
    })
}

/// Outputs without profiles (piston, middle and wall series only).
pub(crate) fn series_only() -> Outputs {
    Outputs {
        profiles: false,
        ..Outputs::default()
    }
}

/// The measurement that records a case left out of a figure for want of a solution: started
/// from rest the porosity at the piston reaches 0 during the first compression, and where
/// `start` says so, the branch of periodic states ends below the case's amplitude.
pub(crate) fn no_solution(case: &Case, error: &PoroError, start: Start) -> Measurement {
    let periodic = match start {
        Start::BranchEnd(a) => format!(
            "; no periodic state with φ > 0: the branch followed by continuation in the \
             amplitude ends at A = {a:.4}"
        ),
        Start::Rest | Start::Continuation => String::new(),
    };
    Measurement {
        name: format!(
            "no_solution_phi0={}_A={}_T={}pi",
            case.phi0, case.amplitude, case.period_pi
        ),
        value: case.period(),
        description: format!(
            "{} left out (value = T): started from rest, the porosity at the piston reaches 0 \
             during the first compression{periodic}; {error}",
            case.label()
        ),
    }
}

/// Least-squares slope of log y against log x of the points
/// ([`mol_core::metrics::log_log_slope`]); `None` when they do not determine one (fewer than
/// two points, equal abscissae, or a value that is not positive), and the figure then leaves
/// the measurement out.
pub(crate) fn loglog_slope(points: &[(f64, f64)]) -> Option<f64> {
    let (x, y): (Vec<f64>, Vec<f64>) = points.iter().copied().unzip();
    log_log_slope(&x, &y).ok()
}

/// Collapse index of profiles sampled at the same abscissae, over the abscissae x ≥ `x_min`:
/// `max_x (max_k f_k(x) − min_k f_k(x)) / max_{x,k} |f_k(x)|`. It is 0 for identical
/// curves and close to 1 when the curves differ by orders of magnitude.
pub(crate) fn collapse_index(curves: &[Vec<(f64, f64)>], x_min: f64) -> f64 {
    let Some(first) = curves.first() else {
        return 0.0;
    };
    let mut spread: f64 = 0.0;
    let mut size: f64 = 0.0;
    for (i, &(x, _)) in first.iter().enumerate() {
        if x < x_min {
            continue;
        }
        let values = curves.iter().map(|c| c[i].1);
        let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
        spread = spread.max(hi - lo);
        size = size.max(lo.abs()).max(hi.abs());
    }
    if size > 0.0 {
        spread / size
    } else {
        0.0
    }
}

/// Position of item `i` of `n` on the dark-to-light shade.
pub(crate) fn shade(i: usize, n: usize) -> Colour {
    Colour::Shade(if n > 1 {
        i as f64 / (n - 1) as f64
    } else {
        0.0
    })
}

/// A grey dotted reference line `y = y0 (x/x0)^exponent` over `[x_lo, x_hi]`.
pub(crate) fn trend(
    (x0, y0): (f64, f64),
    exponent: f64,
    (x_lo, x_hi): (f64, f64),
    label: &str,
) -> Series {
    let at = |x: f64| (x, y0 * (x / x0).powf(exponent));
    Series::line(vec![at(x_lo), at(x_hi)], Colour::Accent(Accent::Grey))
        .styled(LineStyle::Dotted)
        .labelled(label)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn slope_of_a_power_law_is_its_exponent() {
        let points: Vec<(f64, f64)> = [0.1, 0.3, 1.0, 3.0]
            .iter()
            .map(|&x: &f64| (x, 5.0 * x.powf(-0.5)))
            .collect();
        assert_abs_diff_eq!(loglog_slope(&points).unwrap() + 0.5, 0.0, epsilon = 1e-12);
        assert_eq!(loglog_slope(&points[..1]), None);
    }

    #[test]
    fn collapse_index_of_scaled_and_equal_curves() {
        let base: Vec<(f64, f64)> = (0..5).map(|i| (i as f64 / 4.0, -1.0 - i as f64)).collect();
        let scaled: Vec<(f64, f64)> = base.iter().map(|&(x, y)| (x, 0.01 * y)).collect();
        // Equal curves: 0. A curve and its 1 % copy: spread 5·0.99 over size 5.
        assert_eq!(collapse_index(&[base.clone(), base.clone()], 0.0), 0.0);
        assert_abs_diff_eq!(collapse_index(&[base, scaled], 0.0), 0.99, epsilon = 1e-12);
    }
}
