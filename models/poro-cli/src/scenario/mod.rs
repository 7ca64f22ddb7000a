//! A scenario: everything one `poro run` needs, read from TOML and/or command-line options
//! (options override the file), validated before anything is written. It is the first step
//! of the data flow parse → scenario → plan (`crate::plan`) → run (`crate::run`) → write
//! (`crate::output`).
//!
//! [`ScenarioFile`] is the raw form (every key optional; its fields are the scenario keys,
//! [`keys`]); [`ScenarioFile::resolve`] fills in the defaults and validates every value into a
//! [`Scenario`]. Named choices are typed ([`choice`]) and read in any case.
//!
//! ```toml
//! phi0 = 0.75              # relaxed porosity, in (0, 1)
//! amplitude = 0.2          # A: peak compression of a(t) = (A/2)(1 − cos 2πt/T), in (0, phi0)
//! period = "0.3pi"         # T > 0; a number or a multiple of pi
//! elasticity = "hencky"    # linear | hencky | neo-hookean | log-neo-hookean | holmes-mow
//!                          # (any case), with parameters: "neo-hookean:lambda_over_g=0.515"
//! permeability = "kozeny-carman"  # kozeny-carman | power-law | constant | holmes-mow,
//!                          # with parameters: "power-law:n=3", "holmes-mow:kappa=1,m=4"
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
//! ramp_cycles = 0          # the amplitude grows smoothly from 0 to A over this many cycles
//! control = "displacement" # displacement | stress (amplitude and offset are then loads)
//! waveform = "sine"        # sine | step | ramp-hold | table
//! # ramp_time = 0.5        # ramp-hold: the linear ramp's duration
//! # table = "load.csv"     # table: rows t,value, interpolated by a monotone cubic
//! offset = 0.0             # static pre-load at equilibrium before the waveform starts
//! # t_end = 5.0            # end of a history run (default: until equilibrium)
//! history = false          # also write history.csv for a periodic run
//! outputs = ["cycle", "profiles", "plots"]  # what to write: cycle | profiles | history |
//!                          # plots (default; a history run: history, plots)
//! drainage = "piston"      # piston | wall | both: which ends of the layer are permeable
//! ```
//!
//! A scenario may be dimensional ([`si`]): `thickness`, `aggregate_modulus` and
//! `hydraulic_permeability` (or `intrinsic_permeability` with `viscosity`), numbers in SI base
//! units or strings with a unit, and then `displacement` (m) instead of `amplitude` and
//! `frequency` (Hz) (or `"10s"`, the period) instead of `period`:
//!
//! ```toml
//! phi0 = 0.8
//! thickness = "2mm"
//! aggregate_modulus = "0.5MPa"
//! hydraulic_permeability = "1e-15m^4/Ns"
//! displacement = "0.3mm"
//! frequency = "0.1Hz"
//! ```
//! The protocol keys are validated together ([`protocol`]). A layered material is given by
//! `[[layer]]` tables ([`layers`]).

pub mod choice;
pub mod error;
pub mod keys;
pub mod laws;
pub mod layers;
pub mod options;
pub mod outputs;
pub mod pi_number;
pub mod protocol;
pub mod si;
pub mod toml_text;

pub use choice::{Choice, Discretisation, Integrator};
pub use error::ScenarioError;
pub use laws::Laws;
pub use layers::{LayerChoice, LayerKeys};
pub use options::ScenarioArgs;
pub use outputs::{OutputName, OutputSet};
pub use pi_number::{parse_pi_number, PiNumber};
pub use protocol::ProtocolChoice;

use choice::deserialize_optional;
use laws::deserialize_optional_law;
use outputs::deserialize_optional_outputs;
use poroelastic::simulation::{Drainage, Formulation, PeriodicMethod};
use poroelastic::{Control, ElasticitySpec, PermeabilitySpec, WaveformKind};
use serde::{Deserialize, Serialize};
use si::{SiKeys, SiScenario, SiValue};
use std::path::Path;

pub use poroelastic::defaults::{
    default_chebyshev_degree, default_finite_volume_grid, default_periodic_tolerance,
    DEFAULT_CHEBYSHEV_DEGREE, MAX_N,
};

