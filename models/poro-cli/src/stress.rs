//! `poro stress` (being built).

use crate::CliError;
use clap::Args;

/// `poro stress` options.
#[derive(Debug, Args)]
pub struct StressArgs {}

/// Runs `poro stress`.
pub fn execute(_args: &StressArgs) -> Result<(), CliError> {
    Err(CliError::Input("poro stress is not built yet".into()))
}
