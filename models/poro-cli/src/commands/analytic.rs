//! `poro analytic {lpe,et,vf,qs}`: the analytical solutions of the paper's §3 written in the same
//! `cycle.csv` and `profiles.csv` columns as a run, so that both can be plotted and compared by
//! the same scripts.
//!
//! The cycle written: for `lpe` (whose transient decays like e^{−π² t}) the first cycle that
//! starts after t = 3 (transient below 1e-12 relative); for `et` the first cycle (it is an
//! early-time solution); for `vf` and `qs` (periodic from the start) the first cycle.
//!
//! Coordinates: the linear solutions live on the fixed 0 ≤ x ≤ 1 with X = x and
//! σ' = (φ − φ0)/(1 − φ0), q_f = φ0 v_f, v_s = −φ0 v_f/(1 − φ0) (linearised q = 0); the
//! quasi-static one on a ≤ x ≤ 1 with x = a + (1 − a) X, its stress from the scenario's
//! elasticity law and q_f = φ v_f.

use crate::console::Console;
use crate::error::CliError;
use crate::outcome::RUN_LOCK;
use crate::output::{numbers_document, FileSet, CYCLE_HEADER, PROFILES_HEADER};
use crate::scenario::{ScenarioArgs, ScenarioFile};
use clap::Args;
use mol_io::OutputLock;
use poroelastic::analytic::{
    AnalyticSolution, EarlyTime, LinearPoroelastic, QuasiStatic, Scales, VeryFast,
};
use poroelastic::{Elasticity, ElasticityLaw, Loading, Parameters, PoroError};
use std::path::PathBuf;

/// `poro analytic {lpe,et,vf,qs} [options] --out DIR`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct AnalyticArgs {
    /// Which solution.
    #[arg(value_enum)]
    pub solution: Solution,
    /// The scenario options (φ0, A, T, the elasticity law of `qs`, samples).
    #[command(flatten)]
    pub options: ScenarioArgs,
    /// Output directory.
    #[arg(long, default_value = "poro-out")]
    pub out: PathBuf,
}

/// Which analytical solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Solution {
    /// Full linear poroelasticity (series).
    Lpe,
    /// Early time (semi-infinite layer).
    Et,
    /// Very fast loading (Stokes' second problem).
    Vf,
    /// Quasi-static nonlinear.
    Qs,
}

impl Solution {
    /// The solution named `name` (`lpe`, `et`, `vf`, `qs`; any case).
    pub fn from_name(name: &str) -> Result<Solution, CliError> {
        <Solution as clap::ValueEnum>::from_str(name.trim(), true).map_err(|_| {
            CliError::out_of_range(
                "solution",
                name,
                format!("one of {}", Self::names().join(", ")),
            )
        })
    }

    /// The names of the solutions, as the command line takes them.
    pub fn names() -> Vec<String> {
        <Solution as clap::ValueEnum>::value_variants()
            .iter()
            .filter_map(clap::ValueEnum::to_possible_value)
            .map(|v| v.get_name().to_string())
            .collect()
    }
}

struct Point {
    x: f64,
    phi: f64,
    u_s: f64,
    v_s: f64,
    v_f: f64,
    q_f: f64,
    sigma: f64,
}

struct Evaluator<'a> {
    kind: Solution,
    solution: &'a dyn AnalyticSolution,
    params: Parameters,
    elasticity: &'a ElasticityLaw,
}

impl Evaluator<'_> {
    fn point(&self, big_x: f64, t: f64) -> Result<Point, PoroError> {
        let phi0 = self.params.phi0();
        let x = match self.kind {
            Solution::Qs => {
                let a = self.params.loading().position(t);
                a + (1.0 - a) * big_x
            }
            _ => big_x,
        };
        let phi = self.solution.porosity(x, t)?;
        let v_f = self.solution.fluid_velocity(x, t)?;
        let (sigma, q_f) = match self.kind {
            Solution::Qs => (self.elasticity.stress(phi)?, phi * v_f),
            _ => ((phi - phi0) / (1.0 - phi0), phi0 * v_f),
        };
        Ok(Point {
            x,
            phi,
            u_s: self.solution.displacement(x, t)?,
            v_s: self.solution.solid_velocity(x, t)?,
            v_f,
            q_f,
            sigma,
        })
    }
}

/// An analytical solution over one cycle, in the columns of a run: the rows of `cycle.csv`
/// and `profiles.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalyticCycle {
    /// Start of the cycle written (see the module documentation).
    pub t0: f64,
    /// The period T.
    pub period: f64,
    /// Rows of `cycle.csv` (`crate::output::CYCLE_HEADER`), `samples` times over the cycle.
    pub cycle: Vec<[f64; 6]>,
    /// Rows of `profiles.csv` (`crate::output::PROFILES_HEADER`): t_frac = 0, 0.1, …, 1,
    /// 101 evenly spaced X each.
    pub profiles: Vec<[f64; 11]>,
    /// The time of each profile, t0 + t_frac·T.
    pub profile_times: Vec<f64>,
}

