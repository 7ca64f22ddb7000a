//! `poro limits [SCENARIO] [--periods LIST]`: the admissible-amplitude map.
//!
//! For the scenario's φ0, laws and numerics, at each period, the largest amplitude for which
//! (a) a run from rest and (b) the periodic state reached by continuation in the amplitude keep
//! φ > 0, each to 1 % ([`search`]). Started from rest at full amplitude, the first compression
//! strains the piston more than the periodic regime does, so (b) ≥ (a): between the two a
//! periodic state exists that a start from rest does not reach (`poro run --ramp-cycles N`
//! may, or the continuation). The periods run in parallel (rayon) with a progress bar; the
//! results go to `DIR/limits.csv` (`period,a_max_from_rest,a_max_periodic`, one row per period
//! in increasing T) and the picture `DIR/limits.png` ([`output`]).

pub mod output;
pub mod quote;
pub mod search;

use crate::console::Console;
use crate::error::CliError;
use crate::scenario::{parse_pi_number, ScenarioFile};
use clap::Args;
use rayon::prelude::*;
use std::path::PathBuf;

pub use search::{limit_at, Limit, RESOLUTION};

/// The default periods T/π: those of the paper's figures 3 and 4.
pub const DEFAULT_PERIODS_PI: [f64; 13] = [
    0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0,
];

/// `poro limits` options.
#[derive(Debug, Args)]
pub struct LimitsArgs {
    /// Scenario file (TOML): φ0, the laws and the numerics; its amplitude and period are not
    /// used.
    pub scenario: Option<PathBuf>,
    /// Periods, comma-separated, each a number or a multiple of pi (default: 0.001pi … 10pi,
    /// the 13 periods of the paper's figures 3 and 4).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub periods: Option<Vec<String>>,
    /// Output directory.
    #[arg(long, default_value = "poro-limits")]
    pub out: PathBuf,
}

/// The periods of `--periods` (or the defaults), validated and in increasing order.
pub fn periods(list: Option<&[String]>) -> Result<Vec<f64>, CliError> {
    let mut periods = match list {
        None => DEFAULT_PERIODS_PI
            .iter()
            .map(|p| p * std::f64::consts::PI)
            .collect(),
        Some(items) => items
            .iter()
            .map(|s| {
                parse_pi_number(s).ok_or_else(|| {
                    CliError::out_of_range(
                        "periods",
                        s,
                        "positive numbers or multiples of pi such as 0.01pi, comma-separated",
                    )
                })
            })
            .collect::<Result<Vec<f64>, CliError>>()?,
    };
    if periods.is_empty() {
        return Err(CliError::out_of_range("periods", "", "at least one period"));
    }
    periods.sort_by(f64::total_cmp);
    periods.dedup();
    Ok(periods)
}

/// The limits at every period of `periods`, in parallel, the progress shown by `console`.
pub fn limits(
    file: &ScenarioFile,
    periods: &[f64],
    console: &dyn Console,
) -> Result<Vec<Limit>, CliError> {
    // Every period's scenario is valid before anything runs.
    for &t in periods {
        search::scenario_at(file, f64::MIN_POSITIVE, t)?;
    }
    let bar = console.progress(periods.len() as u64, 0);
    let found: Result<Vec<Limit>, CliError> = periods
        .par_iter()
        .map(|&t| {
            let limit = limit_at(file, t);
            bar.advance();
            limit
        })
        .collect();
    bar.finish();
    found
}

/// Runs `poro limits`.
pub fn execute(args: &LimitsArgs, console: &dyn Console) -> Result<(), CliError> {
    let file = match &args.scenario {
        Some(path) => ScenarioFile::read(path)?,
        None => ScenarioFile::default(),
    };
    let periods = periods(args.periods.as_deref())?;
    let found = limits(&file, &periods, console)?;
    for l in &found {
        say!(
            console,
            "T = {:.4e} ({:.4}π): from rest A ≤ {:.4}, periodic A ≤ {:.4} (piston φ down to {:.3})",
            l.period,
            l.period / std::f64::consts::PI,
            l.a_max_from_rest,
            l.a_max_periodic,
            l.phi_min_periodic
        );
    }
    for path in output::write(&args.out, &found)? {
        say!(console, "wrote {}", path.display());
    }
    Ok(())
}
