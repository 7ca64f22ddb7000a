//! The failures of a `poro` command, each with its exit code (`docs/cli.md`, a contract):
//! 2 bad input (nothing is written), 3 numerical failure (the typed error and what to change;
//! files of earlier runs stay complete), 1 the outputs could not be written (the message names
//! the path and the operating system's reason; files of earlier runs stay complete), 4 another
//! `poro` process holds the lock of the outputs.

use crate::scenario::ScenarioError;
use crate::sweep::SweepError;
use mol_core::metrics::MetricsError;
use mol_io::WriteError;
use poro_figures::render::font::FontNotFound;
use poro_figures::FigureError;
use poroelastic::PoroError;
use std::io;
use std::path::PathBuf;
use thiserror::Error;

/// A failure of a command.
#[derive(Debug, Error)]
pub enum CliError {
    /// A scenario value, name or file is bad input (exit 2).
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A sweep file, journal, manifest or shard set is bad input (exit 2).
    #[error(transparent)]
    Sweep(Box<SweepError>),
    /// The model refuses a scenario that passed the scenario checks, e.g. a law at this φ0
    /// (exit 2).
    #[error("{0}")]
    Model(PoroError),
    /// A command-line value out of its range (exit 2).
    #[error("parameter `{name}` = {value} is out of range: allowed {allowed}")]
    OutOfRange {
        /// The option.
        name: &'static str,
        /// The value given.
        value: String,
        /// The allowed range.
        allowed: String,
    },
    /// `--target-error` below every measured error of the nearest case (exit 2).
    #[error(
        "parameter `target-error` = {target:e} is out of range: the best measured RMS error of \
         φ(a, t) on the nearest case `{case}` with the given options is {best:.2e} (allowed: ≥ \
         {best:.2e})"
    )]
    TargetUnreachable {
        /// The target asked for.
        target: f64,
        /// The nearest measured case.
        case: String,
        /// Its best measured error with the given options.
        best: f64,
    },
    /// The measured front table of `--target-error` does not parse (exit 2).
    #[error("front table: {0}")]
    FrontTable(#[source] csv::Error),
    /// The measured front table has no point (exit 2).
    #[error("the measured front table is empty")]
    EmptyFront,
    /// No figure of this name (exit 2).
    #[error("unknown figure `{name}`: allowed all, {}", .allowed.join(", "))]
    UnknownFigure {
        /// The name given.
        name: String,
        /// The figure names.
        allowed: Vec<&'static str>,
    },
    /// `--target-error E` was not reached within the budget (exit 3); the last run was
    /// written with its estimate.
    #[error(
        "numerical failure: --target-error {target:e} not reached: estimated error {estimate:.2e} \
         after {runs} runs (limits: n, rtol, --max-seconds); the last run was written"
    )]
    TargetNotReached {
        /// E.
        target: f64,
        /// The last estimate.
        estimate: f64,
        /// Runs made.
        runs: usize,
    },
    /// A run of the model failed (exit 3): the typed error and what to change.
    #[error("numerical failure: {explanation}")]
    Run {
        /// The model's error.
        error: PoroError,
        /// The error and the advice, as printed (`poroelastic::diagnosis::explain_failure`).
        explanation: String,
    },
    /// An analytical solution could not be evaluated (exit 3).
    #[error("numerical failure: {0}")]
    Analytic(PoroError),
    /// Two runs that should be compared cannot be (exit 3).
    #[error("numerical failure: cannot compare the runs: {0}")]
    Comparison(#[from] MetricsError),
    /// Cases of the stability map ended unverified or with a defect (exit 3).
    #[error(
        "numerical failure: some cases ended unverified or with a defect (see stress.csv): \
         {unverified} unverified, {defects} defects"
    )]
    StressMap {
        /// Cases that returned results failing a check.
        unverified: usize,
        /// Cases with a panic, a non-finite output or a porosity outside (0, 1).
        defects: usize,
    },
    /// Figures of `poro figure` were not made (exit 1 if a failure was an I/O or drawing
    /// error, else 3).
    #[error("{}figures not made: {}", if self.exit_code() == 3 { "numerical failure: " } else { "cannot write outputs: " }, figure_list(.0))]
    Figures(Vec<(&'static str, FigureError)>),
    /// The run's picture (`crate::plots`) could not be drawn (exit 1).
    #[error("cannot write outputs: {0}")]
    Plot(#[from] FigureError),
    /// The font the drawings need is missing (exit 1).
    #[error("cannot write outputs: {0}")]
    Font(#[from] FontNotFound),
    /// Writing the outputs failed (exit 1).
    #[error("cannot write outputs: {0}")]
    Io(#[from] io::Error),
    /// A file or directory of the outputs could not be written, created or removed (exit 1):
    /// the path and the operating system's reason, e.g. `no space left on device`.
    #[error("cannot write outputs: {0}")]
    Write(#[from] WriteError),
    /// The output directory that existed when the run started was removed before its files
    /// were written (exit 1); nothing is written.
    #[error(
        "cannot write outputs: the output directory {} was removed during the run; nothing was \
         written",
        .0.display()
    )]
    Vanished(PathBuf),
    /// Another `poro` process holds the lock of these outputs (exit 4); nothing is run or
    /// written.
    #[error(
        "{what} is in use: another poro process holds its lock {}; wait for it to finish or \
         choose another --out",
        .lock.display()
    )]
    Busy {
        /// What is locked, e.g. `the sweep journal DIR/.journal.jsonl`.
        what: String,
        /// The lock file.
        lock: PathBuf,
    },
}

impl From<SweepError> for CliError {
    fn from(e: SweepError) -> Self {
        CliError::Sweep(Box::new(e))
    }
}

fn figure_list(failures: &[(&'static str, FigureError)]) -> String {
    failures
        .iter()
        .map(|(n, e)| format!("{n} ({e})"))
        .collect::<Vec<_>>()
        .join("; ")
}

impl CliError {
    /// The exit code of `poro`: 2 bad input, 3 numerical failure, 1 I/O, 4 outputs locked by
    /// another `poro` process.
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Scenario(_)
            | CliError::Sweep(_)
            | CliError::Model(_)
            | CliError::OutOfRange { .. }
            | CliError::TargetUnreachable { .. }
            | CliError::FrontTable(_)
            | CliError::EmptyFront
            | CliError::UnknownFigure { .. } => 2,
            CliError::Run { .. }
            | CliError::TargetNotReached { .. }
            | CliError::Analytic(_)
            | CliError::Comparison(_)
            | CliError::StressMap { .. } => 3,
            CliError::Figures(failures) => {
                let io = failures
                    .iter()
                    .any(|(_, e)| matches!(e, FigureError::Io(_) | FigureError::Draw { .. }));
                if io {
                    1
                } else {
                    3
                }
            }
            CliError::Plot(_)
            | CliError::Font(_)
            | CliError::Io(_)
            | CliError::Write(_)
            | CliError::Vanished(_) => 1,
            CliError::Busy { .. } => 4,
        }
    }

    /// [`CliError::OutOfRange`] of displayable values.
    pub fn out_of_range(name: &'static str, value: impl ToString, allowed: impl ToString) -> Self {
        CliError::OutOfRange {
            name,
            value: value.to_string(),
            allowed: allowed.to_string(),
        }
    }
}
