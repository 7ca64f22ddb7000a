//! Shared machinery of the profile, time-series and phase-portrait figures (figures 2, 5, 8,
//! 11, 17): running a case, and turning a run into the paper's panels.
//!
//! Conventions (paper §4 and the captions of figures 2, 5, 8, 11):
//! - one cycle of the periodic regime, `t = nT … (n+1)T`; its phase `t/T − n ∈ [0, 1]`;
//! - the loading half is ȧ > 0, i.e. phase in [0, ½] for a = (A/2)(1 − cos 2πt/T) (solid),
//!   the unloading half phase in [½, 1] (dashed); both halves share the phase ½;
//! - profiles at phases 0, 0.1, …, 1 against the Lagrangian X, shaded dark → light by phase;
//! - time series at X = 0, 0.1, …, 1, shaded dark → light by X;
//! - the fields normalised by the scales of §3.6 ([`Scales`]): u_s/A, Δφ/Δφ^M, v_s/v_s*,
//!   v_f/v_f*, q_f/q_f*, σ'/A;
//! - phase portraits of σ'(a, t)/A against a(t)/A from rest (t = 0) to t = 20T, one shade per
//!   cycle (dark → light), the last cycle dotted black.
//!
//! Numerics: [`Quality::Full`] is `RunSettings::recommended` (the measured defaults: Chebyshev
//! degree max(48, ⌈3.5/√T⌉), BDF at rtol 1e-8, periodic to min(1e-8, 3e-6 T)) with 201 samples
//! of the last cycle. [`Quality::Quick`] uses degree max(24, ⌈2.5/√T⌉) (the piston layer has
//! width ~√T, so this keeps ≳ 2.5 points per layer width near the piston, where Chebyshev points
//! cluster), rtol 1e-6 and a periodic tolerance of 1e-5·min(1, T), whose distance to the
//! periodic state, about δ/(π² T) (`poroelastic::defaults`), is ≤ 1e-6: far below what a figure
//! shows or a claim test resolves.

use crate::model::{Axis, Colour, LineStyle, Panel, Quality, Series};
use crate::FigureError;
use mol_time::cycles::CycleStop;
use mol_time::Options;
use poroelastic::analytic::Scales;
use poroelastic::simulation::history::{run_history, HistoryResult, HistorySettings};
use poroelastic::simulation::{run, Grid, Outputs, PointFields, RunResult, RunSettings};
use poroelastic::{Parameters, StandardConstitutive};

/// One case: parameters and constitutive laws (by the model's names).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// Relaxed porosity φ0.
    pub phi0: f64,
    /// Amplitude A.
    pub amplitude: f64,
    /// Period T.
    pub period: f64,
    /// Elasticity law, e.g. `hencky`.
    pub elasticity: &'static str,
    /// Permeability law, e.g. `kozeny-carman`.
    pub permeability: &'static str,
}

impl Case {
    /// The paper's laws (Hencky, Kozeny–Carman) at φ0, A and T = `period_pi`·π.
    pub fn paper(phi0: f64, amplitude: f64, period_pi: f64) -> Self {
        Self {
            phi0,
            amplitude,
            period: period_pi * std::f64::consts::PI,
            elasticity: "hencky",
            permeability: "kozeny-carman",
        }
    }

    /// The same case with other laws.
    pub fn with_laws(mut self, elasticity: &'static str, permeability: &'static str) -> Self {
        self.elasticity = elasticity;
        self.permeability = permeability;
        self
    }

    /// `φ0 = 0.75, A = 0.2, T = 0.3π (hencky, kozeny-carman)`.
    pub fn label(&self) -> String {
        format!(
            "φ0 = {}, A = {}, T = {}π ({}, {})",
            self.phi0,
            self.amplitude,
            pi_multiple(self.period),
            self.elasticity,
            self.permeability
        )
    }

    /// The validated parameters.
    pub fn parameters(&self, figure: &'static str) -> Result<Parameters, FigureError> {
        Parameters::new(self.phi0, self.amplitude, self.period).map_err(|e| self.error(figure, e))
    }

    /// The normalising scales.
    pub fn scales(&self, figure: &'static str) -> Result<Scales, FigureError> {
        Ok(Scales::new(&self.parameters(figure)?))
    }

    fn laws(&self, figure: &'static str) -> Result<StandardConstitutive, FigureError> {
        StandardConstitutive::from_names(self.elasticity, self.permeability, self.phi0)
            .map_err(|e| self.error(figure, e))
    }

