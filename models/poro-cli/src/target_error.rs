//! `poro run --target-error E`: the cheapest configuration measured to reach a requested
//! accuracy.
//!
//! The data are a measured table, not a model of the error: `data/front.csv`, written by the
//! work-precision harness (`cargo run --release -p mol-benches --bin poro-work-precision --
//! --out DIR --write-front models/poro-cli/data/front.csv`, see `docs/benchmarks.md` §6), holds
//! for each measured case (φ0, A, T) the Pareto front of the configurations `poro run` can
//! express (integrator `bdf`, `radau5` or `sdirk`; `chebyshev` or `finite-volume`; N; rtol;
//! atol), each with its RMS relative error of φ(a, t) over the 10th cycle from rest against a
//! reference accurate to ~1e-13, and its median time.
//!
//! The rule:
//! 1. the nearest measured case to the scenario, by the distance
//!    `(ln T − ln T_c)² + (ln A − ln A_c)²` (T spans decades; ties go to the first case);
//! 2. among its front points, those matching the options given explicitly on the command line
//!    (`--discretisation`, `--integrator`, `--n`);
//! 3. the fastest of them with measured RMS error ≤ E. If none reaches E, the run is refused
//!    (exit 2) with the best measured error.
//!
//! The picked discretisation, N, integrator, rtol and atol replace the scenario's (also those of
//! a scenario file); options given on the command line override the picked ones. When the
//! periodic tolerance was the default for the old rtol, it is recomputed for the picked rtol
//! (`min(rtol, 3e-6·T)`). The error is that of the measured case: for another φ0, A, T, or
//! laws other than Hencky × Kozeny–Carman, it is an estimate, which the printed line says; the
//! pick is therefore only the first guess of `crate::error_estimate`, which estimates the
//! achieved error a posteriori and refines until it is at most E.

use crate::console::Console;
use crate::error::CliError;
use crate::scenario::choice::deserialize_optional;
use crate::scenario::{Discretisation, Integrator, Scenario, ScenarioFile};
use poroelastic::defaults::default_periodic_tolerance;
use serde::Deserialize;

/// The measured fronts (see the module documentation).
pub const FRONT_CSV: &str = include_str!("../data/front.csv");

/// One measured front point: a row of [`FRONT_CSV`] (columns
/// `case,phi0,amplitude,period,integrator,discretisation,n,rtol,atol,error_rms,error_max,seconds_median`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct FrontPoint {
    /// Case name.
    pub case: String,
    /// φ0 of the case.
    pub phi0: f64,
    /// A of the case.
    pub amplitude: f64,
    /// T of the case.
    pub period: f64,
    /// `poro run` integrator.
    #[serde(deserialize_with = "required")]
    pub integrator: Integrator,
    /// `chebyshev` or `finite-volume`.
    #[serde(deserialize_with = "required")]
    pub discretisation: Discretisation,
    /// Resolution.
    pub n: usize,
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Measured RMS relative error of φ(a, t).
    pub error_rms: f64,
    /// Measured maximum relative error of φ(a, t).
    pub error_max: f64,
    /// Median time of 10 cycles, seconds.
    #[serde(rename = "seconds_median")]
    pub seconds: f64,
}

/// A named choice that must be present.
fn required<'de, D, T>(deserializer: D) -> Result<T, D::Error>
where
    D: serde::Deserializer<'de>,
    T: crate::scenario::Choice,
{
    deserialize_optional(deserializer)?
        .ok_or_else(|| serde::de::Error::custom("a name is required"))
}

/// Parses a front file (a header line, then one row per point; columns named as in
/// [`FrontPoint`]).
pub fn parse_front(text: &str) -> Result<Vec<FrontPoint>, CliError> {
    csv::Reader::from_reader(text.as_bytes())
        .deserialize()
        .collect::<Result<Vec<FrontPoint>, _>>()
        .map_err(CliError::FrontTable)
}

/// The constraints of explicitly given options.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Constraints {
    /// `--discretisation`.
    pub discretisation: Option<Discretisation>,
    /// `--integrator`.
    pub integrator: Option<Integrator>,
    /// `--n`.
    pub n: Option<usize>,
}

impl Constraints {
    fn admits(&self, p: &FrontPoint) -> bool {
        self.discretisation.is_none_or(|d| d == p.discretisation)
            && self.integrator.is_none_or(|i| i == p.integrator)
            && self.n.is_none_or(|n| n == p.n)
    }
}

/// The nearest measured case's name to (A, T) (see the module documentation).
pub fn nearest_case(front: &[FrontPoint], amplitude: f64, period: f64) -> Option<&str> {
    let distance = |p: &FrontPoint| {
        (period.ln() - p.period.ln()).powi(2) + (amplitude.ln() - p.amplitude.ln()).powi(2)
    };
    front
        .iter()
        .fold(None::<(&FrontPoint, f64)>, |best, p| {
            let d = distance(p);
            match best {
                Some((_, bd)) if bd <= d => best,
                _ => Some((p, d)),
            }
        })
        .map(|(p, _)| p.case.as_str())
}

