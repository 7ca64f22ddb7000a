//! `poro stress`: the stability map over the parameter space (`docs/stability.md`).
//!
//! Runs every case of the sampled product ([`design`]) in parallel (rayon), classifies each
//! as pass / corrected / error (/ unverified / defect, which the suite exists to rule out;
//! see [`case`]), writes `DIR/stress.csv` atomically and prints the summary table. `--long`
//! runs the long-run drift and memory check instead ([`long`]).

pub mod case;
pub mod confirm;
pub mod covering;
pub mod design;
pub mod figure;
pub mod history;
pub mod long;
pub mod protocols;
pub mod report;
pub mod stack;

use crate::console::Console;
use crate::error::CliError;
use crate::plan::max_seconds;
use case::{run_case, Budget, Class};
use clap::Args;
use rayon::prelude::*;
use std::path::PathBuf;

/// `poro stress` options.
#[derive(Debug, Args)]
pub struct StressArgs {
    /// The representative subset (62 cases, every axis value) that CI runs.
    #[arg(long)]
    pub quick: bool,
    /// The long run instead: 10,000 cycles at T = π, A = 0.2 (mass, drift, memory).
    #[arg(long)]
    pub long: bool,
    /// Cycles of `--long` (default 10000).
    #[arg(long, default_value_t = long::CYCLES)]
    pub long_cycles: usize,
    /// Output directory (stress.csv, or long.csv with --long).
    #[arg(long, default_value = "poro-stress")]
    pub out: PathBuf,
    /// Wall-clock budget of each run of a case in seconds (default 120): a run past it ends
    /// as an `error` row naming the time reached.
    #[arg(long, value_name = "S")]
    pub max_seconds: Option<f64>,
    /// Run only these case ids of the chosen map, comma-separated (e.g. 98,99,147).
    #[arg(long, value_delimiter = ',')]
    pub cases: Option<Vec<usize>>,
}

/// Budgets of the full map: up to 10,000 cycles (or period integrations when shooting) until
/// periodic, the CLI default; [`CASE_SECONDS`] of wall clock per run (`--max-seconds`).
pub const FULL_BUDGET: Budget = Budget {
    max_cycles: 10_000,
    max_steps: 4_000_000,
    max_seconds: Some(CASE_SECONDS),
};

/// Budgets of the quick map: the transient runs reach the periodic regime within ≈ 20 cycles
/// (T ≥ 0.1π; shorter periods shoot, in ≲ 30 period integrations), so 300 bound a case that
/// does not.
pub const QUICK_BUDGET: Budget = Budget {
    max_cycles: 300,
    max_steps: 400_000,
    max_seconds: Some(CASE_SECONDS),
};

/// Default wall-clock budget of one run of the map (s): the largest case of the earlier map
/// took 522 s (Radau at degree 198 for 2 × 300 cycles from rest at T = 1e-4π); with shooting
/// the slowest measured case takes far less (`docs/stability.md`).
pub const CASE_SECONDS: f64 = 120.0;

/// Runs `poro stress`.
pub fn execute(args: &StressArgs, console: &dyn Console) -> Result<(), CliError> {
    if args.long {
        return long::execute(&args.out, args.long_cycles, console);
    }
    let (cases, mut budget) = if args.quick {
        (design::quick(), QUICK_BUDGET)
    } else {
        (design::full(), FULL_BUDGET)
    };
    if let Some(s) = max_seconds(args.max_seconds)? {
        budget.max_seconds = Some(s);
    }
    let cases = match &args.cases {
        None => cases,
        Some(ids) => {
            if let Some(bad) = ids.iter().find(|&&i| i >= cases.len()) {
                return Err(CliError::out_of_range(
                    "cases",
                    bad,
                    format!("[0, {}]", cases.len() - 1),
                ));
            }
            cases.into_iter().filter(|c| ids.contains(&c.id)).collect()
        }
    };
    // The table cases read the tables the map writes under its output directory.
    let tables = args.out.join("tables");
    let outcomes: Vec<_> = cases
        .par_iter()
        .map(|c| run_case(c, &tables, &budget))
        .collect();
    mol_io::create_dir(&args.out)?;
    let path = args.out.join("stress.csv");
    mol_io::write_atomic(&path, report::csv(&outcomes)?.as_bytes())?;
    say!(
        console,
        "{}",
        report::summary(&outcomes).trim_end_matches('\n')
    );
    say!(console, "wrote {}", path.display());
    // The picture needs a font; without one the map (stress.csv) still stands.
    match poro_figures::render::font::ensure_font() {
        Ok(_) => {
            poro_figures::write_figure(&figure::figure(&outcomes), &args.out)
                .map_err(|e| CliError::Figures(vec![(figure::NAME, e)]))?;
            say!(
                console,
                "wrote {}",
                args.out.join(format!("{}.png", figure::NAME)).display()
            );
        }
        Err(e) => say!(console, "{}.png not made: {e}", figure::NAME),
    }
    let count = |class| outcomes.iter().filter(|o| o.class == class).count();
    let (unverified, defects) = (count(Class::Unverified), count(Class::Defect));
    if unverified + defects > 0 {
        return Err(CliError::StressMap {
            unverified,
            defects,
        });
    }
    Ok(())
}