    fn error(&self, figure: &'static str, source: poroelastic::PoroError) -> FigureError {
        FigureError::Run {
            figure,
            case: self.label(),
            source: Box::new(source),
        }
    }
}

/// `0.3` for T = 0.3π (rounded to 6 significant digits).
pub fn pi_multiple(period: f64) -> String {
    let m = period / std::f64::consts::PI;
    format!("{}", (m * 1e6).round() / 1e6)
}

/// Probes X = 0, 0.1, …, 1 of the time-series panels.
pub fn probe_positions() -> Vec<f64> {
    (0..=10).map(|k| k as f64 / 10.0).collect()
}

/// The run settings of `case` at `quality`, with profiles and the given probes.
pub fn settings(
    case: &Case,
    quality: Quality,
    probes: &[f64],
    figure: &'static str,
) -> Result<RunSettings, FigureError> {
    let params = case.parameters(figure)?;
    let mut s = RunSettings::recommended(params);
    s.outputs = Outputs {
        profiles: true,
        profile_points: 101,
        probes: probes.to_vec(),
    };
    match quality {
        Quality::Full => s.samples = 201,
        Quality::Quick => {
            s.grid = Grid::Chebyshev(quick_degree(case.period));
            s.options = Options::with_tolerances(1e-6, 1e-8);
            s.stop = CycleStop::Periodic {
                tolerance: 1e-5 * case.period.min(1.0),
                max_cycles: poroelastic::defaults::DEFAULT_MAX_CYCLES,
            };
            s.outputs.profile_points = 51;
        }
    }
    Ok(s)
}

fn quick_degree(period: f64) -> usize {
    ((2.5 / period.sqrt()).ceil() as usize).max(24)
}

/// Runs `case` to the periodic regime.
pub fn periodic(
    case: &Case,
    quality: Quality,
    probes: &[f64],
    figure: &'static str,
) -> Result<RunResult, FigureError> {
    let s = settings(case, quality, probes, figure)?;
    let params = case.parameters(figure)?;
    run(case.laws(figure)?, params.loading(), &s).map_err(|e| case.error(figure, e))
}

/// Cycles of the phase portraits (t = 0 to 20T, as in the paper).
pub const PORTRAIT_CYCLES: usize = 20;

/// Runs `case` from rest for `cycles` cycles, sampled `per_cycle` times a cycle (plus t = 0,
/// which is the relaxed state σ' = 0, a = 0, added to the samples).
pub fn from_rest(
    case: &Case,
    quality: Quality,
    cycles: usize,
    figure: &'static str,
) -> Result<HistoryResult, FigureError> {
    let s = settings(case, quality, &[], figure)?;
    let per_cycle = match quality {
        Quality::Full => 200,
        Quality::Quick => 50,
    };
    let n = cycles * per_cycle;
    let times = (1..=n)
        .map(|k| k as f64 * case.period / per_cycle as f64)
        .collect();
    let hs = HistorySettings {
        formulation: s.formulation,
        grid: s.grid,
        method: s.method,
        options: s.options,
        times,
        probes: Vec::new(),
    };
    let params = case.parameters(figure)?;
    run_history(case.laws(figure)?, params.loading(), &hs).map_err(|e| case.error(figure, e))
}

/// Whether a phase of the cycle is in the loading half (ȧ ≥ 0: phase ∈ [0, ½]).
pub fn is_loading(phase: f64) -> bool {
    phase <= 0.5 + 1e-12
}

/// Splits a curve over one cycle, given with the phase of each point, into its loading part
/// (solid) and unloading part (dashed); both contain the point at phase ½.
pub fn split_halves(points: &[(f64, (f64, f64))], colour: Colour) -> Vec<Series> {
    let half = |loading: bool| -> Vec<(f64, f64)> {
        points
            .iter()
            .filter(|(phase, _)| {
                if loading {
                    is_loading(*phase)
                } else {
                    *phase >= 0.5 - 1e-12
                }
            })
            .map(|(_, p)| *p)
            .collect()
    };
    let loading = Series::line(half(true), colour);
    let unloading = Series::line(half(false), colour).styled(LineStyle::Dashed);
    vec![loading, unloading]
        .into_iter()
        .filter(|s| !s.points.is_empty())
        .collect()
}

/// A field of a point, normalised.
pub type Field = fn(&PointFields, &Scales, f64) -> f64;