/// The cheapest admissible point of the nearest case with `error_rms ≤ target`.
pub fn pick<'a>(
    front: &'a [FrontPoint],
    target: f64,
    amplitude: f64,
    period: f64,
    constraints: &Constraints,
) -> Result<&'a FrontPoint, CliError> {
    if !(target > 0.0 && target < 1.0) {
        return Err(CliError::out_of_range("target-error", target, "(0, 1)"));
    }
    let case = nearest_case(front, amplitude, period).ok_or(CliError::EmptyFront)?;
    let candidates: Vec<&FrontPoint> = front
        .iter()
        .filter(|p| p.case == case && constraints.admits(p))
        .collect();
    candidates
        .iter()
        .filter(|p| p.error_rms <= target)
        .min_by(|a, b| a.seconds.total_cmp(&b.seconds))
        .copied()
        .ok_or_else(|| {
            let best = candidates
                .iter()
                .map(|p| p.error_rms)
                .fold(f64::INFINITY, f64::min);
            CliError::TargetUnreachable {
                target,
                case: case.to_string(),
                best,
            }
        })
}

/// Applies `--target-error target` to the resolved `scenario`: picks (see the module
/// documentation), tells `console` the choice, and returns the scenario with the picked
/// numerics where the options given explicitly (`cli`: the command line's, as a partial
/// scenario) did not set them.
pub fn apply(
    target: f64,
    scenario: &Scenario,
    cli: &ScenarioFile,
    console: &dyn Console,
) -> Result<Scenario, CliError> {
    let front = parse_front(FRONT_CSV)?;
    let constraints = Constraints {
        discretisation: cli.discretisation,
        integrator: cli.integrator,
        n: cli.n,
    };
    let p = pick(
        &front,
        target,
        scenario.amplitude,
        scenario.period,
        &constraints,
    )?;
    let mut s = scenario.clone();
    let default_periodic = default_periodic_tolerance(s.rtol, s.period);
    s.discretisation = p.discretisation;
    s.n = p.n;
    s.n_default = false;
    s.integrator = p.integrator;
    if cli.rtol.is_none() {
        s.rtol = p.rtol;
    }
    if cli.atol.is_none() {
        s.atol = p.atol;
    }
    if s.periodic_tol == default_periodic {
        s.periodic_tol = default_periodic_tolerance(s.rtol, s.period);
    }
    let exact = (p.phi0, p.amplitude, p.period) == (s.phi0, s.amplitude, s.period);
    say!(
        console,
        "poro: --target-error {target:e}: picked {} n = {}, {}, rtol {:e}, atol {:e} (measured \
         on case `{}`, φ0 = {}, A = {}, T = {:.4}: RMS error {:.2e}, max {:.2e}, {:.1} ms for 10 \
         cycles{}); options given on the command line override it",
        p.discretisation,
        p.n,
        p.integrator,
        p.rtol,
        p.atol,
        p.case,
        p.phi0,
        p.amplitude,
        p.period,
        p.error_rms,
        p.error_max,
        p.seconds * 1e3,
        if exact {
            ""
        } else {
            "; nearest measured case, so the error here is an estimate"
        }
    );
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    const CHEBYSHEV: Discretisation = Discretisation::Chebyshev;
    const FV: Discretisation = Discretisation::FiniteVolume;

    fn point(
        case: &str,
        a: f64,
        t: f64,
        disc: Discretisation,
        n: usize,
        err: f64,
        secs: f64,
    ) -> FrontPoint {
        FrontPoint {
            case: case.into(),
            phi0: 0.75,
            amplitude: a,
            period: t,
            integrator: Integrator::Bdf,
            discretisation: disc,
            n,
            rtol: 1e-6,
            atol: 1e-8,
            error_rms: err,
            error_max: 2.0 * err,
            seconds: secs,
        }
    }

    fn table() -> Vec<FrontPoint> {
        vec![
            point("fig", 0.2, 0.94, CHEBYSHEV, 16, 1e-5, 0.006),
            point("fig", 0.2, 0.94, CHEBYSHEV, 16, 1e-8, 0.009),
            point("fig", 0.2, 0.94, FV, 400, 2e-7, 0.04),
            point("slow", 0.1, 31.4, CHEBYSHEV, 16, 1e-9, 0.02),
        ]
    }

    #[test]
    fn the_shipped_table_parses_and_every_case_has_points() {
        let front = parse_front(FRONT_CSV).unwrap();
        assert!(!front.is_empty());
        assert!(front.iter().all(|p| p.error_rms > 0.0 && p.seconds > 0.0));
        assert!(front.iter().any(|p| p.case == "figure2"));
    }

    #[test]
    fn the_cheapest_point_within_the_target_of_the_nearest_case_is_picked() {
        let front = table();
        let none = Constraints::default();
        // T = 1.0 is nearest to 0.94 in log distance; 1e-6 needs the 1e-8 point (9 ms).
        let p = pick(&front, 1e-6, 0.2, 1.0, &none).unwrap();
        assert_eq!((p.case.as_str(), p.seconds), ("fig", 0.009));
        // T = 20 is nearer 31.4 than 0.94: the slow case.
        assert_eq!(nearest_case(&front, 0.15, 20.0), Some("slow"));
        // A constraint restricts the choice.
        let fv = Constraints {
            discretisation: Some(FV),
            ..Constraints::default()
        };
        assert_eq!(pick(&front, 1e-6, 0.2, 1.0, &fv).unwrap().n, 400);
        // Below the best measured error: refused, naming the best.
        let err = pick(&front, 1e-7, 0.2, 1.0, &fv).unwrap_err().to_string();
        assert!(err.contains("2.00e-7"), "{err}");
        assert!(pick(&front, 0.0, 0.2, 1.0, &none).is_err());
    }
}