/// Raw scenario as read from TOML or the command line; every field optional. Its fields are
/// the scenario keys ([`keys::scenario_keys`]).
#[derive(Debug, Clone, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Relaxed porosity φ0.
    pub phi0: Option<f64>,
    /// Peak compression A of the piston, a(t) = (A/2)(1 − cos 2πt/T).
    pub amplitude: Option<f64>,
    /// Loading period T (a number or a multiple of π).
    pub period: Option<PiNumber>,
    /// Elasticity law, with its parameters (`neo-hookean:lambda_over_g=0.515`).
    #[serde(default, deserialize_with = "deserialize_optional_law")]
    pub elasticity: Option<ElasticitySpec>,
    /// Permeability law, with its parameters (`power-law:n=3`).
    #[serde(default, deserialize_with = "deserialize_optional_law")]
    pub permeability: Option<PermeabilitySpec>,
    /// Formulation.
    #[serde(default, deserialize_with = "deserialize_optional")]
    pub formulation: Option<Formulation>,
    /// Spatial discretisation.
    #[serde(default, deserialize_with = "deserialize_optional")]
    pub discretisation: Option<Discretisation>,
    /// Chebyshev degree or number of cells.
    pub n: Option<usize>,
    /// Time integrator.
    #[serde(default, deserialize_with = "deserialize_optional")]
    pub integrator: Option<Integrator>,
    /// Relative tolerance.
    pub rtol: Option<f64>,
    /// Absolute tolerance.
    pub atol: Option<f64>,
    /// Cycles (0: until periodic).
    pub cycles: Option<usize>,
    /// Samples of the last cycle.
    pub samples: Option<usize>,
    /// Cycle-to-cycle RMS relative difference that counts as periodic.
    pub periodic_tol: Option<f64>,
    /// Cycle budget when integrating until periodic.
    pub max_cycles: Option<usize>,
    /// Lagrangian coordinates of the time series in `probes.csv`.
    pub probes: Option<Vec<f64>>,
    /// How the periodic regime is reached.
    #[serde(default, deserialize_with = "deserialize_optional")]
    pub periodic: Option<PeriodicMethod>,
    /// Cycles over which the amplitude grows smoothly from 0 to A before the run proper.
    pub ramp_cycles: Option<usize>,
    /// Relaxed thickness L (m) of a dimensional scenario ([`si`]).
    pub thickness: Option<SiValue>,
    /// Aggregate (oedometric) modulus H_A = M (Pa) of a dimensional scenario.
    pub aggregate_modulus: Option<SiValue>,
    /// Hydraulic permeability k0/μ [m⁴/(N·s)] of a dimensional scenario.
    pub hydraulic_permeability: Option<SiValue>,
    /// Intrinsic permeability k0 (m²) of a dimensional scenario (with `viscosity`).
    pub intrinsic_permeability: Option<SiValue>,
    /// Fluid viscosity μ [Pa·s] with `intrinsic_permeability` (default water, 1e-3).
    pub viscosity: Option<SiValue>,
    /// Peak piston compression (m) of a dimensional scenario (instead of `amplitude`).
    pub displacement: Option<SiValue>,
    /// Loading frequency (Hz), or the period as a time (`"10s"`), of a dimensional scenario
    /// (instead of `period`).
    pub frequency: Option<SiValue>,
    /// What the piston prescribes: its position or the load on it.
    #[serde(default, deserialize_with = "deserialize_optional")]
    pub control: Option<Control>,
    /// The waveform of the loading.
    #[serde(default, deserialize_with = "deserialize_optional")]
    pub waveform: Option<WaveformKind>,
    /// The ramp time of a ramp-hold.
    pub ramp_time: Option<f64>,
    /// The table file of a table waveform.
    pub table: Option<String>,
    /// The static pre-load at equilibrium before the waveform starts.
    pub offset: Option<f64>,
    /// The end time of a history run.
    pub t_end: Option<f64>,
    /// Whether a periodic run also writes `history.csv`.
    pub history: Option<bool>,
    /// The outputs asked for ([`outputs`]): `cycle`, `profiles`, `history`, `plots`.
    #[serde(default, deserialize_with = "deserialize_optional_outputs")]
    pub outputs: Option<Vec<OutputName>>,
    /// Which ends of the layer drain.
    #[serde(default, deserialize_with = "deserialize_optional")]
    pub drainage: Option<Drainage>,
    /// The `[[layer]]` tables of a layered material ([`layers`]).
    pub layer: Option<Vec<LayerKeys>>,
}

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
/// Most ramp cycles: far more than the transient of the slowest mode needs at any accepted
/// period (the amplitude then grows by less than 1e-4 per cycle).
pub const MAX_RAMP_CYCLES: usize = 100_000;
/// Bound on samples × unknowns (two cycles of samples are kept in memory: 8e7 values, 640 MB).
pub const MAX_STORED_VALUES: usize = 40_000_000;