/// u_s/A.
pub fn displacement(p: &PointFields, _: &Scales, amplitude: f64) -> f64 {
    p.u_s / amplitude
}
/// Δφ/Δφ^M.
pub fn porosity_change(p: &PointFields, s: &Scales, _: f64) -> f64 {
    p.dphi / s.porosity_change
}
/// v_s/v_s*.
pub fn solid_velocity(p: &PointFields, s: &Scales, _: f64) -> f64 {
    p.v_s / s.solid_velocity
}
/// v_f/v_f*.
pub fn fluid_velocity(p: &PointFields, s: &Scales, _: f64) -> f64 {
    p.v_f / s.fluid_velocity
}
/// q_f/q_f*.
pub fn fluid_flux(p: &PointFields, s: &Scales, _: f64) -> f64 {
    p.q_f / s.fluid_flux
}
/// σ'/A.
pub fn stress(p: &PointFields, _: &Scales, amplitude: f64) -> f64 {
    p.sigma / amplitude
}

/// The legend keys of the paper's line styles: loading (ȧ > 0) solid, unloading dashed.
pub fn loading_keys() -> [Series; 2] {
    [
        Series::key("loading", LineStyle::Solid),
        Series::key("unloading", LineStyle::Dashed),
    ]
}

/// Profiles of the last cycle at phases 0, 0.1, …, 1 against X, shaded by phase (a colour bar
/// of t/T − n); loading solid, unloading dashed (the profile at phase ½ is drawn solid), both
/// keyed in the legend.
pub fn profile_panel(
    title: impl Into<String>,
    y_label: &str,
    result: &RunResult,
    case: &Case,
    scales: &Scales,
    field: Field,
) -> Panel {
    let series = result
        .profiles
        .iter()
        .map(|snap| {
            let points = snap
                .points
                .iter()
                .map(|p| (p.lagrangian, field(p, scales, case.amplitude)))
                .collect();
            let s = Series::line(points, Colour::Shade(snap.t_frac));
            if is_loading(snap.t_frac) {
                s
            } else {
                s.styled(LineStyle::Dashed)
            }
        })
        .chain(loading_keys())
        .collect();
    Panel {
        title: title.into(),
        x: Axis::linear("X"),
        y: Axis::linear(y_label).with_colour_bar("t/T − n", 0.0, 1.0),
        series,
    }
}

/// Phase of each sample of the last cycle, `(t − t_start)/T`.
pub fn phases(result: &RunResult, period: f64) -> Vec<f64> {
    let t0 = result.samples.first().map_or(0.0, |s| s.t);
    result.samples.iter().map(|s| (s.t - t0) / period).collect()
}

/// Time series of the last cycle at the probes X (as passed to [`periodic`]) against the
/// phase, shaded by X (a colour bar of X); loading solid, unloading dashed, both keyed in the
/// legend.
pub fn time_series_panel(
    title: impl Into<String>,
    y_label: &str,
    result: &RunResult,
    case: &Case,
    scales: &Scales,
    probes: &[f64],
    field: Field,
) -> Panel {
    let phase = phases(result, case.period);
    let mut series = Vec::new();
    for (j, &x) in probes.iter().enumerate() {
        let points: Vec<(f64, (f64, f64))> = result
            .samples
            .iter()
            .zip(&phase)
            .map(|(s, &ph)| (ph, (ph, field(&s.probes[j], scales, case.amplitude))))
            .collect();
        series.extend(split_halves(&points, Colour::Shade(x)));
    }
    series.extend(loading_keys());
    Panel {
        title: title.into(),
        x: Axis::linear("t/T − n"),
        y: Axis::linear(y_label).with_colour_bar("X", 0.0, 1.0),
        series,
    }
}

/// Phase portrait σ'(a, t)/A against a(t)/A from rest: one shade per cycle (dark → light, a
/// colour bar of the cycle number), the last cycle dotted black.
pub fn portrait_panel(title: impl Into<String>, history: &HistoryResult, case: &Case) -> Panel {
    let per_cycle = history.samples.len() / PORTRAIT_CYCLES.max(1);
    let a = case.amplitude;
    let point = |s: &poroelastic::simulation::CycleSample| (s.a / a, s.piston.sigma / a);
    let mut series = Vec::new();
    let mut previous = (0.0, 0.0); // the relaxed state at t = 0
    for (c, chunk) in history.samples.chunks(per_cycle.max(1)).enumerate() {
        let mut points = vec![previous];
        points.extend(chunk.iter().map(point));
        previous = *points.last().unwrap_or(&previous);
        let shade = c as f64 / (PORTRAIT_CYCLES.max(2) - 1) as f64;
        series.push(Series::line(points.clone(), Colour::Shade(shade)));
        if c + 1 == PORTRAIT_CYCLES {
            series.push(
                Series::line(points, Colour::Black)
                    .styled(LineStyle::Dotted)
                    .labelled("last cycle"),
            );
        }
    }
    Panel {
        title: title.into(),
        x: Axis::linear("a/A"),
        y: Axis::linear("σ′(a, t)/A").with_colour_bar("cycle", 1.0, PORTRAIT_CYCLES.max(2) as f64),
        series,
    }
}

