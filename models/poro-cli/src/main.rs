//! `poro`: the command line of the poroelastic model. See `docs/cli.md`.
//!
//! Exit codes: 0 success; 2 bad input (nothing written); 3 numerical failure (the typed error is
//! printed; files of earlier runs stay complete); 1 an I/O error while writing the outputs.

#[macro_use]
mod console;
mod analytic;
mod args;
mod figure;
mod output;
mod period;
mod refine;
mod run;
mod scenario;
mod stress;
mod sweep;
mod target_error;
mod units;

use args::{Cli, Command, RunArgs, ScenarioArgs};
use clap::Parser;
use std::path::PathBuf;
use std::process::ExitCode;

/// A failure of a command, with its exit code.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// Bad input: exit code 2.
    #[error("{0}")]
    Input(String),
    /// Numerical failure: exit code 3.
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// Writing the outputs failed: exit code 1.
    #[error("cannot write outputs: {0}")]
    Io(#[from] std::io::Error),
}

impl CliError {
    fn exit_code(&self) -> u8 {
        match self {
            CliError::Input(_) => 2,
            CliError::Numerical(_) => 3,
            CliError::Io(_) => 1,
        }
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    let result = match cli.command {
        None => run::execute(&RunArgs {
            scenario: None,
            options: ScenarioArgs::default(),
            out: PathBuf::from("poro-out"),
            target_error: None,
            max_seconds: None,
        }),
        Some(Command::Run(args)) => run::execute(&args),
        Some(Command::Analytic(args)) => analytic::execute(&args),
        Some(Command::Units(args)) => units::execute(&args),
        Some(Command::Figure(args)) => figure::execute(&args),
        Some(Command::Sweep(args)) => sweep::execute(&args),
        Some(Command::Stress(args)) => stress::execute(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            complain!("poro: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}
