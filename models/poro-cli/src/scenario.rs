//! A scenario: everything one `poro run` needs, read from TOML and/or command-line options
//! (options override the file), validated before anything is written.
//!
//! ```toml
//! phi0 = 0.75              # relaxed porosity, in (0, 1)
//! amplitude = 0.2          # A, in (0, phi0)
//! period = "0.3pi"         # T > 0; a number or a multiple of pi
//! elasticity = "hencky"    # linear | hencky | neo-hookean | log-neo-hookean
//! permeability = "kozeny-carman"  # kozeny-carman | power-law | constant
//! formulation = "eulerian" # eulerian | lagrangian | linearised
//! discretisation = "chebyshev"    # chebyshev | finite-volume
//! n = 48                   # Chebyshev degree (default max(48, ⌈3.5/√T⌉)); FV cells (default
//!                          # ≥ 400 from φ0, A and T: poroelastic::defaults::default_finite_volume_grid)
//! integrator = "bdf"       # bdf | radau5 | sdirk
//! rtol = 1e-8
//! atol = 1e-10
//! cycles = 0               # 0: until periodic (cycle-to-cycle RMS < periodic_tol); else exactly
//! samples = 101            # rows of cycle.csv
//! probes = [0.25, 0.5]     # X of the time series in probes.csv (optional)
//! periodic = "auto"        # transient | shooting | auto (shooting when the transient is long)
//! ```

use crate::period::parse_pi_number;
use poroelastic::simulation::PERIODIC_METHOD_NAMES;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A number that may be written as a multiple of π in TOML (`period = "0.3pi"`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PiNumber {
    /// A plain number.
    Number(f64),
    /// A string such as `"0.3pi"`.
    Text(String),
}

/// Raw scenario as read from TOML; every field optional.
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    pub phi0: Option<f64>,
    pub amplitude: Option<f64>,
    pub period: Option<PiNumber>,
    pub elasticity: Option<String>,
    pub permeability: Option<String>,
    pub formulation: Option<String>,
    pub discretisation: Option<String>,
    pub n: Option<usize>,
    pub integrator: Option<String>,
    pub rtol: Option<f64>,
    pub atol: Option<f64>,
    pub cycles: Option<usize>,
    pub samples: Option<usize>,
    pub periodic_tol: Option<f64>,
    pub max_cycles: Option<usize>,
    pub probes: Option<Vec<f64>>,
    pub periodic: Option<String>,
}

/// Bad input: names the parameter, its value and the allowed range.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ScenarioError {
    #[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        name: &'static str,
        value: String,
        allowed: String,
    },
    #[error("scenario file {path}: {reason}")]
    File { path: String, reason: String },
}

/// Allowed names of each choice, in kebab-case.
pub const ELASTICITY_NAMES: [&str; 4] = ["linear", "hencky", "neo-hookean", "log-neo-hookean"];
/// Allowed permeability laws.
pub const PERMEABILITY_NAMES: [&str; 3] = ["kozeny-carman", "power-law", "constant"];
/// Allowed formulations.
pub const FORMULATION_NAMES: [&str; 3] = ["eulerian", "lagrangian", "linearised"];
/// Allowed discretisations.
pub const DISCRETISATION_NAMES: [&str; 2] = ["chebyshev", "finite-volume"];
/// Allowed integrators.
pub const INTEGRATOR_NAMES: [&str; 3] = ["bdf", "radau5", "sdirk"];

pub use poroelastic::defaults::{
    default_chebyshev_degree, default_finite_volume_grid, default_periodic_tolerance,
    DEFAULT_CHEBYSHEV_DEGREE, MAX_N,
};
/// Accepted periods: beyond this range the loading is static or faster than any material
/// response resolvable in double precision.
pub const MIN_PERIOD: f64 = 1e-8;
/// See [`MIN_PERIOD`].
pub const MAX_PERIOD: f64 = 1e8;
/// Fewest samples per cycle: the periodic trapezoidal rule of the energy balance needs ≥ 2
/// distinct phases besides the repeated end.
pub const MIN_SAMPLES: usize = 3;
/// Most samples per cycle.
pub const MAX_SAMPLES: usize = 100_000;
/// Bound on samples × unknowns (two cycles of samples are kept in memory: 8e7 values, 640 MB).
pub const MAX_STORED_VALUES: usize = 40_000_000;