/// The time of the extreme of equally spaced periodic samples `values` (the last repeats the
/// first), as a phase in [0, 1): the discrete extreme refined by the parabola through it and
/// its neighbours (error O(Δ³) in the phase for a smooth series, Δ the sample spacing).
pub fn extreme_phase(values: &[f64], maximum: bool) -> f64 {
    let m = values.len().saturating_sub(1).max(1);
    let v = &values[..m];
    let sign = if maximum { 1.0 } else { -1.0 };
    let k = (0..m)
        .max_by(|&i, &j| (sign * v[i]).total_cmp(&(sign * v[j])))
        .unwrap_or(0);
    let (l, c, r) = (v[(k + m - 1) % m], v[k], v[(k + 1) % m]);
    let den = l - 2.0 * c + r;
    let shift = if den.abs() > 0.0 {
        0.5 * (l - r) / den
    } else {
        0.0
    };
    ((k as f64 + shift.clamp(-0.5, 0.5)) / m as f64).rem_euclid(1.0)
}

/// Signed phase difference `later − earlier` wrapped into [−½, ½).
pub fn phase_difference(later: f64, earlier: f64) -> f64 {
    (later - earlier + 0.5).rem_euclid(1.0) - 0.5
}

/// |min| / max of a series (the loading/unloading asymmetry of a signed quantity).
pub fn asymmetry(values: impl Iterator<Item = f64>) -> f64 {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    });
    lo.abs() / hi
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_abs_diff_eq;

    #[test]
    fn extreme_phase_of_a_shifted_cosine() {
        // cos(2π(φ − 0.3456)) sampled at 101 points: the parabola recovers the peak phase to
        // O(Δ³) ≈ 1e-6 relative to the spacing Δ = 0.01.
        let v: Vec<f64> = (0..=100)
            .map(|k| (2.0 * std::f64::consts::PI * (k as f64 / 100.0 - 0.3456)).cos())
            .collect();
        assert_abs_diff_eq!(extreme_phase(&v, true), 0.3456, epsilon = 1e-4);
        assert_abs_diff_eq!(extreme_phase(&v, false), 0.8456, epsilon = 1e-4);
        assert_abs_diff_eq!(phase_difference(0.05, 0.95), 0.1, epsilon = 1e-12);
        assert_abs_diff_eq!(phase_difference(0.35, 0.5) + 0.15, 0.0, epsilon = 1e-12);
    }
}

/// The first Fourier mode's phase of maximum of equally spaced periodic samples (the last
/// repeats the first), in [0, 1): for v ≈ v̄ + c cos 2π(φ − φ_max), φ_max.
pub fn harmonic_max_phase(values: &[f64]) -> f64 {
    let m = values.len().saturating_sub(1).max(1);
    let (mut re, mut im) = (0.0, 0.0);
    for (k, v) in values[..m].iter().enumerate() {
        let w = 2.0 * std::f64::consts::PI * k as f64 / m as f64;
        re += v * w.cos();
        im += v * w.sin();
    }
    (im.atan2(re) / (2.0 * std::f64::consts::PI)).rem_euclid(1.0)
}

/// One row of a figure whose columns are cases.
#[derive(Debug, Clone, Copy)]
pub enum Row {
    /// Profiles of a field against X (title, axis label, field).
    Profile(&'static str, &'static str, Field),
    /// Time series of a field at X = 0, 0.1, …, 1.
    TimeSeries(&'static str, &'static str, Field),
    /// The σ'(a, t) phase portrait from rest to 20T.
    Portrait,
}

/// The runs of one column.
pub struct ColumnRuns {
    /// The case.
    pub case: Case,
    /// Its periodic run (probes at X = 0, 0.1, …, 1).
    pub periodic: RunResult,
    /// Its run from rest (only if a row is a portrait).
    pub history: Option<HistoryResult>,
}

