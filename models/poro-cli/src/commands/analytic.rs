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
use crate::output::{csv_document, remove_if_present, CYCLE_HEADER, PROFILES_HEADER};
use crate::scenario::ScenarioArgs;
use clap::Args;
use mol_io::write_atomic;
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

/// Runs `poro analytic`.
pub fn execute(args: &AnalyticArgs, console: &dyn Console) -> Result<(), CliError> {
    let scenario = args.options.to_file().resolve()?;
    let params = Parameters::new(scenario.phi0, scenario.amplitude, scenario.period)
        .map_err(CliError::Model)?;
    let elasticity =
        ElasticityLaw::new(scenario.elasticity, scenario.phi0).map_err(CliError::Model)?;
    let period = params.period();
    let (solution, first_cycle): (Box<dyn AnalyticSolution>, f64) = match args.solution {
        Solution::Lpe => (
            Box::new(LinearPoroelastic::new(params)),
            (3.0 / period).ceil(),
        ),
        Solution::Et => (Box::new(EarlyTime::new(params)), 0.0),
        Solution::Vf => (Box::new(VeryFast::new(params)), 0.0),
        Solution::Qs => (Box::new(QuasiStatic::from_parameters(params)), 0.0),
    };
    let evaluator = Evaluator {
        kind: args.solution,
        solution: solution.as_ref(),
        params,
        elasticity: &elasticity,
    };
    let t0 = first_cycle * period;
    let loading = params.loading();
    let m = scenario.samples;
    let mut cycle_rows = Vec::with_capacity(m);
    for k in 0..m {
        let t = t0 + period * k as f64 / (m - 1) as f64;
        let piston = evaluator.point(0.0, t).map_err(CliError::Analytic)?;
        let middle = evaluator.point(0.5, t).map_err(CliError::Analytic)?;
        cycle_rows.push(text([
            t,
            loading.position(t),
            piston.phi,
            piston.sigma,
            piston.q_f,
            middle.q_f,
        ]));
    }
    let mean = Scales::new(&params).mean_porosity;
    let mut profile_rows = Vec::with_capacity(11 * 101);
    for j in 0..=10 {
        let frac = j as f64 / 10.0;
        let t = t0 + frac * period;
        let sigma_piston = evaluator.point(0.0, t).map_err(CliError::Analytic)?.sigma;
        for i in 0..=100 {
            let big_x = i as f64 / 100.0;
            let p = evaluator.point(big_x, t).map_err(CliError::Analytic)?;
            profile_rows.push(text([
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
            ]));
        }
    }
    let cycle = csv_document(CYCLE_HEADER, cycle_rows)?;
    let profiles = csv_document(PROFILES_HEADER, profile_rows)?;
    std::fs::create_dir_all(&args.out)?;
    // A run's summary.json and probes.csv in the same directory would not describe these files.
    remove_if_present(&args.out.join("summary.json"))?;
    remove_if_present(&args.out.join("probes.csv"))?;
    write_atomic(&args.out.join("cycle.csv"), cycle.as_bytes())?;
    write_atomic(&args.out.join("profiles.csv"), profiles.as_bytes())?;
    say!(
        console,
        "poro analytic {:?}: cycle starting at t = {t0:.6}; wrote {}/cycle.csv, profiles.csv",
        args.solution,
        args.out.display()
    );
    Ok(())
}

/// The fields of a row, as text.
fn text<const N: usize>(values: [f64; N]) -> Vec<String> {
    values.iter().map(|x| x.to_string()).collect()
}
