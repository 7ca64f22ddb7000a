//! `poro sweep` (being built).

use crate::CliError;
use clap::Args;

/// `poro sweep` options.
#[derive(Debug, Args)]
pub struct SweepArgs {}

/// Runs `poro sweep`.
pub fn execute(_args: &SweepArgs) -> Result<(), CliError> {
    Err(CliError::Input("poro sweep is not built yet".into()))
}