/// A validated scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scenario {
    pub phi0: f64,
    pub amplitude: f64,
    pub period: f64,
    pub elasticity: String,
    pub permeability: String,
    pub formulation: String,
    pub discretisation: String,
    pub n: usize,
    pub integrator: String,
    pub rtol: f64,
    pub atol: f64,
    /// 0: integrate until periodic; otherwise exactly this many cycles.
    pub cycles: usize,
    pub samples: usize,
    /// Cycle-to-cycle RMS relative difference of φ that counts as periodic.
    pub periodic_tol: f64,
    /// Cycle budget when integrating until periodic.
    pub max_cycles: usize,
    /// Lagrangian coordinates of the time series in `probes.csv` (none by default).
    pub probes: Vec<f64>,
    /// How the periodic regime is reached: `transient`, `shooting` or `auto` (the default:
    /// shooting when the transient is estimated to last more than 10 cycles, so the paper's
    /// cases with T ≳ 0.2π run exactly as before and fast loading is ~20–200× cheaper).
    pub periodic: String,
    /// Whether `n` is the default (not given): only then may a finite-volume grid be refined
    /// after the run (`crate::refine`).
    #[serde(skip)]
    pub n_default: bool,
}

impl Default for Scenario {
    /// The paper's figure-2 case.
    fn default() -> Self {
        Self {
            phi0: 0.75,
            amplitude: 0.2,
            period: 0.3 * std::f64::consts::PI,
            elasticity: "hencky".into(),
            permeability: "kozeny-carman".into(),
            formulation: "eulerian".into(),
            discretisation: "chebyshev".into(),
            n: DEFAULT_CHEBYSHEV_DEGREE,
            integrator: "bdf".into(),
            rtol: 1e-8,
            atol: 1e-10,
            cycles: 0,
            samples: 101,
            periodic_tol: 1e-8,
            max_cycles: 10_000,
            probes: Vec::new(),
            periodic: "auto".into(),
            n_default: true,
        }
    }
}

fn out_of_range(name: &'static str, value: impl ToString, allowed: impl ToString) -> ScenarioError {
    ScenarioError::OutOfRange {
        name,
        value: value.to_string(),
        allowed: allowed.to_string(),
    }
}

fn choose(name: &'static str, value: String, allowed: &[&str]) -> Result<String, ScenarioError> {
    if allowed.contains(&value.as_str()) {
        Ok(value)
    } else {
        Err(out_of_range(
            name,
            value,
            format!("one of {}", allowed.join(", ")),
        ))
    }
}

impl ScenarioFile {
    /// Parses TOML text.
    pub fn from_toml(path: &str, text: &str) -> Result<Self, ScenarioError> {
        toml::from_str(text).map_err(|e| ScenarioError::File {
            path: path.to_string(),
            reason: e.message().to_string(),
        })
    }

    /// Fields of `other` that are set override those of `self`.
    pub fn overridden_by(self, other: ScenarioFile) -> ScenarioFile {
        ScenarioFile {
            phi0: other.phi0.or(self.phi0),
            amplitude: other.amplitude.or(self.amplitude),
            period: other.period.or(self.period),
            elasticity: other.elasticity.or(self.elasticity),
            permeability: other.permeability.or(self.permeability),
            formulation: other.formulation.or(self.formulation),
            discretisation: other.discretisation.or(self.discretisation),
            n: other.n.or(self.n),
            integrator: other.integrator.or(self.integrator),
            rtol: other.rtol.or(self.rtol),
            atol: other.atol.or(self.atol),
            cycles: other.cycles.or(self.cycles),
            samples: other.samples.or(self.samples),
            periodic_tol: other.periodic_tol.or(self.periodic_tol),
            max_cycles: other.max_cycles.or(self.max_cycles),
            probes: other.probes.or(self.probes),
            periodic: other.periodic.or(self.periodic),
        }
    }