/// Runs every case (in parallel) and draws the rows: panels row by row, one column per case;
/// each panel titled `(letter) <row title>, <column title>`.
pub fn column_figure(
    cases: &[(Case, String)],
    rows: &[Row],
    quality: Quality,
    figure: &'static str,
) -> Result<(Vec<Panel>, Vec<ColumnRuns>), FigureError> {
    use rayon::prelude::*;
    let probes = probe_positions();
    let portrait = rows.iter().any(|r| matches!(r, Row::Portrait));
    let runs: Vec<ColumnRuns> = cases
        .par_iter()
        .map(|(case, _)| {
            let (p, h) = rayon::join(
                || periodic(case, quality, &probes, figure),
                || {
                    portrait
                        .then(|| from_rest(case, quality, PORTRAIT_CYCLES, figure))
                        .transpose()
                },
            );
            Ok(ColumnRuns {
                case: *case,
                periodic: p?,
                history: h?,
            })
        })
        .collect::<Result<_, FigureError>>()?;
    let mut panels = Vec::new();
    for row in rows {
        for (runs, (_, column)) in runs.iter().zip(cases) {
            let letter = (b'a' + (panels.len() % 26) as u8) as char;
            let scales = runs.case.scales(figure)?;
            let panel = match *row {
                Row::Profile(title, label, field) => profile_panel(
                    format!("({letter}) {title}, {column}"),
                    label,
                    &runs.periodic,
                    &runs.case,
                    &scales,
                    field,
                ),
                Row::TimeSeries(title, label, field) => time_series_panel(
                    format!("({letter}) {title}, {column}"),
                    label,
                    &runs.periodic,
                    &runs.case,
                    &scales,
                    &probes,
                    field,
                ),
                Row::Portrait => match &runs.history {
                    Some(h) => {
                        portrait_panel(format!("({letter}) σ'(a, t), {column}"), h, &runs.case)
                    }
                    None => continue,
                },
            };
            panels.push(panel);
        }
    }
    Ok((panels, runs))
}

/// Localisation width of the cyclic deformation: the smallest X at which the range over the
/// cycle of Δφ(X, ·) (from the profiles at phases 0, 0.1, …, 1) has fallen to 1/e of its range
/// at the piston, linearly interpolated between profile points; 1 if it never does.
pub fn localisation_width(result: &RunResult) -> f64 {
    let Some(first) = result.profiles.first() else {
        return f64::NAN;
    };
    let n = first.points.len();
    let range: Vec<f64> = (0..n)
        .map(|i| {
            let v = result.profiles.iter().map(|p| p.points[i].dphi);
            let (lo, hi) = v.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            });
            hi - lo
        })
        .collect();
    let target = range[0] / std::f64::consts::E;
    for i in 1..n {
        if range[i] <= target {
            let (x0, x1) = (first.points[i - 1].lagrangian, first.points[i].lagrangian);
            let f = (range[i - 1] - target) / (range[i - 1] - range[i]);
            return x0 + f * (x1 - x0);
        }
    }
    1.0
}

/// The measurements `dphi_asymmetry_{tag}` and `qf_asymmetry_{tag}`: the [`asymmetry`]
/// `|min| / max` of Δφ(a, t) and of q_f(a, t) over the samples of `result`.
pub fn piston_asymmetries(tag: &str, result: &RunResult) -> [crate::model::Measurement; 2] {
    let s = &result.samples;
    [
        measurement(
            format!("dphi_asymmetry_{tag}"),
            asymmetry(s.iter().map(|s| s.piston.dphi)),
            "|min| / max of Δφ(a,t)",
        ),
        measurement(
            format!("qf_asymmetry_{tag}"),
            asymmetry(s.iter().map(|s| s.piston.q_f)),
            "|min| / max of q_f(a,t)",
        ),
    ]
}

/// A measurement.
pub fn measurement(
    name: impl Into<String>,
    value: f64,
    description: impl Into<String>,
) -> crate::model::Measurement {
    crate::model::Measurement {
        name: name.into(),
        value,
        description: description.into(),
    }
}

/// Area of the periodic σ'(a)–a loop over A², −∮ σ' da / A² (the piston work per cycle).
pub fn loop_area(result: &RunResult, amplitude: f64) -> f64 {
    result.energy.work_per_cycle / (amplitude * amplitude)
}
