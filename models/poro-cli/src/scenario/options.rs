//! The scenario options of the command line (`poro run`, `poro analytic`): the same keys,
//! values and names as a scenario file (option names are a contract with users' scripts: add,
//! never rename). Named choices go through [`super::choice::parse`], so the command line and a
//! file accept and refuse the same words.

use super::choice::{parse, Discretisation, Integrator};
use super::laws::parse_law;
use super::outputs::OutputName;
use super::{PiNumber, ScenarioFile};
use clap::Args;
use poroelastic::simulation::{Drainage, Formulation, PeriodicMethod};
use poroelastic::{
    Control, ElasticityKind, ElasticitySpec, PermeabilityKind, PermeabilitySpec, WaveformKind,
};

/// Options shared by the commands that define a scenario.
#[derive(Debug, Clone, Default, Args)]
pub struct ScenarioArgs {
    /// Relaxed porosity φ0, in (0, 1).
    #[arg(long, allow_hyphen_values = true)]
    pub phi0: Option<f64>,
    /// Loading amplitude A: the peak compression of the piston, a(t) = (A/2)(1 − cos 2πt/T)
    /// (mean A/2), in (0, φ0).
    #[arg(long, allow_hyphen_values = true)]
    pub amplitude: Option<f64>,
    /// Loading period T > 0; accepts multiples of π such as `0.3pi`.
    #[arg(long, allow_hyphen_values = true)]
    pub period: Option<String>,
    /// Elasticity law: linear, hencky, neo-hookean, log-neo-hookean, holmes-mow (any case),
    /// optionally with parameters, NAME:KEY=VALUE[,KEY=VALUE] (e.g. holmes-mow:beta=0.5).
    #[arg(long, value_name = "LAW", value_parser = parse_law::<ElasticityKind>,
          long_help = law_help::<ElasticityKind>("Elasticity law"))]
    pub elasticity: Option<ElasticitySpec>,
    /// Permeability law: kozeny-carman, power-law, constant, holmes-mow (any case), optionally
    /// with parameters, NAME:KEY=VALUE[,KEY=VALUE] (e.g. power-law:n=3).
    #[arg(long, value_name = "LAW", value_parser = parse_law::<PermeabilityKind>,
          long_help = law_help::<PermeabilityKind>("Permeability law"))]
    pub permeability: Option<PermeabilitySpec>,
    /// Formulation: eulerian, lagrangian, linearised.
    #[arg(long, value_parser = parse::<Formulation>)]
    pub formulation: Option<Formulation>,
    /// Discretisation: chebyshev, finite-volume.
    #[arg(long, value_parser = parse::<Discretisation>)]
    pub discretisation: Option<Discretisation>,
    /// Resolution: Chebyshev degree, or number of finite-volume cells.
    #[arg(long)]
    pub n: Option<usize>,
    /// Integrator: bdf, radau5, sdirk.
    #[arg(long, value_parser = parse::<Integrator>)]
    pub integrator: Option<Integrator>,
    /// Relative tolerance of the time integration.
    #[arg(long, allow_hyphen_values = true)]
    pub rtol: Option<f64>,
    /// Absolute tolerance of the time integration.
    #[arg(long, allow_hyphen_values = true)]
    pub atol: Option<f64>,
    /// Number of cycles; 0 (default) integrates until the periodic regime.
    #[arg(long)]
    pub cycles: Option<usize>,
    /// Rows of cycle.csv, evenly over the last cycle (default 101).
    #[arg(long)]
    pub samples: Option<usize>,
    /// Lagrangian coordinates X for time series in probes.csv, comma-separated (e.g. 0.25,0.5).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub probes: Option<Vec<f64>>,
    /// Periodic regime: transient, shooting, auto (default: shooting when the transient is
    /// estimated to exceed 10 cycles).
    #[arg(long, value_parser = parse::<PeriodicMethod>)]
    pub periodic: Option<PeriodicMethod>,
    /// Cycles over which the amplitude grows smoothly from 0 to A before the run proper, as a
    /// dynamic testing machine ramps its load (default 0: full amplitude from rest).
    #[arg(long)]
    pub ramp_cycles: Option<usize>,
    /// What the piston prescribes: displacement (default; --amplitude and --offset are
    /// positions) or stress (they are loads S, compression positive, scaled by M; the
    /// formulation is then lagrangian unless --formulation eulerian is given).
    #[arg(long, value_parser = parse::<Control>)]
    pub control: Option<Control>,
    /// Waveform: sine (default, the paper's), step (stress control only), ramp-hold (linear
    /// ramp over --ramp-time, then hold), table (--table FILE).
    #[arg(long, value_parser = parse::<WaveformKind>)]
    pub waveform: Option<WaveformKind>,
    /// Ramp time τ of --waveform ramp-hold: linear from 0 to the amplitude over τ, then held.
    #[arg(long, value_name = "TAU", allow_hyphen_values = true)]
    pub ramp_time: Option<f64>,
    /// CSV file of rows t,value for --waveform table (monotone cubic interpolation; the last
    /// value held beyond its end).
    #[arg(long, value_name = "FILE")]
    pub table: Option<String>,
    /// Static pre-load reached at equilibrium before the waveform starts (a position, or a
    /// load under --control stress).
    #[arg(long, value_name = "V", allow_hyphen_values = true)]
    pub offset: Option<f64>,
    /// End time of a non-periodic protocol (default: until equilibrium to the run's
    /// tolerances).
    #[arg(long, value_name = "T_END", allow_hyphen_values = true)]
    pub t_end: Option<f64>,
    /// Also write history.csv (t = 0 to the end of the run) for a periodic run.
    #[arg(long)]
    pub history: bool,
    /// The outputs, comma-separated among cycle, profiles, history, plots (default
    /// cycle,profiles,plots; a non-periodic protocol: history,plots). What is not asked for
    /// is not written (profiles not asked for are not computed).
    #[arg(long, value_name = "LIST", value_delimiter = ',', value_parser = parse::<OutputName>)]
    pub outputs: Option<Vec<OutputName>>,
    /// Which ends of the layer are permeable: piston (default, the paper's: the piston
    /// drains, the base is sealed), wall (the base drains, the piston is sealed), both.
    #[arg(long, value_parser = parse::<Drainage>)]
    pub drainage: Option<Drainage>,
}