/// Snapshots of a profile over the cycle: t_frac = 0, 1/PROFILE_FRACTIONS, …, 1.
pub const PROFILE_FRACTIONS: usize = 10;
/// Evenly spaced X of a profile, 0 and 1 included.
pub const PROFILE_POINTS: usize = 101;

/// Evaluates `solution` for the scenario `options` (φ0, A, T, the elasticity law of `qs`,
/// samples).
pub fn compute(solution: Solution, options: &ScenarioFile) -> Result<AnalyticCycle, CliError> {
    let scenario = options.clone().resolve()?;
    let params = Parameters::new(scenario.phi0, scenario.amplitude, scenario.period)
        .map_err(CliError::Model)?;
    let elasticity = ElasticityLaw::from_spec(&scenario.laws.elasticity, scenario.phi0)
        .map_err(CliError::Model)?;
    let period = params.period();
    let (solution_box, first_cycle): (Box<dyn AnalyticSolution>, f64) = match solution {
        Solution::Lpe => (
            Box::new(LinearPoroelastic::new(params)),
            (3.0 / period).ceil(),
        ),
        Solution::Et => (Box::new(EarlyTime::new(params)), 0.0),
        Solution::Vf => (Box::new(VeryFast::new(params)), 0.0),
        Solution::Qs => (Box::new(QuasiStatic::from_parameters(params)), 0.0),
    };
    let evaluator = Evaluator {
        kind: solution,
        solution: solution_box.as_ref(),
        params,
        elasticity: &elasticity,
    };
    let t0 = first_cycle * period;
    let loading = params.loading();
    let m = scenario.samples;
    let mut cycle = Vec::with_capacity(m);
    for k in 0..m {
        let t = t0 + period * k as f64 / (m - 1) as f64;
        let piston = evaluator.point(0.0, t).map_err(CliError::Analytic)?;
        let middle = evaluator.point(0.5, t).map_err(CliError::Analytic)?;
        cycle.push([
            t,
            loading.position(t),
            piston.phi,
            piston.sigma,
            piston.q_f,
            middle.q_f,
        ]);
    }
    let mean = Scales::new(&params).mean_porosity;
    let mut profiles = Vec::with_capacity((PROFILE_FRACTIONS + 1) * PROFILE_POINTS);
    let mut profile_times = Vec::with_capacity(PROFILE_FRACTIONS + 1);
    for j in 0..=PROFILE_FRACTIONS {
        let frac = j as f64 / PROFILE_FRACTIONS as f64;
        let t = t0 + frac * period;
        profile_times.push(t);
        let sigma_piston = evaluator.point(0.0, t).map_err(CliError::Analytic)?.sigma;
        for i in 0..PROFILE_POINTS {
            let big_x = i as f64 / (PROFILE_POINTS - 1) as f64;
            let p = evaluator.point(big_x, t).map_err(CliError::Analytic)?;
            profiles.push([
                frac,
                big_x,
                p.x,
                p.phi,
                p.phi - mean,
                p.u_s,
                p.v_s,
                p.v_f,
                p.q_f,
                p.sigma,
                p.sigma - sigma_piston,
            ]);
        }
    }
    Ok(AnalyticCycle {
        t0,
        period,
        cycle,
        profiles,
        profile_times,
    })
}

/// Runs `poro analytic`.
pub fn execute(args: &AnalyticArgs, console: &dyn Console) -> Result<(), CliError> {
    let computed = compute(args.solution, &args.options.to_file())?;
    let cycle = numbers_document(CYCLE_HEADER, computed.cycle)?;
    let profiles = numbers_document(PROFILES_HEADER, computed.profiles)?;
    // A run's summary.json, probes.csv and picture in the same directory would not describe
    // these files: removed, with the two files written as one set under the directory's lock.
    let mut set = FileSet::default();
    set.put("cycle.csv", Some(cycle.into_bytes()));
    set.put("profiles.csv", Some(profiles.into_bytes()));
    for stale in ["summary.json", "probes.csv", "run.png", "run.svg"] {
        set.put(stale, None);
    }
    mol_io::create_dir(&args.out)?;
    let _lock = OutputLock::wait(&args.out.join(RUN_LOCK))?;
    set.write(&args.out)?;
    say!(
        console,
        "poro analytic {:?}: cycle starting at t = {:.6}; wrote {}/cycle.csv, profiles.csv",
        args.solution,
        computed.t0,
        args.out.display()
    );
    Ok(())
}