/// A validated scenario (serialised as the `parameters` of `summary.json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Scenario {
    /// Relaxed porosity φ0 ∈ (0, 1).
    pub phi0: f64,
    /// Peak compression A ∈ (0, φ0) of a(t) = (A/2)(1 − cos 2πt/T) (mean A/2).
    pub amplitude: f64,
    /// Loading period T ∈ [[`MIN_PERIOD`], [`MAX_PERIOD`]].
    pub period: f64,
    /// The elasticity and permeability laws with their parameters (serialised as the keys
    /// `elasticity`, `permeability`, `elasticity_parameters`, `permeability_parameters`).
    #[serde(flatten)]
    pub laws: Laws,
    /// Formulation.
    #[serde(serialize_with = "choice::serialize")]
    pub formulation: Formulation,
    /// Which ends of the layer drain: `piston` (the paper's), `wall` or `both`.
    #[serde(serialize_with = "choice::serialize")]
    pub drainage: Drainage,
    /// Spatial discretisation.
    #[serde(serialize_with = "choice::serialize")]
    pub discretisation: Discretisation,
    /// Chebyshev degree or number of cells.
    pub n: usize,
    /// Time integrator.
    #[serde(serialize_with = "choice::serialize")]
    pub integrator: Integrator,
    /// Relative tolerance of the time integration.
    pub rtol: f64,
    /// Absolute tolerance of the time integration.
    pub atol: f64,
    /// 0: integrate until periodic; otherwise exactly this many cycles.
    pub cycles: usize,
    /// Samples of the last cycle (rows of `cycle.csv`).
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
    #[serde(serialize_with = "choice::serialize")]
    pub periodic: PeriodicMethod,
    /// Cycles over which the amplitude grows smoothly from 0 to A (`poroelastic::Ramped`)
    /// before the run proper (0: the full amplitude from rest, the paper's start).
    pub ramp_cycles: usize,
    /// The scales and SI inputs of a dimensional scenario (serialised as the keys
    /// `thickness`, `aggregate_modulus`, `hydraulic_permeability`, `intrinsic_permeability`,
    /// `viscosity`, `displacement`, `frequency` and `poroelastic_time`, in SI units; null for a
    /// dimensionless scenario).
    #[serde(flatten)]
    pub si: SiScenario,
    /// The loading protocol (control, waveform, offset, end time; [`protocol`]).
    #[serde(flatten)]
    pub protocol: ProtocolChoice,
    /// The outputs of the run ([`outputs`]; `protocol.history` is `outputs.history` for a
    /// periodic run).
    pub outputs: OutputSet,
    /// Whether `n` is the default (not given): only then may a finite-volume grid be refined
    /// after the run (`crate::refine`).
    #[serde(skip)]
    pub n_default: bool,
    /// The layers of a layered material, from the piston to the base (none: homogeneous;
    /// then not serialised).
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub layers: Vec<LayerChoice>,
}

impl Default for Scenario {
    /// The paper's figure-2 case.
    fn default() -> Self {
        Self {
            phi0: 0.75,
            amplitude: 0.2,
            period: 0.3 * std::f64::consts::PI,
            laws: Laws::default(),
            formulation: Formulation::Eulerian,
            drainage: Drainage::Piston,
            discretisation: Discretisation::Chebyshev,
            n: DEFAULT_CHEBYSHEV_DEGREE,
            integrator: Integrator::Bdf,
            rtol: 1e-8,
            atol: 1e-10,
            cycles: 0,
            samples: 101,
            periodic_tol: 1e-8,
            max_cycles: 10_000,
            probes: Vec::new(),
            periodic: PeriodicMethod::Auto,
            ramp_cycles: 0,
            si: SiScenario::default(),
            protocol: ProtocolChoice::default(),
            outputs: OutputSet::default(),
            n_default: true,
            layers: Vec::new(),
        }
    }
}

fn out_of_range(name: &'static str, value: impl ToString, allowed: impl ToString) -> ScenarioError {
    ScenarioError::out_of_range(name, value, allowed)
}

/// What a scenario file is called in messages.
const WHAT: &str = "scenario file";

impl ScenarioFile {
    /// Parses TOML text of the file named `path` (for messages).
    pub fn from_toml(path: &str, text: &str) -> Result<Self, ScenarioError> {
        toml_text::parse(WHAT, path, text)
    }

