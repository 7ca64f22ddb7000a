//! What a `poro run` request produced, whatever its protocol, and the files of it: the one
//! path from a [`RunRequest`] to results that the command line and the Python bindings share.
//!
//! * The periodic sine under displacement control (no offset, no `t_end`) runs to its periodic
//!   regime ([`RunRequest::run`]); with `history` the same scenario is integrated again from
//!   rest over as many cycles ([`periodic_history`]) for `history.csv`.
//! * Every other protocol is a history run from the static pre-load to `t_end` or to
//!   equilibrium ([`crate::protocol_run`]), which `--target-error` does not apply to (its
//!   error is that of φ(a, t) over a periodic cycle).

use crate::console::Console;
use crate::error::CliError;
use crate::history_output::{history_csv, write_protocol_run};
use crate::output::run_files;
use crate::protocol_run::{self, periodic_history, ProtocolRun};
use crate::request::RunRequest;
use crate::run::RunResult;
use mol_io::OutputLock;
use poroelastic::diagnosis::warnings::Warning;
use std::path::Path;

/// The lock file of a run's output directory, held while a run writes its files there
/// ([`Outcome::write`]; `mol_io::OutputLock`). It stays, empty, in the directory.
pub const RUN_LOCK: &str = ".poro.lock";

/// A finished `poro run`.
#[derive(Debug, Clone)]
pub enum Outcome {
    /// A run to the periodic regime, with its history from rest when `history` was asked.
    Periodic {
        /// The periodic run.
        run: Box<RunResult>,
        /// `history.csv` of the run (`history = true`).
        history: Option<ProtocolRun>,
    },
    /// A history run of a non-periodic protocol.
    History(ProtocolRun),
}

impl Outcome {
    /// Writes the files of the outcome into `dir` as one set: those of
    /// [`write_run`](crate::output::write_run) (and `history.csv`)
    /// for a periodic run, those of [`write_protocol_run`] for a history run.
    ///
    /// The directory is created if needed and its lock file [`RUN_LOCK`] is held while the
    /// files are written, waiting while another process holds it: two runs writing into one
    /// directory write one after the other, each its whole set, never interleaved.
    pub fn write(&self, dir: &Path) -> Result<(), CliError> {
        mol_io::create_dir(dir)?;
        let _lock = OutputLock::wait(&dir.join(RUN_LOCK))?;
        match self {
            Outcome::Periodic { run, history } => {
                let history = history
                    .as_ref()
                    .map(|h| history_csv(&h.result.samples))
                    .transpose()?;
                run_files(run, history)?.write(dir)
            }
            Outcome::History(run) => write_protocol_run(dir, run),
        }
    }
}

impl Outcome {
    /// The warnings of `summary.json` ([`RunResult::warnings`] of the periodic cycle,
    /// [`ProtocolRun::warnings`] of a history run).
    pub fn warnings(&self) -> Vec<Warning> {
        match self {
            Outcome::Periodic { run, .. } => run.warnings(),
            Outcome::History(run) => run.warnings(),
        }
    }
}

impl RunRequest {
    /// Runs the request with its protocol (see the module documentation); `console` hears
    /// what `--target-error` picked and estimated.
    pub fn execute(&self, console: &dyn Console) -> Result<Outcome, CliError> {
        let scenario = self.resolved()?;
        if !scenario.protocol.is_periodic() {
            if let Some(target) = self.target_error {
                return Err(CliError::out_of_range(
                    "target-error",
                    target,
                    "only for the periodic sine loading (its error is that of φ(a, t) over a \
                     cycle)",
                ));
            }
            let run = protocol_run::run(&scenario, self.max_seconds, self.cancel.clone())?;
            return Ok(Outcome::History(run));
        }
        let run = self.run(console)?;
        let history = if run.scenario.protocol.history {
            Some(periodic_history(
                &run,
                self.max_seconds,
                self.cancel.clone(),
            )?)
        } else {
            None
        };
        Ok(Outcome::Periodic {
            run: Box::new(run),
            history,
        })
    }
}