    /// Fills the unset fields from the default scenario and validates every value.
    pub fn resolve(self) -> Result<Scenario, ScenarioError> {
        let d = Scenario::default();
        let phi0 = self.phi0.unwrap_or(d.phi0);
        if !(phi0 > 0.0 && phi0 < 1.0) {
            return Err(out_of_range("phi0", phi0, "(0, 1)"));
        }
        let amplitude = self.amplitude.unwrap_or(d.amplitude);
        if !(amplitude > 0.0 && amplitude < phi0) {
            return Err(out_of_range(
                "amplitude",
                amplitude,
                format!("(0, phi0 = {phi0}): A >= phi0 closes the pores"),
            ));
        }
        let period = match self.period {
            None => d.period,
            Some(PiNumber::Number(x)) => x,
            Some(PiNumber::Text(s)) => parse_pi_number(&s).ok_or_else(|| {
                out_of_range(
                    "period",
                    &s,
                    "a positive number or a multiple of pi such as 0.3pi",
                )
            })?,
        };
        if !(MIN_PERIOD..=MAX_PERIOD).contains(&period) {
            return Err(out_of_range(
                "period",
                period,
                format!("[{MIN_PERIOD:e}, {MAX_PERIOD:e}] (dimensionless, T_pe units)"),
            ));
        }
        let discretisation = choose(
            "discretisation",
            self.discretisation.unwrap_or(d.discretisation),
            &DISCRETISATION_NAMES,
        )?;
        let n_min = if discretisation == "chebyshev" { 4 } else { 8 };
        let n = self.n.unwrap_or_else(|| {
            if discretisation == "chebyshev" {
                default_chebyshev_degree(period)
            } else {
                default_finite_volume_grid(None, phi0, amplitude, period).resolution()
            }
        });
        if !(n_min..=MAX_N).contains(&n) {
            return Err(out_of_range(
                "n",
                n,
                format!("[{n_min}, {MAX_N}] for {discretisation}"),
            ));
        }
        let rtol = self.rtol.unwrap_or(d.rtol);
        if !(rtol > 0.0 && rtol < 1.0) {
            return Err(out_of_range("rtol", rtol, "(0, 1)"));
        }
        let atol = self.atol.unwrap_or(d.atol);
        if !(atol > 0.0 && atol < 1.0) {
            return Err(out_of_range("atol", atol, "(0, 1)"));
        }
        let samples = self.samples.unwrap_or(d.samples);
        if !(MIN_SAMPLES..=MAX_SAMPLES).contains(&samples) {
            return Err(out_of_range(
                "samples",
                samples,
                format!("[{MIN_SAMPLES}, {MAX_SAMPLES}] (3 or more for the energy balance)"),
            ));
        }
        if samples * (n + 1) > MAX_STORED_VALUES {
            return Err(out_of_range(
                "samples",
                samples,
                format!(
                    "at most {} with n = {n} (two cycles of samples are stored)",
                    MAX_STORED_VALUES / (n + 1)
                ),
            ));
        }
        let periodic_tol = self
            .periodic_tol
            .unwrap_or_else(|| default_periodic_tolerance(rtol, period));
        if !(periodic_tol > 0.0 && periodic_tol < 1.0) {
            return Err(out_of_range("periodic_tol", periodic_tol, "(0, 1)"));
        }
        let max_cycles = self.max_cycles.unwrap_or(d.max_cycles);
        if max_cycles == 0 {
            return Err(out_of_range("max_cycles", 0, "[1, inf)"));
        }
        let probes = self.probes.unwrap_or_default();
        if let Some(bad) = probes.iter().find(|x| !(0.0..=1.0).contains(*x)) {
            return Err(out_of_range(
                "probes",
                bad,
                "[0, 1] (Lagrangian coordinates X)",
            ));
        }
        let periodic = choose(
            "periodic",
            self.periodic.unwrap_or(d.periodic),
            &PERIODIC_METHOD_NAMES,
        )?;
        Ok(Scenario {
            n_default: self.n.is_none(),
            periodic,
            probes,
            phi0,
            amplitude,
            period,
            elasticity: choose(
                "elasticity",
                self.elasticity.unwrap_or(d.elasticity),
                &ELASTICITY_NAMES,
            )?,
            permeability: choose(
                "permeability",
                self.permeability.unwrap_or(d.permeability),
                &PERMEABILITY_NAMES,
            )?,
            formulation: choose(
                "formulation",
                self.formulation.unwrap_or(d.formulation),
                &FORMULATION_NAMES,
            )?,
            discretisation,
            n,
            integrator: choose(
                "integrator",
                self.integrator.unwrap_or(d.integrator),
                &INTEGRATOR_NAMES,
            )?,
            rtol,
            atol,
            cycles: self.cycles.unwrap_or(d.cycles),
            samples,
            periodic_tol,
            max_cycles,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_with_pi_period_resolves() {
        let f =
            ScenarioFile::from_toml("s.toml", "phi0 = 0.5\namplitude = 0.1\nperiod = \"2pi\"\n")
                .unwrap();
        let s = f.resolve().unwrap();
        assert_eq!(s.phi0, 0.5);
        assert!((s.period - 2.0 * std::f64::consts::PI).abs() < 1e-15);
        assert_eq!(s.elasticity, "hencky");
    }

    #[test]
    fn each_bad_value_names_its_parameter() {
        let cases: [(&str, &str); 8] = [
            ("phi0 = 1.5", "phi0"),
            ("amplitude = 0.8", "amplitude"),
            ("period = -1.0", "period"),
            ("period = \"xpi\"", "period"),
            ("elasticity = \"rubber\"", "elasticity"),
            ("n = 2", "n"),
            ("rtol = 0.0", "rtol"),
            ("integrator = \"euler\"", "integrator"),
        ];
        for (text, name) in cases {
            let err = ScenarioFile::from_toml("s.toml", text)
                .unwrap()
                .resolve()
                .unwrap_err();
            let message = err.to_string();
            assert!(message.contains(&format!("`{name}`")), "{text}: {message}");
        }
        assert!(ScenarioFile::from_toml("s.toml", "phi0 = ").is_err());
        assert!(ScenarioFile::from_toml("s.toml", "colour = 3").is_err());
    }

    #[test]
    fn defaults_follow_the_measured_rules() {
        // T = 0.3π: degree 48, periodic tolerance rtol; T = 0.001π: ⌈3.5/√(0.00314)⌉ = 63 and
        // 3e-6·T = 9.4e-9 < 1e-8.
        let slow = ScenarioFile::default().resolve().unwrap();
        assert_eq!((slow.n, slow.periodic_tol), (48, 1e-8));
        let fast = ScenarioFile::from_toml("s.toml", "period = \"0.001pi\"\namplitude = 0.02")
            .unwrap()
            .resolve()
            .unwrap();
        assert_eq!(fast.n, 63);
        assert!((fast.periodic_tol - 3e-6 * 0.001 * std::f64::consts::PI).abs() < 1e-20);
        // Finite volumes at the figure-2 case: the estimate 1.5 (1/400)²/(0.3π) · (1/3) ·
        // 0.2/√0.3 = 1.21e-6 misses 1e-6, so 500 cells (`defaults::default_finite_volume_grid`);
        // at T = 100π, 400 (the smallest default).
        let fv = ScenarioFile::from_toml("s.toml", "discretisation = \"finite-volume\"")
            .unwrap()
            .resolve()
            .unwrap();
        assert_eq!((fv.n, fv.n_default), (500, true));
        let slow_fv = ScenarioFile::from_toml(
            "s.toml",
            "discretisation = \"finite-volume\"\nperiod = \"100pi\"",
        )
        .unwrap()
        .resolve()
        .unwrap();
        assert_eq!(slow_fv.n, 400);
        let given = ScenarioFile::from_toml("s.toml", "discretisation = \"finite-volume\"\nn = 64")
            .unwrap()
            .resolve()
            .unwrap();
        assert_eq!((given.n, given.n_default), (64, false));
    }

    #[test]
    fn options_override_the_file() {
        let file = ScenarioFile::from_toml("s.toml", "phi0 = 0.5\nn = 30").unwrap();
        let cli = ScenarioFile {
            n: Some(64),
            ..ScenarioFile::default()
        };
        let s = file.overridden_by(cli).resolve().unwrap();
        assert_eq!((s.phi0, s.n), (0.5, 64));
    }
}