/// The `--help` text of a law option: what it is and every law with its parameters.
fn law_help<K: poroelastic::constitutive::LawKind>(what: &str) -> String {
    format!(
        "{what}, any case, optionally with parameters: NAME or NAME:KEY=VALUE[,KEY=VALUE]. \
         The laws and their parameters (default, range):\n{}",
        super::laws::law_list::<K>()
    )
}

impl ScenarioArgs {
    /// The options as a partial scenario (unset options stay unset).
    pub fn to_file(&self) -> ScenarioFile {
        ScenarioFile {
            phi0: self.phi0,
            amplitude: self.amplitude,
            period: self.period.clone().map(PiNumber::Text),
            elasticity: self.elasticity,
            permeability: self.permeability,
            formulation: self.formulation,
            discretisation: self.discretisation,
            n: self.n,
            integrator: self.integrator,
            rtol: self.rtol,
            atol: self.atol,
            cycles: self.cycles,
            samples: self.samples,
            periodic_tol: None,
            max_cycles: None,
            probes: self.probes.clone(),
            periodic: self.periodic,
            ramp_cycles: self.ramp_cycles,
            control: self.control,
            waveform: self.waveform,
            ramp_time: self.ramp_time,
            table: self.table.clone(),
            offset: self.offset,
            t_end: self.t_end,
            history: self.history.then_some(true),
            outputs: self.outputs.clone(),
            drainage: self.drainage,
            ..ScenarioFile::default()
        }
    }
}
