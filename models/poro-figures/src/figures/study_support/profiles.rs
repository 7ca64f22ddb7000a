//! The mid-cycle Δφ profiles of figures 7 and 10, raw and normalised by Δφ^M, and their
//! collapse measurements.

use super::{collapse_index, measurement, no_solution, shade, solve, Case, Outcome, Start};
use crate::model::{Axis, LineStyle, Measurement, Panel, Series};
use crate::FigureError;
use poroelastic::analytic::Scales;
use poroelastic::simulation::{Outputs, RunResult};
use poroelastic::PoroError;
use rayon::prelude::*;

/// A curve (x, y).
pub(crate) type Curve = Vec<(f64, f64)>;

/// The mid-cycle (t = T/2 of the last cycle) profile of Δφ against X of a solved run with
/// profiles on.
pub(crate) fn mid_cycle_profile(result: &RunResult) -> Option<Vec<(f64, f64)>> {
    result
        .profiles
        .iter()
        .find(|p| (p.t_frac - 0.5).abs() < 1e-9)
        .map(|p| p.points.iter().map(|f| (f.lagrangian, f.dphi)).collect())
}

/// The mid-cycle Δφ profiles of a family of cases drawn in one line style (figures 7 and 10).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ProfileFamily {
    /// Line style of the family.
    pub style: LineStyle,
    /// The solved cases with their raw profile (X, Δφ) and normalised profile (X, Δφ/Δφ^M).
    pub curves: Vec<(Case, Curve, Curve)>,
}

/// Runs `cases` in parallel with profiles and returns the family of mid-cycle profiles and one
/// measurement per case without a solution.
pub(crate) fn profile_family(
    figure: &'static str,
    cases: &[Case],
    style: LineStyle,
) -> Result<(ProfileFamily, Vec<Measurement>), FigureError> {
    let outcomes = cases
        .par_iter()
        .map(|&case| Ok((case, solve(figure, case, Outputs::default())?)))
        .collect::<Result<Vec<(Case, Outcome)>, FigureError>>()?;
    let mut curves = Vec::new();
    let mut missing = Vec::new();
    for (case, outcome) in outcomes {
        match outcome {
            Outcome::Solved(result) => {
                let raw = mid_cycle_profile(&result).ok_or_else(|| FigureError::Run {
                    figure,
                    case: case.label(),
                    source: Box::new(PoroError::InvalidSetting {
                        name: "outputs.profiles",
                        value: f64::NAN,
                        allowed: "on (the mid-cycle profile is missing)",
                    }),
                })?;
                let scale = Scales::new(&case.parameters(figure)?).porosity_change;
                let normalised = raw.iter().map(|&(x, d)| (x, d / scale)).collect();
                curves.push((case, raw, normalised));
            }
            Outcome::NoSolution(e) => missing.push(no_solution(&case, &e, Start::Rest)),
        }
    }
    Ok((ProfileFamily { style, curves }, missing))
}

/// The two panels of figures 7 and 10: raw (left) and normalised (right) mid-cycle Δφ
/// profiles against X, shaded dark to light within each family, labelled by `label`.
pub(crate) fn profile_panels(families: &[ProfileFamily], label: fn(&Case) -> String) -> Vec<Panel> {
    let panel = |title: &str, y: &str, normalised: bool| {
        let series = families
            .iter()
            .flat_map(|family| {
                let n = family.curves.len();
                family
                    .curves
                    .iter()
                    .enumerate()
                    .map(move |(i, (case, raw, norm))| {
                        let points = if normalised { norm } else { raw };
                        Series::line(points.clone(), shade(i, n))
                            .styled(family.style)
                            .labelled(label(case))
                    })
            })
            .collect();
        Panel {
            title: title.into(),
            x: Axis::linear("X"),
            y: Axis::linear(y),
            series,
        }
    };
    vec![
        panel("(a) Δφ at mid-cycle", "Δφ", false),
        panel("(b) normalised", "Δφ/Δφ^M", true),
    ]
}

/// Collapse measurements of a family: the collapse index of the raw and of the normalised
/// profiles over all X and over X ≥ `x_far`, and the largest |Δφ/Δφ^M + 1| (the quasi-static
/// value at mid-cycle is exactly −1).
pub(crate) fn collapse_measurements(
    family: &ProfileFamily,
    tag: &str,
    x_far: f64,
) -> Vec<Measurement> {
    let raw: Vec<Vec<(f64, f64)>> = family.curves.iter().map(|c| c.1.clone()).collect();
    let norm: Vec<Vec<(f64, f64)>> = family.curves.iter().map(|c| c.2.clone()).collect();
    let from_qs = norm
        .iter()
        .flatten()
        .map(|&(_, y)| (y + 1.0).abs())
        .fold(0.0, f64::max);
    vec![
        measurement(
            format!("collapse_raw_{tag}"),
            collapse_index(&raw, 0.0),
            format!("collapse index of the raw Δφ profiles, {tag} (0 = identical curves)"),
        ),
        measurement(
            format!("collapse_normalised_{tag}"),
            collapse_index(&norm, 0.0),
            format!("collapse index of the Δφ/Δφ^M profiles, {tag}, all X"),
        ),
        measurement(
            format!("collapse_normalised_far_{tag}"),
            collapse_index(&norm, x_far),
            format!("collapse index of the Δφ/Δφ^M profiles, {tag}, X ≥ {x_far}"),
        ),
        measurement(
            format!("max_deviation_from_qs_{tag}"),
            from_qs,
            format!("largest |Δφ/Δφ^M + 1| over X and the cases, {tag}"),
        ),
    ]
}