    /// A partial scenario from `key = value` pairs already read (a front end's arguments, a
    /// table of a sweep), each value read as in a scenario file; a bad key or value is named
    /// by its key ([`ScenarioError::Value`]).
    pub fn from_table(table: toml::Table) -> Result<Self, ScenarioError> {
        table
            .into_iter()
            .try_fold(ScenarioFile::default(), |file, (key, value)| {
                let pair = toml::Table::from_iter([(key.clone(), value)]);
                let one = pair
                    .try_into::<ScenarioFile>()
                    .map_err(|e| ScenarioError::Value {
                        name: key,
                        message: e.message().trim_end().to_string(),
                    })?;
                Ok(file.overridden_by(one))
            })
    }

    /// Reads and parses the scenario file at `path`.
    pub fn read(path: &Path) -> Result<Self, ScenarioError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Unreadable {
            what: WHAT,
            path: name.clone(),
            source,
        })?;
        Self::from_toml(&name, &text)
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
            ramp_cycles: other.ramp_cycles.or(self.ramp_cycles),
            thickness: other.thickness.or(self.thickness),
            aggregate_modulus: other.aggregate_modulus.or(self.aggregate_modulus),
            hydraulic_permeability: other.hydraulic_permeability.or(self.hydraulic_permeability),
            intrinsic_permeability: other.intrinsic_permeability.or(self.intrinsic_permeability),
            viscosity: other.viscosity.or(self.viscosity),
            displacement: other.displacement.or(self.displacement),
            frequency: other.frequency.or(self.frequency),
            control: other.control.or(self.control),
            waveform: other.waveform.or(self.waveform),
            ramp_time: other.ramp_time.or(self.ramp_time),
            table: other.table.or(self.table),
            offset: other.offset.or(self.offset),
            t_end: other.t_end.or(self.t_end),
            history: other.history.or(self.history),
            outputs: other.outputs.or(self.outputs),
            drainage: other.drainage.or(self.drainage),
            layer: other.layer.or(self.layer),
        }
    }

    /// The dimensional keys as given.
    fn si_keys(&self) -> SiKeys {
        SiKeys {
            thickness: self.thickness.clone(),
            aggregate_modulus: self.aggregate_modulus.clone(),
            hydraulic_permeability: self.hydraulic_permeability.clone(),
            intrinsic_permeability: self.intrinsic_permeability.clone(),
            viscosity: self.viscosity.clone(),
            displacement: self.displacement.clone(),
            frequency: self.frequency.clone(),
        }
    }

    /// Fills the unset fields from the default scenario and validates every value.
    pub fn resolve(self) -> Result<Scenario, ScenarioError> {
        let d = Scenario::default();
        let phi0 = self.phi0.unwrap_or(d.phi0);
        if !(phi0 > 0.0 && phi0 < 1.0) {
            return Err(out_of_range("phi0", phi0, "(0, 1)"));
        }
        let si = self.si_keys().resolve()?;
        let laws = Laws {
            elasticity: self.elasticity.unwrap_or(d.laws.elasticity),
            permeability: self.permeability.unwrap_or(d.laws.permeability),
        };
        let layers = layers::resolve(self.layer.as_deref().unwrap_or(&[]), laws, si.scales)?;
        let layered = !layers.is_empty();
        let phi0 = match self.phi0 {
            Some(given) if layered => {
                return Err(out_of_range(
                    "phi0",
                    given,
                    "not with [[layer]] tables (each layer gives its phi0)",
                ))
            }
            _ if layered => layers::mean_porosity(&layers),
            _ => phi0,
        };
        if let (Some(a), Some(_)) = (self.amplitude, si.displacement) {
            return Err(out_of_range(
                "amplitude",
                a,
                "not with displacement (the same peak compression in metres): give one",
            ));
        }
        if let (Some(p), Some(_)) = (&self.period, si.frequency) {
            return Err(out_of_range(
                "period",
                format!("{p:?}"),
                "not with frequency (the same loading in SI units): give one",
            ));
        }
        let amplitude = si.amplitude().or(self.amplitude).unwrap_or(d.amplitude);
        let control = self.control.unwrap_or_default();
        if control == Control::Stress {
            if let Some(m) = si.displacement {
                return Err(out_of_range(
                    "displacement",
                    format!("{m} m"),
                    "not with control = stress (the amplitude is then a load)",
                ));
            }
            // A load: its range is the elasticity law's, checked when the plan is made.
            if !(amplitude.is_finite() && amplitude != 0.0) {
                return Err(out_of_range(
                    "amplitude",
                    amplitude,
                    "finite and non-zero (the load S, compression positive, scaled by M)",
                ));
            }
        } else if !(amplitude > 0.0 && amplitude < phi0) {
            if let (Some(m), Some(s)) = (si.displacement, si.scales) {
                return Err(out_of_range(
                    "displacement",
                    format!("{m} m"),
                    format!(
                        "(0, phi0 × thickness = {} m): a compression of phi0 × thickness \
                         closes the pores",
                        phi0 * s.thickness
                    ),
                ));
            }
            return Err(out_of_range(
                "amplitude",
                amplitude,
                format!("(0, phi0 = {phi0}): A >= phi0 closes the pores"),
            ));
        }
        let mut protocol = protocol::resolve(
            protocol::ProtocolKeys {
                control: self.control,
                waveform: self.waveform,
                ramp_time: self.ramp_time,
                table: self.table.clone(),
                offset: self.offset,
                t_end: self.t_end,
                history: self.history,
            },
            phi0,
            amplitude,
        )?;
        let outputs = OutputSet::resolve(
            self.outputs.as_deref(),
            protocol.history,
            protocol.is_periodic(),
        )?;
        if protocol.is_periodic() {
            protocol.history = outputs.history;
        }
        let formulation = protocol::formulation(control, self.formulation, d.formulation)?;
        let formulation = layers::formulation(layered, self.formulation, formulation)?;
        if layered && protocol.is_periodic() {
            return Err(out_of_range(
                "layer",
                format!("{} tables", layers.len()),
                "a non-periodic protocol (step, ramp-hold, table, or a sine with t_end): the \
                 periodic regime of a layered material is not built",
            ));
        }
        let period = match self.period {
            None => si.period().unwrap_or(d.period),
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
            if let (Some(f), Some(s)) = (si.frequency, si.scales) {
                let t_pe = s.poroelastic_time();
                return Err(out_of_range(
                    "frequency",
                    format!("{f} Hz"),
                    format!(
                        "[{:e}, {:e}] Hz: periods of [{MIN_PERIOD:e}, {MAX_PERIOD:e}] T_pe, \
                         T_pe = {t_pe:e} s",
                        1.0 / (MAX_PERIOD * t_pe),
                        1.0 / (MIN_PERIOD * t_pe)
                    ),
                ));
            }
            return Err(out_of_range(
                "period",
                period,
                format!("[{MIN_PERIOD:e}, {MAX_PERIOD:e}] (dimensionless, T_pe units)"),
            ));
        }
        let discretisation =
            layers::discretisation(layered, self.discretisation)?.unwrap_or(d.discretisation);
        let n_min = discretisation.min_n();
        let n = self.n.unwrap_or_else(|| match discretisation {
            Discretisation::Chebyshev => default_chebyshev_degree(period),
            // A history run has no cycle boundary layer to cluster for: uniform cells.
            Discretisation::FiniteVolume if !protocol.is_periodic() => {
                poroelastic::defaults::DEFAULT_FINITE_VOLUME_CELLS
            }
            Discretisation::FiniteVolume => {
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
        layers::check_cells(&layers, n)?;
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
        let cycles = self.cycles.unwrap_or(d.cycles);
        let periodic = self.periodic.unwrap_or(d.periodic);
        if periodic == PeriodicMethod::Shooting && cycles > 0 {
            return Err(out_of_range(
                "periodic",
                periodic.name(),
                format!(
                    "transient or auto with cycles = {cycles} (shooting solves for the periodic \
                     state: cycles = 0)"
                ),
            ));
        }
        let ramp_cycles = self.ramp_cycles.unwrap_or(d.ramp_cycles);
        if ramp_cycles > MAX_RAMP_CYCLES {
            return Err(out_of_range(
                "ramp_cycles",
                ramp_cycles,
                format!("[0, {MAX_RAMP_CYCLES}]"),
            ));
        }
        Ok(Scenario {
            si,
            protocol,
            outputs,
            ramp_cycles,
            n_default: self.n.is_none(),
            periodic,
            probes,
            phi0,
            amplitude,
            period,
            laws,
            layers,
            formulation,
            drainage: self.drainage.unwrap_or(d.drainage),
            discretisation,
            n,
            integrator: self.integrator.unwrap_or(d.integrator),
            rtol,
            atol,
            cycles,
            samples,
            periodic_tol,
            max_cycles,
        })
    }
}

#[cfg(test)]
mod tests;
