//! `poro sweep SWEEP.toml --out DIR [--shard K/N] [--jobs J]` and
//! `poro sweep --merge DIR [DIR...] --out DIR`: parameter studies over a grid of scenarios
//! (`docs/sweep.md`).
//!
//! The run of a sweep, in order:
//! 1. read the sweep file ([`spec`]), build and validate every case ([`cases`]): any bad input
//!    exits 2 before anything is written;
//! 2. create the output directory, take the journal's lock ([`lock_path`]; held by another
//!    sweep: exit 4, nothing run), then read the journal of an earlier, interrupted run and the
//!    manifest of earlier results ([`journal`], [`manifest`]): a journal or results of another
//!    sweep, or a damaged journal, exits 2 with nothing written but the lock file;
//! 3. run the cases of this shard ([`shard`]) not yet in the journal, in parallel, appending
//!    each finished row to the journal ([`runner`]);
//! 4. write the CSV (rows sorted by case id, [`csv`]) and its manifest as one set
//!    (`mol_io::write_set`: both staged before either is renamed).

pub mod cases;
pub mod csv;
pub mod error;
pub mod journal;
pub mod manifest;
pub mod merge;
pub mod runner;
pub mod shard;
pub mod spec;
pub mod values;

pub use error::SweepError;

use crate::console::Console;
use crate::error::CliError;
use crate::scenario::ScenarioError;
use clap::Args;
use journal::{Header, Journal};
use manifest::Manifest;
use mol_io::{LockError, OutputLock};
use shard::{csv_name, journal_name, manifest_name, Shard};
use std::path::{Path, PathBuf};

/// The output directory of `poro sweep` without `--out`.
pub const DEFAULT_OUT: &str = "poro-sweep";

/// `poro sweep` options.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Sweep file (TOML): a `[base]` scenario and a `[grid]` of lists (docs/sweep.md).
    #[arg(required_unless_present = "merge")]
    pub sweep: Option<PathBuf>,
    /// Output directory: sweep.csv (or sweep-shard-K-of-N.csv), its manifest and the journal
    /// (default: poro-sweep).
    #[arg(long, default_value = DEFAULT_OUT)]
    pub out: PathBuf,
    /// Run only shard K of N: the cases whose id mod N = K − 1 (1 ≤ K ≤ N).
    #[arg(long, value_name = "K/N", conflicts_with = "merge")]
    pub shard: Option<Shard>,
    /// Worker threads (default: all cores).
    #[arg(long, value_name = "J", value_parser = clap::value_parser!(u32).range(1..), conflicts_with = "merge")]
    pub jobs: Option<u32>,
    /// Join the sweep-shard-K-of-N.csv files in these directories into OUT/sweep.csv.
    #[arg(long, value_name = "DIR", num_args = 1.., conflicts_with = "sweep")]
    pub merge: Option<Vec<PathBuf>>,
}

/// Runs `poro sweep`.
pub fn execute(args: &SweepArgs, console: &dyn Console) -> Result<(), CliError> {
    match (&args.merge, &args.sweep) {
        (Some(dirs), _) => merge::execute(dirs, &args.out, console),
        (None, Some(path)) => run_sweep(path, args, console),
        (None, None) => Err(SweepError::NothingToDo.into()),
    }
}

/// The lock file of the journal at `journal`: the journal's name with `.lock` appended, beside
/// it (`DIR/.journal.jsonl.lock`, `DIR/.journal-shard-K-of-N.jsonl.lock`).
pub fn lock_path(journal: &Path) -> PathBuf {
    let mut name = journal.file_name().unwrap_or_default().to_os_string();
    name.push(".lock");
    journal.with_file_name(name)
}

/// Takes the lock of the journal at `journal` ([`lock_path`]), or [`CliError::Busy`] when
/// another `poro sweep` holds it.
fn lock_journal(journal: &Path) -> Result<OutputLock, CliError> {
    let lock = lock_path(journal);
    OutputLock::try_acquire(&lock).map_err(|e| match e {
        LockError::Held { path } => CliError::Busy {
            what: format!("the sweep journal {}", journal.display()),
            lock: path,
        },
        LockError::Io(e) => e.into(),
    })
}

fn run_sweep(path: &Path, args: &SweepArgs, console: &dyn Console) -> Result<(), CliError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| {
        SweepError::File(ScenarioError::Unreadable {
            what: "sweep file",
            path: name.clone(),
            source,
        })
    })?;
    let spec = spec::parse(&name, &text)?;
    let all = cases::enumerate(&name, &spec)?;
    let hash = cases::sweep_hash(&all);
    let shard = args.shard;
    let belongs = |id: usize| shard.is_none_or(|s| s.contains(id));
    let mine: Vec<&cases::Case> = all.iter().filter(|c| belongs(c.id)).collect();
    let header = Header::new(&hash, all.len(), shard);
    let journal_path = args.out.join(journal_name(shard));

    // Every case is valid: the directory is created and the journal locked before its state
    // is read, so that no other process appends to it from here on.
    mol_io::create_dir(&args.out)?;
    let _lock = lock_journal(&journal_path)?;
    let loaded = journal::load(&journal_path, &header, &belongs)?;
    let manifest_path = args.out.join(manifest_name(shard));
    Manifest::check_replaceable(&manifest_path, &hash)?;
    let journal = Journal::open(&journal_path, &header, loaded.as_ref())?;
    let mut rows = loaded.map(|l| l.rows).unwrap_or_default();
    let resumed = rows.len();
    let pending: Vec<&cases::Case> = mine
        .iter()
        .copied()
        .filter(|c| !rows.contains_key(&c.id))
        .collect();
    let jobs = args.jobs.map(|j| j as usize);
    rows.extend(runner::run_cases(
        &pending,
        jobs,
        &|id, line| journal.append(id, line),
        (resumed, mine.len()),
        console,
        None,
    )?);
    let csv_path = args.out.join(csv_name(shard));
    let manifest = Manifest::new(&hash, all.len(), shard, rows.len()).text();
    mol_io::write_set(
        &[
            (&csv_path, csv::document(rows.values()).as_bytes()),
            (&manifest_path, manifest.as_bytes()),
        ],
        &[],
    )?;
    let errors = rows.values().filter(|r| csv::is_error(r)).count();
    say!(
        console,
        "poro sweep: {} cases{} ({resumed} from the journal, {} run now, {errors} numerical \
         failures); wrote {}",
        mine.len(),
        shard.map_or(String::new(), |s| format!(" in shard {s} of {}", all.len())),
        pending.len(),
        csv_path.display()
    );
    Ok(())
}
